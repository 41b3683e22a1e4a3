# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp
set terminal svg size 720,520 dynamic
set key outside right
set grid
$S0 << EOD
0.5 0.0293245
0.9 0.0839989
0.9 0.0392063
0.9 0.0410622
0.9 0.0362702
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
set ylabel 'v_xb / v_xs'
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
set yrange [-0.05:1.05]
plot $S0 using 1:2 with points pt 7 ps 0.8 title 'not steady (arrested): last state', $S1 using 1:2 with points pt 7 ps 0.8 title 'theta = 20', $S2 using 1:2 with points pt 7 ps 0.8 title 'theta = 22', $S3 using 1:2 with points pt 7 ps 0.8 title 'theta = 25', $S4 using 1:2 with points pt 7 ps 0.8 title 'theta = 26', $S5 using 1:2 with points pt 7 ps 0.8 title 'theta = 28'
set output
unset arrow
unset label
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
set title 'base velocity against eps (Fig. 4)'
set xlabel 'eps'
set ylabel 'v_xb / v_xs'
set yrange [-0.05:1.05]
plot $S6 using 1:2 with linespoints pt 7 ps 0.8 title 'Phi = 1'
set output
unset arrow
unset label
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
set ylabel 'theta (deg)'
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 2 lc rgb 'gray'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray'
plot $S7 using 1:2 with points pt 7 ps 0.8 title 'non-slip (v_xb/v_xs < 0.1)', $S8 using 1:2 with points pt 7 ps 0.8 title 'slip'
set output
unset arrow
unset label
set autoscale
