# gnuplot script written by paper/fig13/table.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 2
set grid
$NS << EOD
0.835824 22
0.835824 24
0.835824 26
0.835824 28
0.85858 28
0.686921 28
0.849351 28
0.658702 28
0.913518 28
0.639351 28
0.900008 28
0.703805 28
0.835824 30
EOD
$SL << EOD
EOD
$NSL << EOD
0.457715 28
0.436963 28
0.468794 28
0.859899 30
0.684563 30
0.849351 30
0.658702 30
0.921324 30
0.650078 30
0.900008 30
0.703805 30
0.468794 30
0.57735 30
0.793741 30
0.789061 30
0.750258 30
0.706603 30
0.634606 30
0.579397 30
0.857588 30
0.793385 30
EOD
$SLL << EOD
0.459213 30
0.436963 30
0.57735 30
0 30
EOD
$Z << EOD
0.523072 30 0.468794 0.57735
EOD
set output 'phase_zones.svg.tmp'
set title '3D: measured basal condition and zone II per inclination (Fig. 13)'
set xlabel 'R_a'
set ylabel 'θ (deg)'
set xrange [0.3:1.02]
set offsets 0, 0, 1, 1
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 3 lc rgb 'gray40'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray40'
plot $Z using 1:2:3:4 with xerrorbars lw 6 lc rgb '#f2c14e' pt -1 title 'zone II (between b_{slip} and b_{non-slip})', $NS using 1:2 with points pt 7 lc rgb '#2a7f3f' title 'non-slip (v_{xb}/v_{xs} < 0.1)', $SL using 1:2 with points pt 5 lc rgb '#c0392b' title 'slip', $NSL using 1:2 with points pt 6 lc rgb '#2a7f3f' title 'non-slip, last state (accelerating)', $SLL using 1:2 with points pt 4 lc rgb '#c0392b' title 'slip, last state (accelerating)', NaN with lines dt 3 lc rgb 'gray40' title 'paper (3D, 30°): 0.51', NaN with lines dt 2 lc rgb 'gray40' title 'paper (3D, 30°): 0.62'
set output
system('mv phase_zones.svg.tmp phase_zones.svg')
