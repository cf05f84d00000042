# SPDX-License-Identifier: MIT
# Plots the data of `optimize-patterns cost` (make optimize-cost): the edge
# discrepancy reached, over the best of the other patterns at the same N,
# against the optimizer's CPU time. gnuplot -e "data='IN'; out='OUT.png'"
set terminal pngcairo size 820,520 font ",11"
set output out
set logscale x
set xrange [0.01:*]
set xlabel "optimizer CPU time (s)"
set ylabel "edge discrepancy / best other pattern"
set title "Local-move optimizer: edge discrepancy reached against time"
set key top right
set grid
set yrange [0.5:1.3]
plot data index 0 using 1:3 with steps lw 2 title "N = 256", \
     data index 1 using 1:3 with steps lw 2 title "N = 1024", \
     data index 2 using 1:3 with steps lw 2 title "N = 4096", \
     1.0 with lines dt 2 lc rgb "black" title "best of Sobol'-Owen, PMJ02, CMJ, jittered (100 seeds each), Hammersley", \
     0.9 with lines dt 3 lc rgb "gray40" title "10% below"
