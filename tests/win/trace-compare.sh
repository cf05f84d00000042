#!/bin/sh
# SPDX-License-Identifier: MIT
# trace-compare.sh "WINE-COMMAND" QRT-TRACE.EXE HOST-QRT-TRACE WORKDIR: the
# Windows build of the ray tracer must render what the host build renders,
# byte for byte (PFM: Debian has no libpng for mingw), on one thread and on
# two (Windows threads), print the same plan, refuse a PNG name (exit 2,
# one line, before rendering) and a bad number (exit 2).
set -u
run=$1 exe=$2 host=$3 dir=$4
fail=0
# a small scene with every effect: time, lens, an area light, glossy
# bounces and roulette (plan of 9 effects)
args="all --size 24x16 --spp 4 --sampler sobol --seed 7"
# shellcheck disable=SC2086
"$host" $args -j 1 -o "$dir/trace-host.pfm" 2> "$dir/trace-host.err" ||
	{ echo "FAIL host qrt-trace $args: $(cat "$dir/trace-host.err")"; exit 1; }
for j in 1 2; do
	rm -f "$dir/trace-win$j.pfm"
	# shellcheck disable=SC2086
	$run "$exe" $args -j $j -o "$dir/trace-win$j.pfm" 2> "$dir/trace-win.err"
	st=$?
	if [ $st -ne 0 ]; then
		echo "FAIL qrt-trace.exe $args -j $j: exit status $st"; cat "$dir/trace-win.err"; fail=1
	elif ! cmp -s "$dir/trace-win$j.pfm" "$dir/trace-host.pfm"; then
		echo "FAIL qrt-trace.exe $args -j $j: the PFM differs from the host's" \
			"($(cmp "$dir/trace-win$j.pfm" "$dir/trace-host.pfm" 2>&1 | head -1))"
		fail=1
	elif ! tr -d '\r' < "$dir/trace-win.err" | cmp -s - "$dir/trace-host.err"; then
		echo "FAIL qrt-trace.exe $args -j $j: stderr differs: $(cat "$dir/trace-win.err")"
		fail=1
	else
		echo "ok   qrt-trace.exe $args -j $j: $(wc -c < "$dir/trace-host.pfm") bytes of PFM as on the host"
	fi
done
# no libpng: a PNG name is a usage error, one line, before any rendering
rm -f "$dir/trace-win.png"
$run "$exe" soft --size 8x8 --spp 1 -o "$dir/trace-win.png" > /dev/null 2> "$dir/trace-win.err"
st=$?
if [ $st -eq 2 ] && [ "$(wc -l < "$dir/trace-win.err")" -eq 1 ] &&
   grep -q "no libpng" "$dir/trace-win.err" && [ ! -e "$dir/trace-win.png" ]; then
	echo "ok   qrt-trace.exe -o x.png: refused (exit 2, one line, no file)"
else
	echo "FAIL qrt-trace.exe -o x.png: exit status $st, want 2 and one line: $(cat "$dir/trace-win.err")"
	fail=1
fi
$run "$exe" soft --spp 010x > /dev/null 2> "$dir/trace-win.err"
st=$?
if [ $st -eq 2 ]; then
	echo "ok   qrt-trace.exe --spp 010x: exit status 2"
else
	echo "FAIL qrt-trace.exe --spp 010x: exit status $st, want 2"; fail=1
fi
exit $fail
