#!/bin/sh
# SPDX-License-Identifier: MIT
# CLI checks for qrt sample / index / qs: output shape and the usage errors
# (one line on stderr, exit code 2). $QRT is the qrt binary.
set -u
QRT=${QRT:-./build/qrt}
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# expect_usage ARGS...: exit code 2 and exactly one line on stderr
expect_usage() {
	out=$($QRT "$@" 2>/tmp/qrt_cli_err.$$ >/dev/null; echo $?)
	lines=$(wc -l < /tmp/qrt_cli_err.$$)
	[ "$out" = 2 ] || bad "qrt $*: exit $out, want 2"
	[ "$lines" = 1 ] || bad "qrt $*: $lines lines of error, want 1"
}

# lines/fields: qrt ARGS prints N lines of F fields each
expect_shape() {
	n=$1; f=$2; shift 2
	got=$($QRT "$@" | awk -v F="$f" 'NF != F { bad = 1 } END { print (bad ? "badfields" : NR) }')
	[ "$got" = "$n" ] || bad "qrt $*: got '$got', want $n lines of $f fields"
}

rm -f /tmp/qrt_cli_err.$$
trap 'rm -f /tmp/qrt_cli_err.$$' EXIT

for m in random jitter nrooks cmj bestcandidate hammersley halton sobol pmj02; do
	expect_shape 12 2 sample $m -n 12
done
expect_shape 1 2 sample jitter -n 1
expect_shape 7 5 sample halton -n 7 -d 5 --scramble owen
expect_shape 7 5 sample hammersley -n 7 -d 5 --scramble permute
expect_shape 9 6 sample sobol -n 9 -d 6 --scramble owen
expect_shape 5 7 sample nrooks -n 5 -d 7
expect_shape 5 3 sample random -n 5 -d 3
expect_shape 100 2 sample poisson -n 100
expect_shape 16 3 index hilbert --bits 2
expect_shape 1 3 index xor --bits 0
expect_shape 16 5 qs --map hilbert --spp 16 --dims 5 --pixel 3,4

# values: every coordinate in [0,1); halton's first points exact
$QRT sample halton -n 4 -d 2 | tr '\n' ' ' | grep -qx '0 0 0.5 0.33333333333333331 0.25 0.66666666666666663 0.75 0.1111111111111111 ' \
	|| bad "halton first points"
for m in random jitter nrooks cmj poisson bestcandidate hammersley halton sobol pmj02; do
	$QRT sample $m -n 64 | awk '{ for (i = 1; i <= NF; i++) if ($i < 0 || $i >= 1) exit 1 }' \
		|| bad "sample $m: a coordinate outside [0,1)"
done
# a bijection: every (j,k) once
for m in hilbert morton gray xor; do
	u=$($QRT index $m --bits 3 | awk '{ print $2, $3 }' | sort -u | wc -l)
	[ "$u" = 64 ] || bad "index $m: $u distinct cells of 64"
done
# same seed, same points; other seed, other points
a=$($QRT sample poisson --radius 0.1 --seed 5 | cksum)
b=$($QRT sample poisson --radius 0.1 --seed 5 | cksum)
c=$($QRT sample poisson --radius 0.1 --seed 6 | cksum)
[ "$a" = "$b" ] || bad "poisson not deterministic"
[ "$a" != "$c" ] || bad "poisson ignores --seed"
a=$($QRT sample poisson --method boundary --radius 0.05 --seed 5 | cksum)
b=$($QRT sample poisson --method boundary --radius 0.05 --seed 5 | cksum)
c=$($QRT sample poisson --method boundary --radius 0.05 --seed 6 | cksum)
[ "$a" = "$b" ] || bad "poisson boundary not deterministic"
[ "$a" != "$c" ] || bad "poisson boundary ignores --seed"
# the boundary method fills the square to n r^2 > 0.8: more than 320 points
nb=$($QRT sample poisson --method boundary --radius 0.05 | wc -l)
[ "$nb" -gt 320 ] || bad "poisson boundary: only $nb points at r = 0.05"

# usage errors: one line, exit 2
expect_usage sample
expect_usage sample nosuch -n 4
expect_usage sample halton
expect_usage sample halton -n 0
expect_usage sample halton -n 4 -d 1025
expect_usage sample sobol -n 4 -d 1025
expect_usage sample nrooks -n 4 -d 65
expect_usage sample jitter -n 4 -d 3
expect_usage sample poisson
expect_usage sample poisson --radius -0.1
expect_usage sample poisson --radius 0
expect_usage sample poisson --radius nan
expect_usage sample poisson --radius 0.1 --method sideways
expect_usage sample halton -n 4 --scramble sideways
expect_usage sample jitter -n 4 --scramble owen
expect_usage sample halton -n 4 --radius 0.1
expect_usage sample pmj02 -n 100000
expect_usage sample halton -n 4 --bogus
expect_usage index
expect_usage index peano --bits 2
expect_usage index hilbert
expect_usage index hilbert --bits 17
expect_usage qs --map hilbert --spp 8 --dims 3 --pixel 0,0
expect_usage qs --map hilbert --spp 16 --dims 1 --pixel 0,0
expect_usage qs --map hilbert --spp 16 --dims 3 --pixel 0
expect_usage qs --map peano --spp 16 --dims 3 --pixel 0,0
expect_usage qs --spp 16 --dims 3 --pixel 0,0

[ $fail = 0 ] && echo "samplers CLI: all checks passed"

exit $fail
