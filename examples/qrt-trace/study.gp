# SPDX-License-Identifier: MIT
# The tracer study's figures (run by study.sh report). Variables from the
# command line: dir (plot data), img (output folder), scenes, techs, ptechs,
# stechs and nseeds (the techniques run with several seeds, how many).
load dir . '/labels.gp'

set terminal pngcairo size 900,640 font 'DejaVu Sans,11'
set grid
set key outside right top
set logscale xy
set format y '10^{%L}'
dat(s, t, p) = sprintf('%s/%s.%s.%s.dat', dir, s, t, p)
ident(t) = strstrt(t, '-') ? t[1:strstrt(t, '-') - 1] . '_' . t[strstrt(t, '-') + 1:] : t
sl(s, t) = value('slope_' . s . '_' . ident(t))
# solid for the scene's plan; each technique its own colour and point
tcolor(i) = word('#000000 #e41a1c #377eb8 #4daf4a #984ea3 #ff7f00 #a65628 #f781bf #999999 #1b9e77 #d95f02', i)

do for [s in scenes] {
	set output sprintf('%s/tracer-rms-%s.png', img, s)
	set title sprintf("%s: RMS error against samples per pixel (fitted slope in brackets)", s)
	set xlabel 'samples per pixel'
	set ylabel 'RMS error'
	set format x '%g'
	plot for [i = 1:words(techs)] dat(s, word(techs, i), 'scene') using 1:($2 > 0 ? $2 : 1/0) \
		with linespoints lw 1.5 pt (i % 13) + 1 lc rgb tcolor(i) \
		title sprintf('%s (%s)', word(techs, i), sl(s, word(techs, i)))

	set output sprintf('%s/tracer-time-%s.png', img, s)
	set title sprintf("%s: RMS error against CPU time per pixel", s)
	set xlabel 'CPU time per pixel (microseconds, sample generation included)'
	set format x '10^{%L}'
	plot for [i = 1:words(techs)] dat(s, word(techs, i), 'scene') using 3:($2 > 0 ? $2 : 1/0) \
		with linespoints lw 1.5 pt (i % 13) + 1 lc rgb tcolor(i) title word(techs, i)
}

# --plan all against the scene's plan: the RMS ratio, one panel per scene
set terminal pngcairo size 1500,900 font 'DejaVu Sans,10'
pdat(s, t) = sprintf('%s/%s.%s.plan.dat', dir, s, t)
unset logscale y
set format y '%g'
set format x '%g'
set xlabel 'samples per pixel'
set ylabel 'ratio'
set key inside top right
set output sprintf('%s/tracer-plan-rms.png', img)
set multiplot layout 2,3 title \
	sprintf("RMS error with --plan all / with the scene's own plan (1: no cost in accuracy; %s: mean square over %d seeds)", stechs, nseeds)
do for [s in scenes] {
	set title s
	plot for [i = 1:words(ptechs)] pdat(s, word(ptechs, i)) using 1:2 \
		with linespoints lw 1.5 pt (i % 13) + 1 lc rgb tcolor(i) title word(ptechs, i)
}
unset multiplot
