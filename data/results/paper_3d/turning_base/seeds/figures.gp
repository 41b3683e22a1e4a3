# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.796714 0.0642981
0.692562 0.3453
0.602991 0.994996
0.784008 0.0862353
0.649224 0.208704
0.585966 0.215885
0.897084 0.0490055
0.847335 0.0477573
0.789136 0.0429853
0.821578 0.0559042
0.695232 0.0719575
0.61702 0.167775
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
