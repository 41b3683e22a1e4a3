# gnuplot script written by paper/fig13/table.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal maxcols 2
set grid
$NS << EOD
0.7 20
0.8 20
0.95 20
0.5 22
0.6 22
0.7 22
0.8 22
0.95 22
0.666667 25
0.8 25
0.933333 25
0.598802 25
0.838323 25
0.958084 25
0.6 25
0.7 25
0.8 25
0.95 25
0.622222 25
0.711111 25
0.8 25
0.844444 25
0.888889 25
0.6 25
0.633333 25
0.666667 25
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
$SL << EOD
0.6 20
0.5 25
0.444444 25
0.533333 25
0.333333 25
0.4 25
0.533333 25
0.5 26
0.5 28
EOD
$NSL << EOD
EOD
$SLL << EOD
EOD
$Z << EOD
0.65 20 0.6 0.7
0.566068 25 0.533333 0.598802
0.55 26 0.5 0.6
0.55 28 0.5 0.6
EOD
set output 'phase_zones.svg.tmp'
set title '2D: measured basal condition and zone II per inclination (Fig. 13)'
set xlabel 'R_a'
set ylabel 'θ (deg)'
set xrange [0.3:1.02]
set offsets 0, 0, 1, 1
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 3 lc rgb 'gray40'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray40'
plot $Z using 1:2:3:4 with xerrorbars lw 6 lc rgb '#f2c14e' pt -1 title 'zone II (between b_{slip} and b_{non-slip})', $NS using 1:2 with points pt 7 lc rgb '#2a7f3f' title 'non-slip (v_{xb}/v_{xs} < 0.1)', $SL using 1:2 with points pt 5 lc rgb '#c0392b' title 'slip', NaN with lines dt 3 lc rgb 'gray40' title 'paper (3D, 30°): 0.51', NaN with lines dt 2 lc rgb 'gray40' title 'paper (3D, 30°): 0.62'
set output
system('mv phase_zones.svg.tmp phase_zones.svg')
