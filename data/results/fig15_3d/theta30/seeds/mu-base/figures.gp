# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.847335 0.0437765
0.847335 0.0364665
0.847335 0.0349982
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
plot $S0 using 1:2 with points pt 6 ps 1 lc rgb 'gray40' title 'not steady (accelerating): last state'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
$S1 << EOD
0.847335 0.00383912
EOD
set output 'sigma_vs_Ra.svg.tmp'
set title 'spread of v_{xb}/v_{xs} over the flow-base μ and e (Fig. 15, Eq. 12-13)'
set xlabel 'R_a'
set ylabel 'σ_μ, σ_e'
set xrange [-0.02:1.02]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
set yrange [0:*]
plot $S1 using 1:2 with points pt 7 ps 0.8 title 'σ_μ (μ_{base} = 0.1, 0.5, 1), with unsteady flows'
set output
unset arrow
unset label
unset object
unset offsets
set autoscale
