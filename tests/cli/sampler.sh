#!/bin/sh
# SPDX-License-Identifier: MIT
# CLI checks for `qrt sampler`: output shape and range for every technique,
# --u32 against the printed values, --sample against the full run, seeds and
# frames, padding, the qs-* cells against `qrt index`, stratification of a
# 1D effect, the largest index, and the usage errors (one line on stderr,
# exit code 2). $QRT is the qrt binary.
set -u
QRT=${QRT:-./build/qrt}
fail=0
bad() { echo "FAIL: $*"; fail=1; }
err=/tmp/qrt_sampler_err.$$
trap 'rm -f $err' EXIT

expect_usage() {
	out=$($QRT "$@" 2>$err >/dev/null; echo $?)
	lines=$(wc -l < $err)
	[ "$out" = 2 ] || bad "qrt $*: exit $out, want 2"
	[ "$lines" = 1 ] || bad "qrt $*: $lines lines of error, want 1"
}

# N lines of F fields, every value in [0,1)
expect_shape() {
	n=$1; f=$2; shift 2
	got=$($QRT "$@" 2>/dev/null | awk -v F="$f" '
		NF != F { bad = 1 }
		{ for (i = 1; i <= NF; i++) if ($i < 0 || $i >= 1) bad = 1 }
		END { print (bad ? "bad" : NR) }')
	[ "$got" = "$n" ] || bad "qrt $*: got '$got', want $n lines of $f fields in [0,1)"
}

PLAN="pixel:2 time:1 lens:2 light0:2 bsdf0:2 rr0:1"
# declared backwards: the plan (stderr) and the columns come in plan order
BACK="rr0 bsdf0:2 light0 lens:2 time pixel"
full=/tmp/qrt_sampler_full.$$
trap 'rm -f $err $full' EXIT
for t in independent stratified halton sobol pmj02 cmj qs-hilbert qs-morton qs-gray qs-xor optimized; do
	p=$($QRT sampler $t --plan "$BACK" --pixel 7 9 -n 16 --seed 5 2>$err >$full)
	[ "$(cat $err)" = "plan: $PLAN" ] || bad "$t: stderr '$(cat $err)'"
	got=$(awk '
		NF != 10 { bad = 1 }
		{ for (i = 1; i <= NF; i++) if ($i < 0 || $i >= 1) bad = 1 }
		END { print (bad ? "bad" : NR) }' $full)
	[ "$got" = 16 ] || bad "$t: got '$got', want 16 lines of 10 values in [0,1)"
	a=$(cksum < $full)
	# --u32 prints u for the value u / 2^32 (and the run repeats exactly)
	b=$($QRT sampler $t --plan "$PLAN" --pixel 7 9 -n 16 --seed 5 --u32 2>/dev/null |
		awk '{ for (i = 1; i <= NF; i++) printf("%.17g%s", $i / 4294967296, i < NF ? " " : "\n") }' | cksum)
	[ "$a" = "$b" ] || bad "$t: --u32 differs from the values"
	# --sample I is line I + 1 of the full run
	b=$($QRT sampler $t --plan "$PLAN" --pixel 7 9 -n 16 --seed 5 --sample 11 2>/dev/null)
	[ "$(sed -n 12p $full)" = "$b" ] || bad "$t: --sample 11 is not line 12"
	# another seed or frame, other values
	c=$($QRT sampler $t --plan "$PLAN" --pixel 7 9 -n 16 --seed 6 2>/dev/null | cksum)
	d=$($QRT sampler $t --plan "$PLAN" --pixel 7 9 -n 16 --seed 5 --frame 1 2>/dev/null | cksum)
	[ "$a" != "$c" ] || bad "$t: ignores --seed"
	[ "$a" != "$d" ] || bad "$t: ignores --frame"
done

# padded techniques: adding effects leaves the others' columns unchanged
for t in independent stratified sobol pmj02 cmj optimized; do
	a=$($QRT sampler $t --plan "pixel time" --pixel 3 3 -n 16 2>/dev/null | cksum)
	b=$($QRT sampler $t --plan "pixel time lens light0 foo:1" --pixel 3 3 -n 16 2>/dev/null |
		cut -d' ' -f1-3 | cksum)
	[ "$a" = "$b" ] || bad "$t: adding effects changed pixel and time"
done

# stratified: a 1D effect puts one value in each of the 16 strata
s=$($QRT sampler stratified --plan "time" --pixel 5 5 -n 16 2>/dev/null |
	awk '{ print int($1 * 16) }' | sort -n | uniq | wc -l)
[ "$s" = 16 ] || bad "stratified time: $s distinct strata of 16"

# qs-MAP: sample s lies in the cell `qrt index MAP` gives for s
for m in hilbert morton gray xor; do
	a=$($QRT index $m --bits 2 | awk '{ print $2, $3 }' | cksum)
	b=$($QRT sampler qs-$m --plan pixel --pixel 4 4 -n 16 2>/dev/null |
		awk '{ print int($1 * 4), int($2 * 4) }' | cksum)
	[ "$a" = "$b" ] || bad "qs-$m: cells differ from qrt index $m"
done

# the largest index, where the technique allows 2^32 samples
for t in independent stratified halton sobol cmj qs-hilbert qs-xor; do
	expect_shape 1 5 sampler $t --plan "pixel time lens" --pixel 4294967295 4294967295 \
		-n 4294967296 --sample 4294967295
done

# usage errors: one line, exit 2
expect_usage sampler
expect_usage sampler nosuch --plan pixel --pixel 0 0 -n 4
expect_usage sampler sobol --pixel 0 0 -n 4
expect_usage sampler sobol --plan pixel -n 4
expect_usage sampler sobol --plan pixel --pixel 0 0
expect_usage sampler sobol --plan pixel --pixel 0 -n 4
expect_usage sampler sobol --plan pixel --pixel 0 4294967296 -n 4
expect_usage sampler sobol --plan "pixel:3" --pixel 0 0 -n 4
expect_usage sampler sobol --plan "time time" --pixel 0 0 -n 4
expect_usage sampler sobol --plan "" --pixel 0 0 -n 4
expect_usage sampler sobol --plan pixel --pixel 0 0 -n 0
expect_usage sampler sobol --plan pixel --pixel 0 0 -n 4294967297
expect_usage sampler qs-hilbert --plan pixel --pixel 0 0 -n 8
expect_usage sampler optimized --plan pixel --pixel 0 0 -n 32
expect_usage sampler pmj02 --plan pixel --pixel 0 0 -n 65537
expect_usage sampler sobol --plan pixel --pixel 0 0 -n 4 --sample 4
expect_usage sampler sobol --plan pixel --pixel 0 0 -n 4 --seed x
expect_usage sampler sobol --plan pixel --pixel 0 0 -n 4 --bogus

[ $fail = 0 ] && echo "sampler CLI: all checks passed"
exit $fail
