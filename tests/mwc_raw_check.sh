#!/bin/sh
# SPDX-License-Identifier: MIT
# Checks `qrt mwc --raw`: the byte stream is the little-endian encoding of
# the decimal outputs (scalar), of the 32-lane row-major sequence computed
# independently with Python big integers (--lanes), for both generators
# (--mwcx), and a --bytes count that is not a multiple of 4 is a prefix of
# the longer stream.
set -eu
B=${B:-build}
PY=${PYTHON:-python3}
qrt="$TEST_WRAPPER $B/qrt"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# decode little-endian words with Python, not with the code under test
le_words() { $PY -c 'import sys, struct
d = sys.stdin.buffer.read()
print("\n".join(str(w) for w in struct.unpack("<%dI" % (len(d) // 4), d)))'; }

$qrt mwc --seed64 5 --count 5000 > "$tmp/dec"
$qrt mwc --seed64 5 --raw --bytes 20000 | le_words > "$tmp/raw"
cmp "$tmp/dec" "$tmp/raw" || { echo "mwc --raw: differs from decimal output"; exit 1; }

$qrt mwc --mwcx --seed64 5 --count 5000 > "$tmp/dec"
$qrt mwc --mwcx --seed64 5 --raw --bytes 20000 | le_words > "$tmp/raw"
cmp "$tmp/dec" "$tmp/raw" || { echo "mwc --mwcx --raw: differs from decimal output"; exit 1; }
$PY - "$tmp/dec" <<'PY'
import sys
sys.path.insert(0, "tests/vectors")
import mwcx_vectors as m
got = [int(v) for v in open(sys.argv[1])]
if got != m.outputs(m.seed64(5), len(got)):
    sys.exit("mwc --mwcx: differs from the big-integer outputs")
PY

$qrt mwc --mwcx --seed64 42 --raw --lanes --bytes 131072 | le_words > "$tmp/lanesx"
$PY - "$tmp/lanesx" <<'PY'
import sys
sys.path.insert(0, "tests/vectors")
import mwcx_vectors as m
got = [int(v) for v in open(sys.argv[1])]
z0 = m.seed64(42)
cols = [m.outputs(pow(m.A, l << 56, m.P) * z0 % m.P, len(got) // 32) for l in range(32)]
want = [cols[i % 32][i // 32] for i in range(len(got))]
if got != want:
    sys.exit("mwc --mwcx --raw --lanes: differs from the big-integer lanes")
PY

$qrt mwc --seed64 42 --raw --lanes --bytes 262144 | le_words > "$tmp/lanes"
$PY - "$tmp/lanes" <<'PY'
import sys
sys.path.insert(0, "tests/vectors")
import mwc_vectors as m
got = [int(v) for v in open(sys.argv[1])]
z0 = m.seed64(42)
lanes = [pow(m.A, l << 56, m.P) * z0 % m.P for l in range(32)]
rows = len(got) // 32
want = []
cols = [m.outputs(z, rows) for z in lanes]
for r in range(rows):
    want.extend(cols[l][r] for l in range(32))
if got != want:
    sys.exit("mwc --raw --lanes: differs from the big-integer lanes")
PY

$qrt mwc --seed64 3 --raw --bytes 4099 > "$tmp/odd"
$qrt mwc --seed64 3 --raw --bytes 4100 | head -c 4099 > "$tmp/even"
[ "$(wc -c < "$tmp/odd")" -eq 4099 ] || { echo "mwc --raw --bytes 4099: wrong length"; exit 1; }
cmp "$tmp/odd" "$tmp/even" || { echo "mwc --raw: odd byte count is not a prefix"; exit 1; }
echo "mwc --raw: scalar, lanes, --mwcx and odd lengths agree with independent decoding"
