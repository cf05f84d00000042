#!/bin/sh
# SPDX-License-Identifier: MIT
# make entropy-claims: what each source's claim rests on. For every source
# of this build that is present, REPS runs of qrt-selftest --source NAME on
# 10^6 samples (SP 800-90B's size; the slow sources get the time they need:
# hwrng about 2 minutes, jitter about half an hour), each giving the claim
# the source made (for the jitter sources: the one it measured at open)
# and the assessment min(H_original, N x H_bitstring) of the 10^6 samples.
# Prints one markdown row per source: the claims, the assessments (lowest,
# its estimator, highest) and the margin, the lowest assessment / claim of
# one run. docs/entropy.md's claims table is this output.
# usage: entropy_claims.sh BUILD_DIR PYTHON [REPS] [SLOW_REPS]
set -u
B=${1:-build}
PY=${2:-python3}
REPS=${3:-10}
SLOW_REPS=${4:-1}
ST="$B/qrt-selftest"
T=$B/entropy-claims
rm -rf "$T" && mkdir -p "$T" || exit 1
for name in rdrand rdseed hwrng fwh jitter jitter-busy usb hid os; do
	case $name in
	hwrng) reps=$SLOW_REPS secs=400 ;;
	jitter) reps=$SLOW_REPS secs=7200 ;;
	*) reps=$REPS secs=120 ;;
	esac
	i=0
	while [ $i -lt "$reps" ]; do
		nice "$ST" --source "$name" --samples 1000000 --seconds "$secs" --json \
			> "$T/$name.$i.json" 2> "$T/$name.$i.err"
		# an absent source needs no second look
		grep -q '"status": "absent"' "$T/$name.$i.json" && break
		i=$((i + 1))
	done
done
$PY - "$T" <<'PYEOF'
import glob, json, os, sys
T = sys.argv[1]
print("| source | claim (bits/sample) | samples | 10^6 assessment: lowest (estimator), highest | margin | runs |")
print("|---|---|---|---|---|---|")
for name in ["rdrand", "rdseed", "hwrng", "fwh", "jitter", "jitter-busy", "usb", "hid", "os"]:
    rows = []
    for p in sorted(glob.glob(os.path.join(T, name + ".*.json"))):
        doc = json.load(open(p))
        rows += doc["sources"]
    if not rows or rows[0]["status"] == "absent":
        why = rows[0]["reason"] if rows else "not in this build"
        print("| %s | - | - | absent here: %s | - | 0 |" % (name, why))
        continue
    ok = [r for r in rows if r["estimated_h"] is not None and r["claimed_h"] is not None]
    if not ok:
        print("| %s | - | - | failed: %s | - | %d |" % (name, rows[0]["reason"], len(rows)))
        continue
    bits = ok[0]["sample_bits"]
    per = "" if bits <= 8 else " (per byte of the %d-bit samples)" % bits
    claims = [r["claimed_h"] for r in ok]
    lo = min(ok, key=lambda r: r["estimated_h"])
    hi = max(r["estimated_h"] for r in ok)
    margin = min(r["estimated_h"] / r["claimed_h"] for r in ok)
    measured = ok[0]["claim"] and ok[0]["claim"]["measured_at_open"]
    claim = ("%.4f" % claims[0]) if not measured else \
        "%.4f-%.4f, measured at open" % (min(claims), max(claims))
    ns = sorted(set(r["est_samples"] for r in ok))
    fails = sum(r["verdict"] != "PASS" for r in rows)
    print("| %s | %s%s | %s%s | %.4f (%s%s), %.4f | %.2f | %d%s |" % (
        name, claim, per, "/".join(str(n) for n in ns),
        " short" if ns[0] < 1000000 else "", lo["estimated_h"], lo["estimator"],
        " on the bits" if lo["estimator_on_bits"] else "", hi, margin, len(rows),
        (", %d not PASS" % fails) if fails else ""))
PYEOF
