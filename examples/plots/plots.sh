#!/bin/sh
# SPDX-License-Identifier: MIT
# make plots: the figures of docs/experiments.md and docs/samplers.md, PNG in
# docs/img/. Every number drawn comes from the programs of this tree:
# build/zoneplate and build/spinfan (renders, sweeps, pattern dumps),
# build/qrt (library samplers and spatial maps); gnuplot draws, pgm2png
# (libpng) converts the error images. Usage: B=build sh examples/plots/plots.sh
set -eu
B=${B:-build}
IMG=${IMG:-docs/img}
T=$B/plots
mkdir -p "$T" "$IMG"
ZP=$B/zoneplate
SF=$B/spinfan
QRT=$B/qrt
P2P=$T/pgm2png
step() { echo "== plots: $*"; }
# run FILE CMD...: CMD > FILE, unless PLOTS_REUSE=1 and FILE exists (to
# redraw the figures from the last run's data without rerunning it)
run() {
	out=$1; shift
	if [ -n "${PLOTS_REUSE:-}" ] && [ -s "$out" ]; then return 0; fi
	"$@" > "$out"
}
# twelve distinguishable line styles for the curves
LINETYPES='
set linetype 1 lc rgb "#000000" pt 7
set linetype 2 lc rgb "#e41a1c" pt 5
set linetype 3 lc rgb "#377eb8" pt 9
set linetype 4 lc rgb "#4daf4a" pt 11
set linetype 5 lc rgb "#984ea3" pt 13
set linetype 6 lc rgb "#ff7f00" pt 7
set linetype 7 lc rgb "#a65628" pt 5
set linetype 8 lc rgb "#f781bf" pt 9
set linetype 9 lc rgb "#999999" pt 11
set linetype 10 lc rgb "#66c2a5" pt 13
set linetype 11 lc rgb "#1b9e77" pt 4
set linetype 12 lc rgb "#d4b000" pt 6
set linetype cycle 12
' 

# ---- sample patterns (slides 13, 17, 20, 22, 29-32, and samplers the talk has not)
step "sample patterns"
for n in 16 256; do
	for row in random jittered poisson hammersley-fixed optimized-fixed cmj; do
		"$ZP" --points "$row" --spp "$n" > "$T/pat_${row}_$n.dat"
	done
	"$QRT" sample sobol -n "$n" -d 2 --scramble owen --seed 1 > "$T/pat_sobol_$n.dat"
	"$QRT" sample halton -n "$n" -d 2 > "$T/pat_halton_$n.dat"
	"$QRT" sample pmj02 -n "$n" --seed 1 > "$T/pat_pmj02_$n.dat"
	gnuplot <<EOF
set terminal pngcairo size 960,1000 font "sans,11"
set output "$IMG/patterns$n.png"
set multiplot layout 3,3 title "$n samples in a pixel"
set size ratio -1
set xrange [0:1]; set yrange [0:1]
set xtics 0.25 format ""; set ytics 0.25 format ""; set grid front
unset key
ps = $n > 64 ? 0.5 : 1.2
f(r) = sprintf("$T/pat_%s_$n.dat", r)
set title "random"; plot f("random") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "jittered"; plot f("jittered") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "Poisson-disk (dart throwing)"; plot f("poisson") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "Hammersley (i/N, phi_2(i))"; plot f("hammersley-fixed") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "optimized (qrt\\\\_optimized\\\\_pattern)"; plot f("optimized-fixed") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "CMJ"; plot f("cmj") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "Sobol', Owen-scrambled"; plot f("sobol") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "Halton (2, 3)"; plot f("halton") using 1:2 with points pt 7 ps ps lc rgb "black"
set title "PMJ02"; plot f("pmj02") using 1:2 with points pt 7 ps ps lc rgb "black"
unset multiplot
EOF
done
for n in 4 8 16 64 256; do
	"$ZP" --points optimized-fixed --spp "$n" > "$T/opt_$n.dat"
done
gnuplot <<EOF
set terminal pngcairo size 1500,340 font "sans,11"
set output "$IMG/optimized.png"
set multiplot layout 1,5 title "edge-discrepancy-optimized patterns (qrt_optimized_pattern), slides 29-32"
set size ratio -1
set xrange [0:1]; set yrange [0:1]
set xtics 0.25 format ""; set ytics 0.25 format ""; set grid front
unset key
do for [n in "4 8 16 64 256"] {
	set title "N = ".n
	plot sprintf("$T/opt_%s.dat", n) using 1:2 with points pt 7 ps (n + 0 > 64 ? 0.5 : 1.2) lc rgb "black"
}
unset multiplot
EOF

# ---- the four pixel orders of slides 39-40 on a 16 x 16 grid
step "pixel orders"
for m in hilbert morton gray xor; do
	"$QRT" index "$m" --bits 4 > "$T/order_$m.dat"
done
gnuplot <<EOF
set terminal pngcairo size 900,940 font "sans,11"
set output "$IMG/orders.png"
set multiplot layout 2,2 title "index order i -> cell (j, k) of a 16 x 16 grid (qrt index MAP --bits 4); i = 0 is the large dot"
set size ratio -1
set xrange [0:16]; set yrange [0:16]
set xtics 4 format ""; set ytics 4 format ""; set grid
unset key
do for [m in "hilbert morton gray xor"] {
	set title (m eq "hilbert" ? "Hilbert curve" : m eq "morton" ? "interleaved j, k (Morton)" : m eq "gray" ? "interleaved Gray code" : "interleaved j, j xor k")
	plot sprintf("$T/order_%s.dat", m) using (\$2+0.5):(\$3+0.5) with lines lw 1.5 lc rgb "#3050a0", \
	     "" every ::0::0 using (\$2+0.5):(\$3+0.5) with points pt 7 ps 1.5 lc rgb "#b00020"
}
unset multiplot
EOF

# ---- renders: error images, error against local frequency
step "zone plate render (256x256, 2 x Nyquist)"
run "$T/zoneplate.txt" "$ZP" --nyq 2 --no-timing --out "$T/zp" --freq "$T/zp_freq.dat"
step "fan renders (256x256: the talk's fan, and turning 1 degree)"
run "$T/spinfan.txt" "$SF" --no-timing --out "$T/fan"
run "$T/spinfan_turn1.txt" "$SF" --turn 1 --no-timing --out "$T/slow"
"$P2P" "$T/zp/zoneplate_ref.pgm" "$IMG/zoneplate_ref.png"
for r in random jittered poisson hammersley hammersley-fixed optimized optimized-fixed cmj; do
	"$P2P" --diverging "$T/zp/zoneplate_${r}_err.pgm" "$IMG/zoneplate_${r}_err.png"
done
"$P2P" "$T/fan/spinfan_ref.pgm" "$IMG/spinfan_ref.png"
for r in random-time hammersley hammersley-fixed qs-hilbert qs-hilbert-fixed qs-row-major; do
	"$P2P" --diverging "$T/fan/spinfan_${r}_err.pgm" "$IMG/spinfan_${r}_err.png"
done
"$P2P" "$T/slow/spinfan_ref.pgm" "$IMG/spinfan_turn1_ref.png"
for r in qs-hilbert qs-row-major qs-hilbert-fixed qs-row-major-fixed; do
	"$P2P" --diverging "$T/slow/spinfan_${r}_err.pgm" "$IMG/spinfan_turn1_${r}_err.png"
done
gnuplot <<EOF
$LINETYPES
set terminal pngcairo size 900,600 font "sans,11"
set output "$IMG/zoneplate_freq.png"
set title "zone plate, 256x256, 16 samples per pixel\nRMS error against the local frequency (bins of 0.1, at least 100 pixels)"
set xlabel "local frequency at the pixel centre / pixel Nyquist rate"
set ylabel "RMS error in the bin"
set logscale y
set key bottom right box opaque
set grid
set yrange [0.0005:1]
rows = "random jittered poisson hammersley hammersley-fixed cmj optimized optimized-fixed"
# bins of fewer than 100 pixels (the far corners) are left out
plot for [i=1:words(rows)] "$T/zp_freq.dat" using "freq":(column("npix") >= 100 ? column(word(rows, i)) : 1/0) with linespoints lt i lw 1.5 ps 0.6 title word(rows, i)
EOF

# ---- RMS error against spp (4 ... 1024) and against time per pixel
step "spp sweeps (128x128; several minutes)"
run "$T/zp_sweep.txt" "$ZP" --size 128 --nyq 2 --no-timing --no-images --rows random \
	--sweep "$T/zp_sweep.dat"
run "$T/fan_sweep.txt" "$SF" --size 128 --no-timing --no-images --rows random-time \
	--sweep "$T/fan_sweep.dat"
run "$T/slow_sweep.txt" "$SF" --size 128 --turn 1 --no-timing --no-images --rows random-time \
	--sweep "$T/slow_sweep.dat"
for f in zp_sweep fan_sweep slow_sweep; do sed -n '/^RMS error against samples/,$p' "$T/$f.txt"; done
for s in zp fan slow; do
	case $s in
	zp) title="zone plate, 128x128, 2 x Nyquist";;
	fan) title="the talk's fan, 128x128";;
	slow) title="the talk's fan turning 1 degree, 128x128";;
	esac
	gnuplot <<EOF
$LINETYPES
set terminal pngcairo size 900,620 font "sans,11"
set output "$IMG/${s}_spp.png"
set title "$title\nRMS error against samples per pixel (fitted log-log slope)"
set xlabel "samples per pixel"; set ylabel "RMS error"
set logscale xy; set grid; set key bottom left box opaque
set xrange [3:1400]; set xtics (4, 16, 64, 256, 1024)
plot for [i=0:*] "$T/${s}_sweep.dat" index i using 1:2 with linespoints lt (i+1) lw 1.5 ps 0.9 title columnheader(1)
set output "$IMG/${s}_time.png"
set title "$title\nRMS error against time per pixel, 4 ... 1024 samples (one render each)"
set xlabel "ns per pixel (samples and shading)"
set xrange [*:*]; set xtics auto
plot for [i=0:*] "$T/${s}_sweep.dat" index i using 3:2 with linespoints lt (i+1) lw 1.5 ps 0.9 title columnheader(1)
EOF
done
step "done: $(ls "$IMG" | wc -l) files in $IMG"
