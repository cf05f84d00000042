#!/bin/sh
# SPDX-License-Identifier: MIT
# Bench: qrt-selftest's batteries against rngtest and ent on the same
# 100 MB file (MWC output), in the same run; the outputs must be identical.
# Times are wall clock, best of $REPS runs (the file is in the page cache
# after the first read). usage: bench.sh BUILD_DIR
set -u
B=${1:-build}
REPS=${REPS:-3}
F=$B/bench/stats-100M.bin
mkdir -p "$B/bench"
[ -s "$F" ] && [ "$(wc -c < "$F")" -eq 100000000 ] || \
	"$B/qrt" mwc --raw --bytes 100000000 > "$F" || exit 1
cat "$F" > /dev/null

now() { date +%s.%N; }
best() { # command... -> best wall seconds on stdout, output kept in $OUT
	b=""
	i=0
	while [ $i -lt $REPS ]; do
		t0=$(now)
		"$@" > "$OUT" 2>&1
		t1=$(now)
		b=$(echo "$t0 $t1 ${b:-1e9}" | awk '{d = $2 - $1; print (d < $3 ? d : $3)}')
		i=$((i + 1))
	done
	echo "$b"
}

OUT=$B/bench/rngtest.out; t_rng=$(best sh -c "rngtest < '$F'")
grep -E '^rngtest: (bits received|FIPS 140-2)' "$OUT" > "$B/bench/rngtest.ref"
OUT=$B/bench/qrt-rngtest.out; t_qfips=$(best "$B/qrt-selftest" --file "$F" --rngtest)
OUT=$B/bench/ent.ref; t_ent=$(best ent "$F")
OUT=$B/bench/qrt-ent.out; t_qent=$(best "$B/qrt-selftest" --file "$F" --ent)

same_fips=no; cmp -s "$B/bench/rngtest.ref" "$B/bench/qrt-rngtest.out" && same_fips=yes
same_ent=no; cmp -s "$B/bench/ent.ref" "$B/bench/qrt-ent.out" && same_ent=yes

printf '\n%s\n' "stats bench: 100,000,000 bytes of 'qrt mwc --raw', wall seconds, best of $REPS"
printf '| %-28s | %9s | %9s | %7s | %-9s |\n' "battery" "reference" "qrt" "speedup" "identical"
printf '|%s|%s|%s|%s|%s|\n' "------------------------------" "-----------" "-----------" "---------" "-----------"
awk -v a="$t_rng" -v b="$t_qfips" -v s="$same_fips" 'BEGIN { printf "| %-28s | %9.3f | %9.3f | %6.1fx | %-9s |\n", "FIPS 140-2 (rngtest)", a, b, a / b, s }'
awk -v a="$t_ent" -v b="$t_qent" -v s="$same_ent" 'BEGIN { printf "| %-28s | %9.3f | %9.3f | %6.1fx | %-9s |\n", "ent statistics (ent)", a, b, a / b, s }'
[ $same_fips = yes ] && [ $same_ent = yes ] || { echo "stats bench: results differ"; exit 1; }
