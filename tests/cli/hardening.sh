#!/bin/sh
# SPDX-License-Identifier: MIT
# Bad input, write errors, hangs and allocations in the command-line tools
# (issue #13): the point reader's line ends and NUL bytes, strict numeric
# options, qrt-selftest on files too short to assess, one line on stderr and
# a non-zero exit for every output that cannot be written (a closed pipe
# stays quiet), the brute-force cost guard, and streaming samplers.
# Usage: hardening.sh BUILD_DIR (TEST_WRAPPER from the environment).
set -u
B=${1:-build}
W=${TEST_WRAPPER:-}
QRT="$W $B/qrt"
SELF="$W $B/qrt-selftest"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
n=0
bad() { echo "FAIL: $*"; fail=1; }

# expect EXIT PATTERN command...: exit status, and PATTERN in stdout+stderr
expect() {
	want=$1; pat=$2; shift 2
	n=$((n + 1))
	out=$("$@" 2>"$T/err"); rc=$?
	printf '%s\n' "$out" > "$T/out"
	if [ "$rc" != "$want" ]; then bad "$* exited $rc, want $want: $(cat "$T/err")"; return; fi
	if ! { printf '%s\n' "$out"; cat "$T/err"; } | grep -q -- "$pat"; then
		bad "$*: output lacks '$pat': $out $(cat "$T/err")"
	fi
}

same_out() { # same_out "args A" "args B": identical output of qrt A and qrt B
	n=$((n + 1))
	# shellcheck disable=SC2086
	a=$($QRT $1 2>&1) && b=$($QRT $2 2>&1) || { bad "qrt $1 / qrt $2 failed"; return; }
	[ "$a" = "$b" ] || bad "qrt $1 differs from qrt $2"
}
# ---- the point reader: LF, CR LF, LF CR and CR-only files; NUL bytes ------
printf '0.1 0.2\n0.3 0.4\n0.7 0.9\n' > "$T/lf"
printf '0.1 0.2\r\n0.3 0.4\r\n0.7 0.9\r\n' > "$T/crlf"
printf '0.1 0.2\n\r0.3 0.4\n\r0.7 0.9\n\r' > "$T/lfcr"
printf '0.1 0.2\r0.3 0.4\r0.7 0.9\r' > "$T/cr"
printf '0.1 0.2\r0.3 0.4\r0.7 0.9' > "$T/cr-noend"
want=$($QRT discrepancy star "$T/lf") || bad "star of the LF file"
for f in crlf lfcr cr cr-noend; do
	n=$((n + 1))
	got=$($QRT discrepancy star "$T/$f" 2>&1) || bad "star of the $f file: $got"
	[ "$got" = "$want" ] || bad "$f file: star $got, the LF file gives $want"
	got=$($QRT discrepancy l2star --squared "$T/$f" 2>&1) || bad "l2star of $f: $got"
	[ "$got" = "$($QRT discrepancy l2star --squared "$T/lf")" ] || bad "$f file: l2star $got"
done
# line numbers count CR-only line ends
printf '0.1 0.2\r0.3 0.4\r0.5 abc\r' > "$T/cr-bad"
expect 2 ":3: not a number: 'abc'" $QRT discrepancy star "$T/cr-bad"
printf '# c\r\n0.1 0.2\r\n0.5 1.5\r\n' > "$T/crlf-bad"
expect 2 ":3: coordinate outside \[0,1\]: '1.5'" $QRT discrepancy star "$T/crlf-bad"
# a NUL byte is an error naming its line, wherever it is
printf '0.1 0.2\n0.3\0000.4 0.5\n' > "$T/nul-mid"
expect 2 "nul-mid:2: NUL byte" $QRT discrepancy star "$T/nul-mid"
printf '0.1 0.2\n0.3 0.4\000\n' > "$T/nul-end"
expect 2 "nul-end:2: NUL byte" $QRT discrepancy star "$T/nul-end"
printf '\0000.5 0.5\n' > "$T/nul-first"
expect 2 "nul-first:1: NUL byte" $QRT discrepancy star "$T/nul-first"
printf '0.5 0.5\n# comment\000\n' > "$T/nul-comment"
expect 2 "nul-comment:2: NUL byte" $QRT discrepancy star "$T/nul-comment"
# a line of only VT / FF is blank like an empty one (tests/fuzz/fuzz_points
# found it read as a point with no coordinates)
printf '\v\n0.1 0.2\n\f \v\n0.3 0.4\n0.7 0.9\n' > "$T/vt"
n=$((n + 1))
got=$($QRT discrepancy star "$T/vt" 2>&1) || bad "star of the VT/FF file: $got"
lf=$($QRT discrepancy star "$T/lf")
[ "$got" = "$lf" ] || bad "VT/FF file: star $got, the LF file gives $lf"
# a long line (the reader grows its buffer): 400 coordinates of 0.5
awk 'BEGIN { for (i = 0; i < 400; i++) printf "0.5%s", i < 399 ? " " : "\r\n" }' > "$T/long"
tr -d '\r' < "$T/long" > "$T/long-lf"
same_out "discrepancy l2star $T/long" "discrepancy l2star $T/long-lf"
expect 2 'coordinates, expected 400' sh -c "cat '$T/long' '$T/lf' | $QRT discrepancy l2star"

# ---- numeric options: decimal digits only (0x hex for seeds) ---------------
c=$($QRT mwc --count 010 | wc -l)
[ "$c" -eq 10 ] || bad "mwc --count 010 printed $c lines, want 10 (decimal)"
c=$($QRT sample halton -n 010 | wc -l)
[ "$c" -eq 10 ] || bad "sample halton -n 010 printed $c points, want 10 (decimal)"
n=$((n + 2))
same_out "mwc --seed 010:0 --count 3" "mwc --seed 10:0 --count 3"
same_out "mwc --seed 0x10:0x1 --count 3" "mwc --seed 16:1 --count 3"
same_out "mwc --seed64 0xFFFFFFFFFFFFFFFF --count 3" "mwc --seed64 18446744073709551615 --count 3"
same_out "sample random -n 3 --seed 0x2a" "sample random -n 3 --seed 42"
same_out "sample random -n 3 --seed 007" "sample random -n 3 --seed 7"
tab=$(printf '\t')
# every option goes through the one parser (common/tool.c): all the bad forms
# on one option, a few on the others
for v in "$tab-1" " 5" "+5" "-1" "5 " "" "0x" "1e3" "18446744073709551616" "$tab" "5x"; do
	expect 2 'seed wants' $QRT sample random -n 3 --seed "$v"
done
for v in "$tab-1" " 5" "+5"; do
	expect 2 'seed64 wants' $QRT mwc --seed64 "$v"
	expect 2 'point count' $QRT sample halton -n "$v"
done
expect 2 'seed wants two 32-bit' $QRT mwc --seed "${tab}1:0"
expect 2 'seed wants two 32-bit' $QRT mwc --seed "1:${tab}0"
expect 2 'seed wants two 32-bit' $QRT mwc --seed "1:-0"
expect 2 'seed wants two 32-bit' $QRT mwc --seed "0x100000000:0"
# counts are decimal only
expect 2 'point count' $QRT sample halton -n 0x10
expect 2 '--count wants a number' $QRT mwc --count 0x10
expect 2 '--bits wants' $QRT index hilbert --bits 010x
expect 2 '--bits wants' $QRT index hilbert --bits " 4"
expect 2 '--spp wants' $QRT qs --map hilbert --spp "+16" --dims 2 --pixel 0,0
expect 2 '--pixel wants two' $QRT qs --map hilbert --spp 16 --dims 2 --pixel " 0,0"
expect 2 '--radius wants a number' $QRT sample poisson --radius " 0.1"
expect 2 '--seconds wants' $QRT optimize -n 4 --seconds "${tab}1"
expect 2 '--samples needs' $SELF --file "$T/lf" --samples "${tab}-1"
expect 2 '--samples needs' $SELF --file "$T/lf" --samples " 5"
expect 2 '--samples needs' $SELF --file "$T/lf" --samples 0x10
expect 2 '--seconds needs' $SELF --seconds " 1"
expect 2 "is not in 1..4096" $W "$B/zoneplate" --size "${tab}16"
expect 2 "is not in 2..4096" $W "$B/spinfan" --size "+16"
expect 2 "usage: discrepancy-compare" $W "$B/discrepancy-compare" "${tab}16"
expect 2 "usage: optimize-patterns" $W "$B/optimize-patterns" cost 1 "010x"

# ---- qrt-selftest --file: too short to assess ------------------------------
# rngtest's view keeps 4 bytes for its continuous test, then 2500-byte blocks
$QRT mwc --raw --bytes 3000 --seed64 5 > "$T/mwc3000"
for len in 1 2499 2500 2503; do
	head -c $len "$T/mwc3000" > "$T/short"
	expect 3 "too short to assess: $len bytes hold no FIPS 140-2 block (needs 2504)" \
		$SELF --file "$T/short" --json
	grep -q '"verdict": "SHORT"' "$T/out" && grep -q '"exit": 3' "$T/out" ||
		bad "--file of $len bytes: JSON verdict/exit: $(cat "$T/out")"
done
expect 3 "SHORT" $SELF --file "$T/short"
head -c 2504 "$T/mwc3000" > "$T/short"
n=$((n + 1))
if $SELF --file "$T/short" --json | grep -q '"verdict": "SHORT"'; then
	bad "2504 bytes (one rngtest block) is still SHORT"
fi

$QRT sample random -n 20 --seed 1 > "$T/pts"
$QRT mwc --raw --bytes 10000 > "$T/mwc10k"
# ---- usage errors: exit 2 and one line on stderr -------------------------
# usage1 CMD...: exit 2, exactly one stderr line, nothing on stdout
usage1() {
	n=$((n + 1))
	"$@" > "$T/out" 2> "$T/err"; rc=$?
	if [ "$rc" -ne 2 ] || [ "$(wc -l < "$T/err")" -ne 1 ] || [ -s "$T/out" ]; then
		bad "$*: exit $rc, want 2 with one stderr line: $(cat "$T/err")"
	fi
}
usage1 $SELF --bits 0 --file "$T/mwc10k"
usage1 $SELF --bits 9 --file "$T/mwc10k"
usage1 $SELF --samples abc
usage1 $SELF --samples 0
usage1 $SELF --no-such-option
usage1 $QRT entropy --source no-such-source --bytes 8
usage1 $QRT entropy --source pool --min-sources 0 --bytes 8
usage1 $QRT entropy --source pool --min-sources 99 --bytes 8

# ---- write errors: one line on stderr naming the output, exit non-zero -----
# full CMD...: CMD > /dev/full must exit non-zero with exactly one stderr line
full() {
	n=$((n + 1))
	"$@" > /dev/full 2> "$T/err"; rc=$?
	if [ "$rc" -eq 0 ]; then bad "$* > /dev/full exited 0"; return; fi
	if [ "$(wc -l < "$T/err")" -ne 1 ] ||
	   ! grep -q 'standard output: write error: No space left on device' "$T/err"; then
		bad "$* > /dev/full: stderr is not the one write-error line: $(cat "$T/err")"
	fi
}
full $QRT mwc --raw
full $QRT mwc --raw --lanes --bytes 100000
full $QRT mwc --count 100000
full $QRT mwc
full $QRT --help
full $QRT sample --help
full $QRT sample halton -n 100000
full $QRT sample random -n 3
full $QRT sample jitter -n 16
full $QRT sample poisson -n 50 --seed 1
full $QRT index hilbert --bits 8
full $QRT index morton --bits 1
full $QRT qs --map hilbert --spp 16 --dims 3 --pixel 1,2
full $QRT discrepancy star "$T/pts"
full $QRT discrepancy edge "$T/pts"
full $QRT optimize -n 4 --evals 50
full $QRT entropy --source os --bytes 4096
full $QRT entropy --source os --raw --bytes 100
full $QRT entropy --list
full $SELF --file "$T/mwc10k" --json
full $SELF --file "$T/mwc10k"
full $SELF --file "$T/mwc10k" --ent
full $SELF --file "$T/mwc10k" --rngtest
full $SELF --help
full $SELF --list
full $W "$B/zoneplate" --size 8 --reps 1 --no-images --no-timing
full $W "$B/spinfan" --size 8 --reps 1 --no-images --no-timing
# a file that cannot be written names the file
expect 1 "/dev/full: write error: No space left on device" $QRT optimize -n 4 --evals 50 --out /dev/full
expect 1 "optimize: $T: Is a directory" $QRT optimize -n 4 --evals 50 --out "$T"
# qrt-selftest --dump into a directory: named, errno, exit 1 whatever the
# verdict (the os source passes at 20000 samples: estimate about 6.4 > 5)
expect 1 "$T: write error: Is a directory" $SELF --source os --samples 20000 --dump "$T"
expect 1 "/dev/full: write error: No space left on device" $SELF --source os --samples 20000 --dump /dev/full
$SELF --source os --samples 20000 --dump "$T" >/dev/null 2>"$T/err"
n=$((n + 1))
[ "$(wc -l < "$T/err")" -eq 1 ] || bad "--dump into a directory: not one stderr line: $(cat "$T/err")"

# a closed pipe stays quiet: SIGPIPE as inherited, and SIGPIPE ignored (EPIPE)
quiet_pipe() {
	n=$((n + 1))
	sh -c "$* 2>'$T/err' | head -c 10 >/dev/null"
	[ -s "$T/err" ] && bad "$* | head -c 10: stderr: $(cat "$T/err")"
	n=$((n + 1))
	sh -c "trap '' PIPE; $* 2>'$T/err' | head -c 10 >/dev/null"
	[ -s "$T/err" ] && bad "$* | head -c 10 with SIGPIPE ignored: stderr: $(cat "$T/err")"
}
quiet_pipe $QRT mwc --raw
quiet_pipe $QRT mwc --raw --lanes
quiet_pipe $QRT sample halton -n 10000000
quiet_pipe $QRT entropy --source os --bytes 1000000
# and with EPIPE the output just ends: exit 0
for c in "mwc --raw" "sample halton -n 10000000" "index hilbert --bits 16"; do
	n=$((n + 1))
	sh -c "trap '' PIPE; { $QRT $c 2>/dev/null; echo \$? > '$T/rc'; } | head -c 10 >/dev/null"
	rc=$(cat "$T/rc")
	[ "$rc" = 0 ] || bad "$c into a closed pipe (EPIPE) exited $rc, want 0"
done
# a closed stdout is a write error once something is written to it
n=$((n + 1))
$QRT sample halton -n 3 >&- 2>"$T/err"; rc=$?
[ $rc = 1 ] && grep -q 'standard output: write error: Bad file descriptor' "$T/err" ||
	bad "sample halton >&-: exit $rc, $(cat "$T/err")"
n=$((n + 1))
$QRT discrepancy star /nonexistent >&- 2>"$T/err"; rc=$?
[ $rc = 2 ] && ! grep -q 'write error' "$T/err" || bad "nothing written to a closed stdout: exit $rc, $(cat "$T/err")"

# ---- hangs: the brute-force cost guard -------------------------------------
$QRT sample random -n 1000 -d 3 --seed 2 > "$T/p1000x3"
expect 2 'about 3e+12 steps.*limit of 1e+10; --force' $QRT discrepancy star --algorithm brute "$T/p1000x3"
# (in 3-D the default is the exact slab sweep, which needs no guard)
expect 0 '^0\.' $QRT discrepancy star "$T/p1000x3"
$QRT sample random -n 12 -d 16 --seed 2 > "$T/p12x16"
expect 2 '12 points in 16-D takes about 1.3e+20 steps' $QRT discrepancy star "$T/p12x16"
expect 2 'above the limit' $QRT discrepancy star --algorithm brute "$T/p12x16"
$QRT sample random -n 2200 --seed 2 > "$T/p2200"
expect 2 'edge: the brute force on 2200 points in 2-D takes about 1.1e+10 steps (n^3)' \
	$QRT discrepancy edge --algorithm brute "$T/p2200"
# below the limit it runs, and --force changes nothing but the guard
$QRT sample random -n 8 -d 3 --seed 2 > "$T/p8x3"
same_out "discrepancy star --algorithm brute $T/p8x3" "discrepancy star --algorithm brute --force $T/p8x3"
same_out "discrepancy edge --algorithm brute $T/pts" "discrepancy edge --algorithm brute --force $T/pts"

# ---- allocations: read first; stream the sequences -------------------------
# --samples 2^40: nothing is allocated beyond what the 10000-byte file holds
# (before, a 1 TiB malloc: "out of memory", or an ASan abort)
$SELF --file "$T/mwc10k" --json > "$T/j1"
big=1099511627776
if $SELF --file "$T/mwc10k" --samples $big --json > "$T/j2" 2> "$T/err"; then
	n=$((n + 1))
	for k in '"verdict"' '"estimators"' '"est_samples"'; do
		[ "$(grep -o "$k[^,]*" "$T/j1")" = "$(grep -o "$k[^,]*" "$T/j2")" ] ||
			bad "--samples $big changes $k: $(grep -o "$k[^,]*" "$T/j2")"
	done
elif grep -q 'samples needs a positive integer' "$T/err"; then
	# a 32-bit size_t: --samples stops at SIZE_MAX / 16
	expect 0 'verdict' $SELF --file "$T/mwc10k" --samples 268435455 --json
else
	bad "qrt-selftest --file --samples $big: $(cat "$T/err")"
fi
# 2^30 Halton points (16 GiB if held) stream: the first lines come at once
for s in "halton -n 1073741824" "halton -n 1073741824 -d 64" "hammersley -n 1099511627776" \
	"random -n 1099511627776 -d 1024" "sobol -n 4294967296 -d 8"; do
	n=$((n + 1))
	# shellcheck disable=SC2086
	got=$(timeout 60 sh -c "$QRT sample $s 2>'$T/err' | head -n 2")
	[ "$(printf '%s\n' "$got" | wc -l)" -eq 2 ] && [ ! -s "$T/err" ] ||
		bad "sample $s | head -n 2: '$got' $(cat "$T/err")"
done
expect 2 'above the 4294967296 points' $QRT sample sobol -n 4294967297
# what the halton stream prints is what the whole set was (first 3 of 5)
n=$((n + 1))
[ "$($QRT sample halton -n 5 -d 3 | head -n 3)" = "$($QRT sample halton -n 3 -d 3)" ] ||
	bad "halton -n 5 does not start with halton -n 3"

# ---- docs the tools print ----------------------------------------------------
expect 0 'method grid|dart|boundary' $QRT sample --help
expect 0 '--force' $QRT discrepancy --help
expect 0 'make deps demo' sh tests/fresh/readme_commands.sh first
expect 0 'make check' sh tests/fresh/readme_commands.sh test

[ $fail = 0 ] && echo "cli hardening: all $n checks passed"
exit $fail
