# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.457715 0.0851427
0.436963 0.0735572
0.468794 0.0424769
EOD
$S1 << EOD
0.85858 0.0327541
0.849351 0.0500675
0.913518 0.0444752
0.900008 0.0421814
EOD
$S2 << EOD
0.686921 0.040899
0.658702 0.0554113
0.835824 0.0304041
0.703805 0.0315818
EOD
$S3 << EOD
0.639351 0.0368921
EOD
set output 'ratio_vs_Ra.svg.tmp'
set title '3D: base velocity against R_a (Fig. 11, 12)'
set xlabel 'R_a'
set ylabel 'v_{xb} / v_{xs}'
set xrange [-0.02:1.02]
set yrange [-0.08:1.05]
set object 1 rect from graph 0, graph 0 to first 0.51, graph 1 fc rgb '#fbe3e1' fs solid noborder behind
set object 2 rect from first 0.51, graph 0 to first 0.62, graph 1 fc rgb '#fdf3d6' fs solid noborder behind
set object 3 rect from first 0.62, graph 0 to graph 1, graph 1 fc rgb '#e2f0e0' fs solid noborder behind
set label 11 'I: slip' at first 0.255, graph 0.96 center
set label 12 'II' at first 0.565, graph 0.96 center
set label 13 'III: non-slip' at first 0.81, graph 0.96 center
plot $S0 using 1:2 with points pt 6 ps 1 lc rgb 'gray40' title 'not steady (accelerating): last state', $S1 using 1:2 with points pt 7 ps 0.8 title 'Φ = 0.5', $S2 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1', $S3 using 1:2 with points pt 7 ps 0.8 title 'Φ = 2'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S4 << EOD
1 0.0327541
1.4 0.0500675
1.8 0.0444752
2 0.0421814
EOD
$S5 << EOD
1 0.040899
1.4 0.0554113
1.8 0.0304041
2 0.0315818
EOD
$S6 << EOD
1.8 0.0368921
EOD
set output 'ratio_vs_hb.svg.tmp'
set title 'base velocity against H_b / d (Fig. 4)'
set xlabel 'H_b / d'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.05:1.05]
plot $S4 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 0.5', $S5 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 1', $S6 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 2'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S7 << EOD
0.85858 0.514013
0.849351 0.516178
0.913518 0.514949
0.900008 0.513611
EOD
$S8 << EOD
0.686921 0.515018
0.658702 0.514451
0.835824 0.514909
0.703805 0.513992
EOD
$S9 << EOD
0.639351 0.51241
EOD
set output 'mu_vs_Ra.svg.tmp'
set title 'bulk effective friction of the steady flows'
set xlabel 'R_a'
set ylabel 'μ = -s_{xy} / s_{yy} (bulk)'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
plot $S7 using 1:2 with points pt 7 ps 0.8 title 'Φ = 0.5', $S8 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1', $S9 using 1:2 with points pt 7 ps 0.8 title 'Φ = 2'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
