# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.5 -0.04
0.9 -0.04
0.9 -0.04
0.9 -0.04
0.9 -0.04
EOD
$S1 << EOD
0.6 0.550417
0.7 0.0524838
0.8 0.0073469
0.95 0.000323842
1 5.50877e-05
EOD
$S2 << EOD
0.5 -6.91113e-05
0.6 0.0597381
0.7 0.0428864
0.8 0.00665358
0.95 -2.21786e-05
1 -1.28222e-05
EOD
$S3 << EOD
0.5 0.144807
0.6 0.070289
0.7 0.0411196
0.8 0.0124141
0.95 0.000876122
1 0.135317
EOD
$S4 << EOD
0.5 0.14106
0.6 0.0719725
0.7 0.0435732
0.8 0.0165164
0.95 0.0018309
1 0.14972
EOD
$S5 << EOD
0.5 0.167224
0.6 0.0937332
0.7 0.0400776
0.8 0.0168586
0.9 0.000193846
0.95 0.00226003
1 0.175744
EOD
set output 'ratio_vs_Ra.svg.tmp'
set title '2D: base velocity against R_a (Fig. 11, 12)'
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
plot $S0 using 1:2 with points pt 2 ps 1.2 lc rgb 'black' title 'arrested (no flow), drawn at -0.04', $S1 using 1:2 with points pt 7 ps 0.8 title 'θ = 20', $S2 using 1:2 with points pt 7 ps 0.8 title 'θ = 22', $S3 using 1:2 with points pt 7 ps 0.8 title 'θ = 25', $S4 using 1:2 with points pt 7 ps 0.8 title 'θ = 26', $S5 using 1:2 with points pt 7 ps 0.8 title 'θ = 28'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S6 << EOD
0 -6.91113e-05
0 0.14106
0 0.144807
0 0.167224
0.2 0.0597381
0.2 0.070289
0.2 0.0719725
0.2 0.0937332
0.2 0.550417
0.4 0.0400776
0.4 0.0411196
0.4 0.0428864
0.4 0.0435732
0.4 0.0524838
0.6 0.00665358
0.6 0.0073469
0.6 0.0124141
0.6 0.0165164
0.6 0.0168586
0.8 0.000193846
0.9 -2.21786e-05
0.9 0.000323842
0.9 0.000876122
0.9 0.0018309
0.9 0.00226003
1 -1.28222e-05
1 5.50877e-05
1 0.135317
1 0.14972
1 0.175744
EOD
set output 'ratio_vs_eps.svg.tmp'
set title 'base velocity against ε (Fig. 4)'
set xlabel 'ε'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.05:1.05]
plot $S6 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S7 << EOD
0.7 20
0.8 20
0.95 20
1 20
0.5 22
0.6 22
0.7 22
0.8 22
0.95 22
1 22
0.6 25
0.7 25
0.8 25
0.95 25
0.6 26
0.7 26
0.8 26
0.95 26
0.6 28
0.7 28
0.8 28
0.9 28
0.95 28
EOD
$S8 << EOD
0.6 20
0.5 25
1 25
0.5 26
1 26
0.5 28
1 28
EOD
set output 'phase_diagram.svg.tmp'
set title 'measured basal condition (Fig. 13)'
set xlabel 'R_a'
set ylabel 'θ (deg)'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
set offsets 0, 0, graph 0.05, graph 0.05
plot $S7 using 1:2 with points pt 7 ps 0.8 title 'non-slip (v_{xb}/v_{xs} < 0.1)', $S8 using 1:2 with points pt 7 ps 0.8 title 'slip'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
