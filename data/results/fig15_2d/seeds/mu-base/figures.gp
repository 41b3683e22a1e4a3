# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.5 0.999434
EOD
$S1 << EOD
0.6 0.187294
0.7 0.0617349
0.5 0.141153
0.6 0.0727867
0.7 0.0382028
0.5 0.11581
0.6 0.0674155
0.7 0.038703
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
plot $S0 using 1:2 with points pt 6 ps 1 lc rgb 'gray40' title 'not steady (accelerating): last state', $S1 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S2 << EOD
0 0.11581
0 0.141153
0.2 0.0674155
0.2 0.0727867
0.2 0.187294
0.4 0.0382028
0.4 0.038703
0.4 0.0617349
EOD
set output 'ratio_vs_eps.svg.tmp'
set title 'base velocity against ε (Fig. 4)'
set xlabel 'ε'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.05:1.05]
plot $S2 using 1:2 with linespoints pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S3 << EOD
0.6 0.187294
0.7 0.0617349
EOD
$S4 << EOD
0.5 0.141153
0.6 0.0727867
0.7 0.0382028
EOD
$S5 << EOD
0.5 0.11581
0.6 0.0674155
0.7 0.038703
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
plot $S3 using 1:2 with points pt 7 ps 0.8 title 'μ = 0.1, e = 0.5', $S4 using 1:2 with points pt 7 ps 0.8 title 'μ = 0.5, e = 0.5', $S5 using 1:2 with points pt 7 ps 0.8 title 'μ = 1, e = 0.5'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S6 << EOD
0.6 0.0552887
0.7 0.0109771
EOD
$S7 << EOD
0.5 0.410701
EOD
set output 'sigma_vs_Ra.svg.tmp'
set title 'spread of v_{xb}/v_{xs} over the flow-base μ and e (Fig. 15, Eq. 12-13)'
set xlabel 'R_a'
set ylabel 'σ_μ, σ_e'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
set yrange [0:*]
plot $S6 using 1:2 with points pt 7 ps 0.8 title 'σ_μ (μ_{base} = 0.1, 0.5, 1)', $S7 using 1:2 with points pt 7 ps 0.8 title 'σ_μ (μ_{base} = 0.1, 0.5, 1), with unsteady flows'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S8 << EOD
0.6 0.453862
0.7 0.459193
0.5 0.458593
0.6 0.457558
0.7 0.463039
0.5 0.452917
0.6 0.456268
0.7 0.463684
EOD
set output 'mu_vs_Ra.svg.tmp'
set title 'bulk effective friction of the steady flows'
set xlabel 'R_a'
set ylabel 'μ = -s_{xy} / s_{yy} (bulk)'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
plot $S8 using 1:2 with points pt 7 ps 0.8 title 'Φ = 1'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
