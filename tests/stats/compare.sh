#!/bin/sh
# SPDX-License-Identifier: MIT
# Compares qrt's batteries with rngtest (rng-tools5) and ent on fixed files:
# the same FIPS 140-2 counters, ent's report and CSV byte for byte.
# usage: compare.sh BUILD_DIR PYTHON
set -u
B=${1:-build}
PY=${2:-python3}
T=$B/stats-compare
ST="${TEST_WRAPPER:-} $B/qrt-selftest"
for tool in rngtest ent; do
	command -v $tool >/dev/null 2>&1 || { echo "compare: $tool not installed (make deps)"; exit 1; }
done
rm -rf "$T" && mkdir -p "$T/blocks" || exit 1
names=$($PY tests/stats/gen_files.py "$T") || exit 1
fail=0 n=0

# rngtest prints its counters on stderr among other lines; keep the counters.
rng_ref() { rngtest < "$1" 2>&1 | grep -E '^rngtest: (bits received|FIPS 140-2)'; }

check() { # what file reference-output qrt-output
	n=$((n + 1))
	if ! cmp -s "$3" "$4"; then
		echo "MISMATCH $1 on $2:"; diff "$3" "$4" | head -20; fail=1
	fi
}

for f in $names; do
	p=$T/$f.bin
	rng_ref "$p" > "$T/r.ref"
	$ST --file "$p" --rngtest > "$T/r.out"
	check rngtest "$f" "$T/r.ref" "$T/r.out"
	ent "$p" > "$T/e.ref"
	$ST --file "$p" --ent > "$T/e.out"
	check ent "$f" "$T/e.ref" "$T/e.out"
	ent -t "$p" > "$T/t.ref"
	$ST --file "$p" --ent-csv > "$T/t.out"
	check "ent -t" "$f" "$T/t.ref" "$T/t.out"
done

# The boundary files block by block, each with its own seed word, so a
# compensating pair of errors cannot hide in the totals.
for f in runs_bounds longrun_bounds monobit_bounds; do
	p=$T/$f.bin
	size=$(wc -c < "$p")
	nb=$(( (size - 4) / 2500 ))
	i=0
	while [ $i -lt $nb ]; do
		q=$T/blocks/$f-$i.bin
		{ head -c 4 "$p"; tail -c +$((4 + i * 2500 + 1)) "$p" | head -c 2500; } > "$q"
		rng_ref "$q" > "$T/r.ref"
		$ST --file "$q" --rngtest > "$T/r.out"
		check rngtest "$f block $i" "$T/r.ref" "$T/r.out"
		i=$((i + 1))
	done
done
if [ $fail -ne 0 ]; then
	echo "compare: qrt disagrees with rngtest/ent"; exit 1
fi
echo "compare: $n comparisons with rngtest and ent agree"
