# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.718563 -0.04
0.927778 -0.04
0.9 -0.04
EOD
$S1 << EOD
1 0.156407
EOD
$S2 << EOD
0.666667 0.0195625
0.8 0.0241956
0.933333 0.0671094
0.9375 0.035106
0.833333 0.0236035
0.789474 0.0288577
0.75 0.0649646
EOD
$S3 << EOD
0.598802 0.0682271
0.838323 0.0128276
0.958084 0.0720923
0.878947 0.0225015
0.835 0.0145978
EOD
$S4 << EOD
0.5 0.148286
0.6 0.069848
0.7 0.040269
0.8 0.0124535
0.95 0.00163053
EOD
$S5 << EOD
0.444444 0.16132
0.533333 0.105491
0.622222 0.0620681
0.711111 0.0380681
0.8 0.0246033
0.844444 0.0144684
0.888889 0.00516011
EOD
$S6 << EOD
0.333333 0.257112
0.4 0.192736
0.533333 0.101659
0.6 0.0726843
0.633333 0.0608853
0.666667 0.019271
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
plot $S0 using 1:2 with points pt 2 ps 1.2 lc rgb 'black' title 'arrested (no flow), drawn at -0.04', $S1 using 1:2 with points pt 6 ps 1 lc rgb 'gray40' title 'not steady (accelerating): last state', $S2 using 1:2 with points pt 7 ps 0.8 title 'Φ = 0.5', $S3 using 1:2 with points pt 7 ps 0.8 title 'Φ = 0.67', $S4 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1', $S5 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1.25', $S6 using 1:2 with points pt 7 ps 0.8 title 'Φ = 2'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S7 << EOD
0 0.0195625
0.2 0.0241956
0.4 0.0671094
0.6 0.035106
0.8 0.0236035
0.9 0.0288577
1 0.0649646
EOD
$S8 << EOD
0 0.0682271
0.4 0.0128276
0.6 0.0720923
0.9 0.0225015
1 0.0145978
EOD
$S9 << EOD
0 0.148286
0.2 0.069848
0.4 0.040269
0.6 0.0124535
0.9 0.00163053
EOD
$S10 << EOD
0 0.16132
0.2 0.105491
0.4 0.0620681
0.6 0.0380681
0.8 0.0246033
0.9 0.0144684
1 0.00516011
EOD
$S11 << EOD
0 0.257112
0.2 0.192736
0.6 0.101659
0.8 0.0726843
0.9 0.0608853
1 0.019271
EOD
set output 'ratio_vs_eps.svg.tmp'
set title 'base velocity against ε (Fig. 4)'
set xlabel 'ε'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.05:1.05]
plot $S7 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 0.5', $S8 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 0.67', $S9 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 1', $S10 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 1.25', $S11 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 2'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
