# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 3
set grid
$S0 << EOD
0.873364 0.0415649
0.85635 0.0520444
0.802893 0.0656341
0.684236 0.606796
0.610421 0.721005
0.457715 1.0002
0.894096 0.0793633
0.849351 0.0703712
0.766949 0.0900145
0.658702 0.229793
0.583283 0.4064
0.436963 0.443491
0.932402 0.0626069
0.913518 0.0485985
0.87773 0.0525226
0.843524 0.0454271
0.790281 0.0513836
0.639351 0.130512
0.930743 0.0583091
0.900008 0.0529325
0.845934 0.0520615
0.703805 0.0636752
0.632474 0.0927857
0.468794 0.79652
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
