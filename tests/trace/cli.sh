#!/bin/sh
# SPDX-License-Identifier: MIT
# qrt-trace from the shell: the plan line, usage and scene errors (one line
# on stderr, exit 2), write errors (one line, exit 1), the same image for
# -j 1, 2, 3, and PNG/PFM output. $TRACE is the program (with any wrapper).
set -u
TRACE=${TRACE:-./build/qrt-trace}
B=${B:-build}
T=$B/tests/trace/cli.$$
mkdir -p "$T"
trap 'rm -rf "$T"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# expect CODE LINES ARGS...: exit status CODE and LINES lines on stderr
expect() {
	code=$1; lines=$2; shift 2
	$TRACE "$@" > "$T/out" 2> "$T/err"
	rc=$?
	n=$(wc -l < "$T/err")
	[ "$rc" = "$code" ] || bad "qrt-trace $*: exit $rc, want $code ($(head -1 "$T/err"))"
	[ "$n" = "$lines" ] || bad "qrt-trace $*: $n lines on stderr, want $lines"
}

# usage errors: exit 2, one line
expect 2 1
expect 2 1 soft --bogus
expect 2 1 soft --size 10
expect 2 1 soft --size 0x10
expect 2 1 soft --size 16385x1
expect 2 1 soft --spp 0
expect 2 1 soft --spp x
expect 2 1 soft --spp
expect 2 1 soft --sampler nonesuch
expect 2 1 soft --sampler qs-hilbert --spp 8
expect 2 1 soft --plan some
expect 2 1 soft -j 0
expect 2 1 soft -j 257
expect 2 1 soft --seed -1
expect 2 1 soft aa
expect 2 1 soft --se x.png
expect 2 1 soft --spp 1 --se "$T/se.pfm"
expect 2 1 "$T/no-such-file"
# a bad scene file: exit 2 and FILE:LINE:COLUMN
printf 'camera eye 0 0 0 look 0 0 1 fov 40\nsphere center 0 0 -3 radius one material m\n' > "$T/bad.scene"
expect 2 1 "$T/bad.scene"
grep -q "^qrt-trace: $T/bad.scene:2:29: expected a number for 'radius', found 'one'\$" "$T/err" ||
	bad "bad scene message: $(cat "$T/err")"

# the plan is the first line on stderr
expect 0 1 soft --size 8x6 --spp 1 --sampler independent
[ "$(head -1 "$T/err")" = "plan: pixel:2 light0:2" ] || bad "soft plan: $(head -1 "$T/err")"
expect 0 1 aa --size 8x6 --spp 1 --plan all
[ "$(head -1 "$T/err")" = "plan: pixel:2 time:1 lens:2 light0:2" ] || bad "aa --plan all: $(head -1 "$T/err")"
# a scene file renders like the built-in it is
printf 'camera eye 0 1 3 look 0 0 0 fov 40\nmaterial m lambert color .5 .5 .5\nsphere center 0 0 0 radius 1 material m\nlight point position 0 3 3 intensity 9 9 9\n' > "$T/ok.scene"
expect 0 1 "$T/ok.scene" --size 8x8 --spp 1 -o "$T/ok.png"
[ "$(head -1 "$T/err")" = "plan: pixel:2" ] || bad "file scene plan: $(head -1 "$T/err")"
[ "$(od -An -c -N4 "$T/ok.png" | tr -d ' ')" = "211PNG" ] || bad "ok.png is not a PNG"

# the same image for -j 1, 2 and 3 (PFM bytes)
for j in 1 2 3; do
	expect 0 1 all --size 12x9 --spp 4 -j $j -o "$T/all$j.pfm"
done
cmp -s "$T/all1.pfm" "$T/all2.pfm" || bad "-j 2 image differs from -j 1"
cmp -s "$T/all1.pfm" "$T/all3.pfm" || bad "-j 3 image differs from -j 1"
[ "$(head -c 2 "$T/all1.pfm")" = "PF" ] || bad "all1.pfm is not a PFM"
# a reference: the rms line; against itself at the same seed, 0
expect 0 2 all --size 12x9 --spp 4 --ref "$T/all1.pfm"
grep -q '^rms: 0$' "$T/err" || bad "rms against itself: $(grep rms "$T/err")"
expect 0 5 all --size 12x9 --spp 4 --ref "$T/all1.pfm" --stats --sampler halton
grep -q '^time: all 12x9 spp 4 halton plan scene -j 1: cpu ' "$T/err" || bad "--stats: $(cat "$T/err")"
grep -q '^se: ' "$T/err" || bad "--stats: no se line"
grep -q '^draws: 14\.' "$T/err" || bad "--stats: draws: $(grep draws "$T/err")"
grep -q '^rms: 0$' "$T/err" && bad "halton and sobol give the same image"
expect 2 2 all --size 12x8 --spp 4 --ref "$T/all1.pfm"
expect 2 2 all --size 12x9 --spp 4 --ref "$T/bad.scene"
head -c 100 "$T/all1.pfm" > "$T/short.pfm"
expect 2 2 all --size 12x9 --spp 4 --ref "$T/short.pfm"

# write errors: the plan, then one line, exit 1 (a name ending in .pfm
# picks PFM, so /dev/full is reached through a link)
if [ -w /dev/full ]; then
	ln -s /dev/full "$T/full.pfm"
	expect 1 2 soft --size 8x8 --spp 2 -o /dev/full
	grep -q '^qrt-trace: cannot write /dev/full: ' "$T/err" || bad "PNG to /dev/full: $(cat "$T/err")"
	expect 1 2 soft --size 8x8 --spp 2 -o "$T/full.pfm"
	grep -q "^qrt-trace: cannot write $T/full.pfm: " "$T/err" || bad "PFM to /dev/full: $(cat "$T/err")"
	expect 1 2 soft --size 8x8 --spp 2 --se "$T/full.pfm"
fi
expect 1 2 soft --size 8x8 --spp 2 -o "$T/no/such/dir.png"

[ $fail -eq 0 ] && echo "qrt-trace CLI: all checks passed"
exit $fail
