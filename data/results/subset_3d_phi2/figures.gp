# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
set terminal svg size 720,520 dynamic
set key outside right
set grid
$S0 << EOD
0.650078 0.0423247
0.459213 0.214146
EOD
set output 'ratio_vs_Ra.svg.tmp'
set title '3D: base velocity against R_a (Fig. 11, 12)'
set xlabel 'R_a'
set ylabel 'v_xb / v_xs'
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
set yrange [-0.05:1.05]
plot $S0 using 1:2 with points pt 7 ps 0.8 title 'not steady (accelerating): last state'
set output
unset arrow
unset label
set autoscale
