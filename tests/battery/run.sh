#!/bin/sh
# SPDX-License-Identifier: MIT
# make battery: the raw MWC stream through dieharder -a, then TestU01's
# SmallCrush (and Crush with CRUSH=1) where TestU01 is installed.
#
#   make battery [CRUSH=1] [SEED=S] [DH_GENS="mwc"] [TU_GENS="mwc mwcx ..."]
#                [DIEHARDER=0] [SRC_GENS="rdrand os"]
#
# SRC_GENS: entropy sources whose raw, health-tested samples also go through
# dieharder -a (default: rdrand os, the ones fast enough: about 200 and 40
# MB/s here; hwrng at 10 kB/s and the jitter sources are far too slow for
# dieharder's gigabytes and are assessed by qrt-selftest instead). An absent
# source is skipped with its reason.
#
# Generators: mwc (the talk's), mwcx (with output mixing), and their 32-lane
# batch fills mwc-lanes and mwcx-lanes. dieharder -a runs on DH_GENS
# (default: mwc; each run takes tens of minutes), SmallCrush on TU_GENS
# (default: all four), Crush (CRUSH=1) on CRUSH_GENS (default: mwc mwcx).
#
# Logs go to $B/battery/*.log; a summary of every test that is not a plain
# PASS is printed at the end. Exit status 1 means a suite could not run;
# statistical failures are reported, not turned into an exit status,
# because they are the result being measured (docs/mwc.md records them).
set -u
B=${B:-build}
SEED=${SEED:-0}
DH_GENS=${DH_GENS-mwc}
TU_GENS=${TU_GENS-mwc mwcx mwc-lanes mwcx-lanes}
CRUSH_GENS=${CRUSH_GENS-mwc mwcx}
CRUSH=${CRUSH:-0}
DIEHARDER=${DIEHARDER:-1}
SRC_GENS=${SRC_GENS-rdrand os}
out=$B/battery
harness=$B/battery/testu01_mwc
mkdir -p "$out"
status=0
summary=$out/summary.txt
: > "$summary"

note() { echo "$*" | tee -a "$summary"; }

# qrt mwc flags for a generator name
gen_flags() {
	case $1 in
	mwc) ;;
	mwc-lanes) echo --lanes ;;
	mwcx) echo --mwcx ;;
	mwcx-lanes) echo --mwcx --lanes ;;
	*) return 1 ;;
	esac
}

if [ "$DIEHARDER" = 1 ]; then
	if command -v dieharder > /dev/null 2>&1; then
		for g in $DH_GENS; do
			flags=$(gen_flags "$g") || { note "unknown generator $g"; status=1; continue; }
			log=$out/dieharder-$g.log
			echo "== $B/qrt mwc --raw $flags --seed64 $SEED | dieharder -a -g 200  (tens of minutes)"
			# dieharder closes stdin when done; qrt then stops quietly
			# shellcheck disable=SC2086
			"$B/qrt" mwc --raw $flags --seed64 "$SEED" |
				dieharder -a -g 200 > "$log" 2>&1
			rc=$?
			p=$(grep -c 'PASSED' "$log"); w=$(grep -c 'WEAK' "$log"); f=$(grep -c 'FAILED' "$log")
			note "dieharder $g seed64=$SEED: $p PASSED, $w WEAK, $f FAILED (exit $rc, log $log)"
			grep -E 'WEAK|FAILED' "$log" | sed 's/^/    /' | tee -a "$summary"
			[ "$rc" -eq 0 ] && [ "$p" -gt 0 ] || status=1
		done
	else
		note "dieharder not installed: run 'make deps'"
		status=1
	fi
fi

if [ "$DIEHARDER" = 1 ] && command -v dieharder > /dev/null 2>&1; then
	for src in $SRC_GENS; do
		log=$out/dieharder-source-$src.log
		if ! "$B/qrt" entropy --source "$src" --raw --bytes 16 > /dev/null 2> "$log"; then
			note "dieharder source $src: skipped, $(cat "$log")"
			continue
		fi
		echo "== $B/qrt entropy --source $src --raw | dieharder -a -g 200  (tens of minutes)"
		# an effectively endless stream; qrt stops when dieharder closes the pipe
		"$B/qrt" entropy --source "$src" --raw --bytes 1000000000000 2>/dev/null |
			dieharder -a -g 200 > "$log" 2>&1
		rc=$?
		p=$(grep -c 'PASSED' "$log"); w=$(grep -c 'WEAK' "$log"); f=$(grep -c 'FAILED' "$log")
		note "dieharder source $src: $p PASSED, $w WEAK, $f FAILED (exit $rc, log $log)"
		grep -E 'WEAK|FAILED' "$log" | sed 's/^/    /' | tee -a "$summary"
		[ "$rc" -eq 0 ] && [ "$p" -gt 0 ] || status=1
	done
fi

tu_inc=${TESTU01_INC:-/usr/include/testu01}
if [ -f "$tu_inc/bbattery.h" ] && [ ! -x "$harness" ]; then
	note "TestU01 is installed but $harness was not built (run it via make battery)"
	status=1
elif [ -f "$tu_inc/bbattery.h" ]; then
	for run in $(for g in $TU_GENS; do echo "small:$g"; done) \
		   $([ "$CRUSH" = 1 ] && for g in $CRUSH_GENS; do echo "crush:$g"; done); do
		bat=${run%%:*}
		g=${run#*:}
		log=$out/testu01-$bat-$g.log
		echo "== TestU01 $bat on $g seed64=$SEED"
		[ "$bat" = crush ] && echo "   (Crush takes about 20-25 minutes)"
		"$harness" "$g" "$bat" "$SEED" > "$log" 2>&1
		rc=$?
		if [ "$rc" -gt 1 ] || ! grep -q 'Summary results' "$log"; then
			note "TestU01 $bat $g: did not complete (exit $rc, log $log)"
			status=1
			continue
		fi
		# TestU01's summary lists every p-value outside [0.001, 0.999]
		sed -n '/Summary results/,$p' "$log" |
			grep -E '^ +[0-9]+ +[A-Za-z]|tests were passed|harness:' |
			sed "s/^/TestU01 $bat $g: /" | tee -a "$summary"
	done
	[ "$CRUSH" = 1 ] || note "Crush not run (it takes 20-25 minutes): make battery CRUSH=1"
else
	note "TestU01 not installed: skipped SmallCrush/Crush (Debian non-free libtestu01-0-dev)"
fi
echo "== summary ($summary)"
cat "$summary"
exit $status
