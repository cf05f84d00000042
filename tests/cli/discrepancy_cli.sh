#!/bin/sh
# SPDX-License-Identifier: MIT
# Command-line checks of `qrt discrepancy` and `qrt optimize`: values, exit
# codes and error messages that name the line. Usage: discrepancy_cli.sh QRT
set -u
QRT=${1:-build/qrt}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
ok() { :; }
bad() { echo "FAIL: $*"; fail=1; }

# expect EXIT STDOUT-or-STDERR-PATTERN -- command...
expect() {
	want=$1; pat=$2; shift 2
	out=$("$@" 2>"$T/err"); rc=$?
	if [ "$rc" != "$want" ]; then bad "$* exited $rc, want $want"; return; fi
	if ! { printf '%s\n' "$out"; cat "$T/err"; } | grep -q -- "$pat"; then
		bad "$*: output lacks '$pat': $out $(cat "$T/err")"
	fi
}

printf '0.5 0.5\n' > "$T/one"
expect 0 '^0.75$' $QRT discrepancy star "$T/one"
expect 0 '^0.75$' $QRT discrepancy star --algorithm brute "$T/one"
printf '# a comment\n\n0.1 0.1\n' > "$T/corner"
expect 0 '^0.97999999999999998$' $QRT discrepancy edge "$T/corner"
expect 0 '^0.97999999999999998$' $QRT discrepancy edge --algorithm brute "$T/corner"
printf '0.1 0.1\n0.5\n' > "$T/ragged"
expect 2 ':2: 1 coordinates, expected 2' $QRT discrepancy star "$T/ragged"
printf '0.1 0.1\n0.2 0.3\n0.4 abc\n' > "$T/word"
expect 2 ":3: not a number: 'abc'" $QRT discrepancy l2star "$T/word"
printf '0.1 0.1\n0.2 1.5\n' > "$T/range"
expect 2 ":2: coordinate outside \[0,1\]: '1.5'" $QRT discrepancy centered "$T/range"
printf '0.1 nan\n' > "$T/nan"
expect 2 ":1: not a finite number: 'nan'" $QRT discrepancy mixture "$T/nan"
: > "$T/empty"
expect 2 'no points' $QRT discrepancy star "$T/empty"
printf '0.1 0.2 0.3\n' > "$T/three"
expect 0 '^0.99399999999999999$' $QRT discrepancy star "$T/three"
expect 0 '^0.99399999999999999$' $QRT discrepancy star --algorithm fast "$T/three"
expect 0 '^0.99399999999999999$' $QRT discrepancy star --algorithm brute "$T/three"
expect 0 '^0.99399999999999999$' $QRT discrepancy star --algorithm ta "$T/three"
printf '0.1 0.2 0.3 0.4\n0.5 0.5 0.5 0.5\n' > "$T/four"
expect 2 'use --algorithm brute, or ta' $QRT discrepancy star --algorithm fast "$T/four"
expect 0 '^0.9375$' $QRT discrepancy star "$T/four"
expect 0 '^0.9375$' $QRT discrepancy star --algorithm ta --iterations 300 --trials 2 --seed 5 "$T/four"
expect 2 'iterations wants a count' $QRT discrepancy star --algorithm ta --iterations 0 "$T/four"
expect 2 'an edge algorithm' $QRT discrepancy star --algorithm topo "$T/four"
expect 2 'a star algorithm' $QRT discrepancy edge --algorithm ta "$T/corner"
expect 0 '^0.97999999999999998$' $QRT discrepancy edge --algorithm topo "$T/corner"
expect 0 '^0.97999999999999998$' $QRT discrepancy edge --algorithm sweep "$T/corner"
expect 2 'must have 2 coordinates' $QRT discrepancy edge "$T/three"
expect 2 "unknown measure 'foo'" $QRT discrepancy foo "$T/one"
expect 2 'fast, topo, sweep, brute or ta' $QRT discrepancy star --algorithm slow "$T/one"
expect 2 'L2 measures only' $QRT discrepancy star --squared "$T/one"
# stdin, and '-' for stdin
out=$(printf '0.5\n' | $QRT discrepancy star -) || bad "stdin"
[ "$out" = "0.5" ] || bad "1D star of 0.5 from stdin: $out"
out=$(printf '0.5\n' | $QRT discrepancy wraparound --squared) || bad "stdin"
[ "$out" = "0.16666666666666674" ] || [ "$out" = "0.16666666666666663" ] || \
	[ "$out" = "0.16666666666666666" ] || bad "wraparound squared: $out"

# optimize: deterministic with --evals, the comment line tells the truth
$QRT optimize -n 8 --evals 2000 --seed 3 --out "$T/o1" 2>/dev/null || bad "optimize"
$QRT optimize -n 8 --evals 2000 --seed 3 --out "$T/o2" 2>/dev/null || bad "optimize"
grep -v "^#" "$T/o1" > "$T/p1"; grep -v "^#" "$T/o2" > "$T/p2"
cmp -s "$T/p1" "$T/p2" || bad "optimize --evals not deterministic"
claimed=$(head -1 "$T/o1" | sed 's/.*edge discrepancy \([0-9.e-]*\) after.*/\1/')
actual=$($QRT discrepancy edge "$T/o1")
[ "$claimed" = "$actual" ] || bad "optimize claims $claimed, the file measures $actual"
[ "$(grep -vc '^#' "$T/o1")" = 8 ] || bad "optimize wrote the wrong number of points"
expect 2 '-n N is required' $QRT optimize --evals 10
expect 2 '--metric wants edge or star' $QRT optimize -n 4 --metric area
$QRT optimize -n 4 --metric star --evals 300 > "$T/o3" 2>/dev/null || bad "optimize star"
[ "$(grep -vc '^#' "$T/o3")" = 4 ] || bad "optimize star output"

# optimize --method local: deterministic with --evals, and truthful
$QRT optimize -n 40 --method local --evals 3000 --seed 4 --out "$T/l1" 2>/dev/null || bad "local"
$QRT optimize -n 40 --method local --evals 3000 --seed 4 --out "$T/l2" 2>/dev/null || bad "local"
# the points, not the header (which gives the run time: under qemu it varies)
grep -v '^#' "$T/l1" > "$T/l1p"; grep -v '^#' "$T/l2" > "$T/l2p"
[ -s "$T/l1p" ] && cmp -s "$T/l1p" "$T/l2p" || bad "optimize --method local --evals not deterministic"
claimed=$(head -1 "$T/l1" | sed 's/.*edge discrepancy \([0-9.e-]*\) after.*/\1/')
actual=$($QRT discrepancy edge "$T/l1")
[ "$claimed" = "$actual" ] || bad "optimize local claims $claimed, the file measures $actual"
$QRT optimize -n 40 --method local --evals 3000 --seed 4 --start "$T/l1" --out "$T/l3" \
	2>/dev/null || bad "local from --start"
again=$(head -1 "$T/l3" | sed 's/.*edge discrepancy \([0-9.e-]*\) after.*/\1/')
awk -v a="$again" -v c="$claimed" 'BEGIN { exit !(a <= c + 1e-6) }' || \
	bad "local from its own result got worse: $again > $claimed"
expect 2 'simplex or local' $QRT optimize -n 8 --method annealing
expect 2 'edge discrepancy only' $QRT optimize -n 8 --method local --metric star
expect 2 'step wants a number' $QRT optimize -n 8 --method local --step 0
expect 2 'wants 2 .. ' $QRT optimize -n 1 --method local

# the shipped tables through `qrt sample optimized`
$QRT sample optimized -n 16 > "$T/s16" || bad "sample optimized -n 16"
[ "$(wc -l < "$T/s16")" = 16 ] || bad "sample optimized -n 16: not 16 lines"
v=$($QRT discrepancy edge "$T/s16") || bad "edge of the optimized table"
awk -v v="$v" 'BEGIN { exit !(v > 0 && v < 0.15) }' || bad "optimized 16 edge $v"
expect 2 'no table for -n 5; there are 4 8 16 64 256 1024 4096' $QRT sample optimized -n 5

[ $fail = 0 ] && echo "discrepancy cli: all checks passed"
exit $fail
