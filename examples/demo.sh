#!/bin/sh
# SPDX-License-Identifier: MIT
# make demo: the main job. Shows each part of qrt working on this machine.
# Output: the terminal, and files under $B/demo/ (named as they are written).
set -eu
B=${B:-build}
QRT="$B/qrt"
OUT="$B/demo"
mkdir -p "$OUT"

echo "== qrt $($QRT --version | cut -d' ' -f2): multiply-with-carry (a = 1965537969, b = 2^32)"
echo "-- known-answer check: seed (x, c) = (1, 2); outputs 1..4 against big-integer values"
got=$($QRT mwc --seed 1:2 --count 4 | tr '\n' ' ')
want="1965537971 509813699 3520708260 1492385279 "
if [ "$got" = "$want" ]; then echo "   ok: $got"; else echo "   MISMATCH: got $got want $want"; exit 1; fi
echo "-- a few outputs from --seed64 2026"
$QRT mwc --seed64 2026 --count 5 | sed 's/^/   /'
echo "-- throughput: 256 MiB of raw output through a pipe (single generator, then 32 lanes)"
for mode in "" "--lanes"; do
	t0=$(date +%s.%N)
	$QRT mwc --raw $mode --bytes 268435456 --seed64 1 | cat > /dev/null
	t1=$(date +%s.%N)
	echo "$t0 $t1 ${mode:-scalar}" | awk '{ printf "   %-8s %.0f MiB/s (including the pipe; make bench measures the generator alone)\n", $3, 256 / ($2 - $1) }'
done
echo "-- the mixed variant qrt_mwcx (passes TestU01 Crush; the talk's MWC fails two 3-D tests)"
$QRT mwc --mwcx --seed 1:2 --count 3 | sed 's/^/   /'
$QRT mwc --seed64 2026 --count 1000 > "$OUT/mwc-seed64-2026.txt"
echo "   1000 outputs written to $OUT/mwc-seed64-2026.txt"

echo
echo "== quasi-random samplers"
echo "-- 8 Halton points in 3 dimensions (bases 2, 3, 5)"
$QRT sample halton -n 8 -d 3 | sed 's/^/   /'
echo "-- Hilbert-curve order of a 4x4 grid: i j k"
$QRT index hilbert --bits 2 | tr '\n' ';' | sed 's/;/; /g; s/^/   /'; echo
echo "-- quasi-spectral samples of pixel (10, 20): x y phi2(i) phi3(i), index i through j xor k"
$QRT qs --map xor --spp 16 --dims 4 --pixel 10,20 | head -4 | sed 's/^/   /'
echo "-- Poisson-disk, radius 0.1 on the torus, written to $OUT/poisson-r0.1.txt"
$QRT sample poisson --radius 0.1 --toroidal > "$OUT/poisson-r0.1.txt"
echo "   $(wc -l < "$OUT/poisson-r0.1.txt") points"
echo "-- discrepancy of 256 points: Halton vs uniform random (star, edge)"
for m in halton random; do
	$QRT sample $m -n 256 > "$OUT/$m-256.txt"
	printf '   %-8s star %.4f  edge %.4f\n' $m \
		"$($QRT discrepancy star "$OUT/$m-256.txt")" "$($QRT discrepancy edge "$OUT/$m-256.txt")"
done
echo "-- the optimized 16-point pattern (shipped table) against 16 jittered points, edge discrepancy"
printf '   optimized %.4f   jittered %.4f\n' "$($QRT sample optimized -n 16 | $QRT discrepancy edge)" \
	"$($QRT sample jitter -n 16 | $QRT discrepancy edge)"

echo
echo "== entropy sources on this machine (qrt entropy --list)"
$QRT entropy --list | sed 's/^/   /'
echo "-- 32 conditioned bytes from the pool of every healthy source"
$QRT entropy --source pool --bytes 32 | od -An -tx1 | sed 's/^/  /'
echo "-- asking for a source this machine lacks says why, writes nothing, exits 1:"
set +e
$QRT entropy --source fwh --bytes 16 > "$OUT/fwh.bin"
rc=$?
set -e
echo "   exit status $rc, $(wc -c < "$OUT/fwh.bin") bytes written"

echo
echo "== qrt-selftest: every entropy source, briefly (2 s and 50000 samples each at most:"
echo "   short of the standard's 10^6, which plain qrt-selftest assesses in about two minutes)"
set +e
"$B/qrt-selftest" --seconds 2 --samples 50000 --json > "$OUT/selftest.json" 2>/dev/null
"$B/qrt-selftest" --seconds 2 --samples 50000 > "$OUT/selftest.txt" 2>&1
rc=$?
set -e
sed '/^$/,$d; s/^/   /' "$OUT/selftest.txt"
echo "   exit status $rc (0: every source tested passed); full report $OUT/selftest.txt, JSON $OUT/selftest.json"

echo
echo "== the talk's experiments, reduced to 64x64 (full size: make experiments; docs/experiments.md)"
"$B/zoneplate" --size 64 --nyq 2 --reps 1 --no-images
"$B/spinfan" --size 64 --reps 1 --no-images

echo
echo "== qrt-trace: the built-in scene 'all' (motion blur, depth of field, an area light, glossy"
echo "   bounces) at 128x128, 64 samples per pixel, Owen-scrambled Sobol' (docs/tracer.md)"
"$B/qrt-trace" all --size 128x128 --spp 64 --sampler sobol -j 2 --stats \
	-o "$OUT/trace-all.png" 2>&1 | sed 's/^/   /'
echo "   the image: $OUT/trace-all.png"
