# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.5 0.116072
0.6 0.0597482
0.7 0.0386281
0.5 0.141153
0.6 0.0727867
0.7 0.0382028
0.5 0.167835
0.6 0.0857415
0.7 0.0421327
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
plot $S0 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S1 << EOD
0 0.116072
0 0.141153
0 0.167835
0.2 0.0597482
0.2 0.0727867
0.2 0.0857415
0.4 0.0382028
0.4 0.0386281
0.4 0.0421327
EOD
set output 'ratio_vs_eps.svg.tmp'
set title 'base velocity against ε (Fig. 4)'
set xlabel 'ε'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.05:1.05]
plot $S1 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S2 << EOD
0.5 0.116072
0.6 0.0597482
0.7 0.0386281
EOD
$S3 << EOD
0.5 0.141153
0.6 0.0727867
0.7 0.0382028
EOD
$S4 << EOD
0.5 0.167835
0.6 0.0857415
0.7 0.0421327
EOD
set output 'sensitivity_mu_e.svg.tmp'
set title 'flow-base μ and e (Fig. 15)'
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
plot $S2 using 1:2 with points pt 7 ps 0.8 title 'μ = 0.5, e = 0.1', $S3 using 1:2 with points pt 7 ps 0.8 title 'μ = 0.5, e = 0.5', $S4 using 1:2 with points pt 7 ps 0.8 title 'μ = 0.5, e = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S5 << EOD
0.5 0.0211354
0.6 0.0106117
0.7 0.00176094
EOD
set output 'sigma_vs_Ra.svg.tmp'
set title 'spread of v_{xb}/v_{xs} over the flow-base μ and e (Fig. 15, Eq. 12-13)'
set xlabel 'R_a'
set ylabel 'σ_μ, σ_e'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
set yrange [0:*]
plot $S5 using 1:2 with points pt 7 ps 0.8 title 'σ_e (e_{base} = 0.1, 0.5, 1)'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S6 << EOD
0.5 0.459505
0.6 0.454876
0.7 0.460804
0.5 0.458593
0.6 0.457558
0.7 0.463039
0.5 0.452862
0.6 0.456684
0.7 0.45556
EOD
set output 'mu_vs_Ra.svg.tmp'
set title 'bulk effective friction of the steady flows'
set xlabel 'R_a'
set ylabel 'μ = -s_{xy} / s_{yy} (bulk)'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
plot $S6 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
