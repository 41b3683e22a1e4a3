# gnuplot script written by paper/fig4_3d/table.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,540 dynamic
set key outside bottom center horizontal
set grid
$S0 << EOD
1 0.200713 0.793741 0.0444216
1 0.300197 0.789061 0.0354462
1 0.350811 0.750258 0.0422145
1 0.39968 0.706603 0.0419678
1 0.499164 0.634606 0.0496167
1 0.599265 0.579397 0.09913
EOD
$S1 << EOD
0.999989 0.411898 0.85858 0.0327541
1.36988 0.481711 0.849351 0.0500675
1.79928 0.146608 0.913518 0.0444752
1.99451 0.390954 0.900008 0.0421814
EOD
$S2 << EOD
0.999995 0.418879 0.686921 0.040899
1.39676 0.457276 0.658702 0.0554113
1.79634 0.18675 0.835824 0.0304041
1.99922 0.389208 0.703805 0.0315818
EOD
$S3 << EOD
0.999999 0.420188 0.457715 0.0851427
1.39947 0.462949 0.436963 0.0735572
1.99999 0.395753 0.468794 0.0424769
EOD
$S4 << EOD
1.79965 0.188059 0.639351 0.0368921
EOD
$S5 << EOD
0.999987 0.404916 0.85635 0.0309022
1.36988 0.481711 0.849351 0.0563594
1.79928 0.146608 0.913518 0.0520044
1.99451 0.390954 0.900008 0.0460856
EOD
$S6 << EOD
0.999996 0.42237 0.684236 0.0446722
1.39676 0.457276 0.658702 0.0616367
1.79996 0.172788 0.843524 0.0296084
1.99922 0.389208 0.703805 0.0353928
EOD
$S7 << EOD
0.999999 0.420188 0.457715 0.181449
1.39947 0.462949 0.436963 0.109098
1.79965 0.188059 0.639351 0.0376307
1.99999 0.395753 0.468794 0.0640598
EOD
$S8 << EOD
1.8165 0.199162 0.857588 0.0574309
1.8165 0.300522 0.793385 0.049313
EOD
set output 'ratio_vs_hb.svg.tmp'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.02:1.02]
set title '3D: base velocity against H_b/d (Fig. 4a)'
set xlabel 'H_b / d'
set xrange [0.9:2.1]
set arrow 1 from 1.8, graph 0 to 1.8, graph 1 nohead dt 3 lc rgb 'gray40'
plot $S0 using 1:4 with points pt 4 ps 0.9 lc rgb '#c0392b' title 'random layer, Φ = 1, 30° (last state)', $S1 using 1:4 with linespoints pt 7 ps 0.9 lc rgb '#2a5f9f' title 'Φ = 0.5, 28°', $S2 using 1:4 with linespoints pt 7 ps 0.9 lc rgb '#c0392b' title 'Φ = 1, 28°', $S3 using 1:4 with linespoints pt 6 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 28° (last state)', $S4 using 1:4 with linespoints pt 7 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 28°', $S5 using 1:4 with linespoints pt 8 ps 0.9 lc rgb '#2a5f9f' title 'Φ = 0.5, 30° (last state)', $S6 using 1:4 with linespoints pt 8 ps 0.9 lc rgb '#c0392b' title 'Φ = 1, 30° (last state)', $S7 using 1:4 with linespoints pt 8 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 30° (last state)', $S8 using 1:4 with points pt 12 ps 0.9 lc rgb '#c0392b' title 'two layers, Φ = 1, 30° (last state)', 0.7 with lines dt 2 lc rgb 'gray40' title 'paper, Φ = 2: about 0.7'
unset arrow 1
set output
system('mv ratio_vs_hb.svg.tmp ratio_vs_hb.svg')
set output 'ratio_vs_eta_s.svg.tmp'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.02:1.02]
set title '3D: base velocity against η_s (Fig. 4b)'
set xlabel 'η_s'
set autoscale x
set arrow 1 from 0.2, graph 0 to 0.2, graph 1 nohead dt 3 lc rgb 'gray40'
plot $S0 using 2:4 with points pt 4 ps 0.9 lc rgb '#c0392b' title 'random layer, Φ = 1, 30° (last state)', $S1 using 2:4 with points pt 7 ps 0.9 lc rgb '#2a5f9f' title 'Φ = 0.5, 28°', $S2 using 2:4 with points pt 7 ps 0.9 lc rgb '#c0392b' title 'Φ = 1, 28°', $S3 using 2:4 with points pt 6 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 28° (last state)', $S4 using 2:4 with points pt 7 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 28°', $S5 using 2:4 with points pt 8 ps 0.9 lc rgb '#2a5f9f' title 'Φ = 0.5, 30° (last state)', $S6 using 2:4 with points pt 8 ps 0.9 lc rgb '#c0392b' title 'Φ = 1, 30° (last state)', $S7 using 2:4 with points pt 8 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 30° (last state)', $S8 using 2:4 with points pt 12 ps 0.9 lc rgb '#c0392b' title 'two layers, Φ = 1, 30° (last state)', 0.7 with lines dt 2 lc rgb 'gray40' title 'paper, Φ = 2: about 0.7'
unset arrow 1
set output
system('mv ratio_vs_eta_s.svg.tmp ratio_vs_eta_s.svg')
set output 'ratio_vs_Ra.svg.tmp'
set ylabel 'v_{xb} / v_{xs}'
set yrange [-0.02:1.02]
set title '3D: base velocity against R_a (Fig. 11a)'
set xlabel 'R_a'
set xrange [0.3:1.02]
set arrow 1 from 0.51, graph 0 to 0.51, graph 1 nohead dt 3 lc rgb 'gray40'
set arrow 2 from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray40'
plot $S0 using 3:4 with points pt 4 ps 0.9 lc rgb '#c0392b' title 'random layer, Φ = 1, 30° (last state)', $S1 using 3:4 with points pt 7 ps 0.9 lc rgb '#2a5f9f' title 'Φ = 0.5, 28°', $S2 using 3:4 with points pt 7 ps 0.9 lc rgb '#c0392b' title 'Φ = 1, 28°', $S3 using 3:4 with points pt 6 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 28° (last state)', $S4 using 3:4 with points pt 7 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 28°', $S5 using 3:4 with points pt 8 ps 0.9 lc rgb '#2a5f9f' title 'Φ = 0.5, 30° (last state)', $S6 using 3:4 with points pt 8 ps 0.9 lc rgb '#c0392b' title 'Φ = 1, 30° (last state)', $S7 using 3:4 with points pt 8 ps 0.9 lc rgb '#27ae60' title 'Φ = 2, 30° (last state)', $S8 using 3:4 with points pt 12 ps 0.9 lc rgb '#c0392b' title 'two layers, Φ = 1, 30° (last state)', 0.7 with lines dt 2 lc rgb 'gray40' title 'paper, Φ = 2: about 0.7'
set output
system('mv ratio_vs_Ra.svg.tmp ratio_vs_Ra.svg')
