#!/bin/sh
# SPDX-License-Identifier: MIT
# qrt-selftest's contract: exit codes, JSON that parses and follows the
# documented schema, --file verdicts, --dump, absent sources.
# usage: selftest_check.sh BUILD_DIR PYTHON
set -u
B=${1:-build}
PY=${2:-python3}
ST="${TEST_WRAPPER:-} $B/qrt-selftest"
T=$B/stats-selftest
rm -rf "$T" && mkdir -p "$T" || exit 1
fail=0
expect() { # code description command...
	want=$1; what=$2; shift 2
	"$@" > "$T/out" 2> "$T/err"
	got=$?
	case "$want" in *$got*) ;; *) false ;; esac
	if [ $? -ne 0 ]; then
		echo "selftest_check: $what: exit $got, want $want"; cat "$T/err"; fail=1
	fi
}
${TEST_WRAPPER:-} "$B/qrt" mwc --raw --bytes 300000 > "$T/random.bin"
head -c 100000 /dev/zero > "$T/zeros.bin"

expect 2 "unknown option" $ST --bogus
expect 2 "--samples 0" $ST --samples 0
expect 2 "--seconds -1" $ST --seconds -1
expect 2 "--file with --source" $ST --file "$T/random.bin" --source os
expect 2 "--ent without --file" $ST --ent
expect 2 "unknown source" $ST --source no-such-source
expect 1 "missing file" $ST --file "$T/nonexistent"
expect 1 "empty file" $ST --file /dev/null
expect 0 "random file passes" $ST --file "$T/random.bin" --samples 50000 --quiet
expect 1 "zeros fail" $ST --file "$T/zeros.bin" --quiet
[ -s "$T/out" ] && { echo "selftest_check: --quiet printed something"; fail=1; }
expect 0 "--list" $ST --list
# fwh needs firmware hooks: absent on every hosted build
expect 1 "absent source asked by name" $ST --source fwh --quiet
expect 0 "help" $ST --help
# --bits: NIST's meaning (the low N bits of each byte), an error when the
# data are wider, a usage error without --file
$PY -c "import sys; d = open(sys.argv[1], 'rb').read(40000); open(sys.argv[2], 'wb').write(bytes(b & 15 for b in d))" "$T/random.bin" "$T/nibbles.bin"
expect 0 "4-bit file, --bits 4" $ST --file "$T/nibbles.bin" --bits 4 --json
cp "$T/out" "$T/nibbles.json"
expect 1 "--bits narrower than the data" $ST --file "$T/random.bin" --bits 4 --quiet
expect 2 "--bits 9" $ST --file "$T/random.bin" --bits 9
expect 2 "--bits without --file" $ST --bits 4

# JSON of a file and of the os source (present wherever qrt builds)
expect 0 "file json" $ST --file "$T/random.bin" --json --samples 5000 --iid
cp "$T/out" "$T/file.json"
# the verdict depends on the source and the claim; the contract does not
expect 01 "os json" $ST --source os --samples 20000 --seconds 5 --json --dump "$T/os.bin"
cp "$T/out" "$T/os.json"
[ "$(wc -c < "$T/os.bin")" -eq 20000 ] || { echo "selftest_check: --dump size"; fail=1; }
$PY - "$T/file.json" "$T/os.json" "$T/nibbles.json" <<'PYEOF' || fail=1
import json, sys
keys = {"name", "status", "reason", "startup", "sample_bits", "claimed_h", "claim",
        "estimated_h", "estimator", "estimator_on_bits", "health_failures", "samples",
        "seconds", "bytes_per_second", "verdict"}
assessed = {"estimators", "estimators_bitstring", "est_samples", "est_bits", "short",
            "alphabet", "h_original", "h_bitstring", "fips", "ent", "iid"}
for path in sys.argv[1:]:
    doc = json.load(open(path))
    assert doc["tool"] == "qrt-selftest" and doc["exit"] in (0, 1), path
    for row in doc["sources"]:
        missing = keys - set(row)
        assert not missing, (path, missing)
        if row["status"] == "ok":
            assert assessed <= set(row), (path, row["name"])
            assert len(row["estimators"]) == 10
            assert len(row["estimators_bitstring"]) == 10
            assert row["short"] == (row["est_samples"] < 1000000), row
            # min(H_original, bits x H_bitstring), as NIST's ea_non_iid
            want = min([row["est_bits"], row["h_original"]] +
                       ([row["est_bits"] * row["h_bitstring"]] if row["h_bitstring"] is not None else []))
            assert abs(row["estimated_h"] - want) < 2e-5 * max(1, want), row
            if path.endswith("nibbles.json"):
                assert row["est_bits"] == 4 and row["alphabet"] == 16, row
            f = row["fips"]
            assert f["blocks"] == f["successes"] + f["failures"]
            if doc["mode"] == "file" and row["iid"] is not None:
                assert row["iid"]["permutation_rejected"] is False, row["iid"]
        assert row["verdict"] in ("PASS", "FAIL", "ABSENT", "ASSESSED")
print("selftest_check: JSON follows the schema")

PYEOF
[ $fail -eq 0 ] && echo "selftest_check: qrt-selftest keeps its contract"
exit $fail
