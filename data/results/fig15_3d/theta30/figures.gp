# gnuplot script written by paper/fig15/table.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,520 dynamic
set key outside bottom center horizontal
set grid
$MU << EOD
0 0.23912991
0.457715 0.32589385
0.639351 0.014017364
0.684236 0.015885766
0.843524 0.0071249817
EOD
$E << EOD
0 0.058013339
0.457715 0.010283713
0.639351 0.0019405784
0.684236 0.0019050612
0.843524 0.0054222374
EOD
set output 'sigma_mu_e_vs_Ra.svg.tmp'
set title '3D, poured bases of Set 10 and the flat plane at 30°: σ_μ and σ_e against R_a (Fig. 15)'
set xlabel 'R_a'
set ylabel 'standard deviation of v_{xb}/v_{xs}'
set xrange [-0.03:1.03]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 3 lc rgb 'gray40'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray40'
plot $MU using 1:2 with points pt 7 lc rgb '#c0392b' title 'σ_μ (μ-base 0.1, 0.5, 1)', $E using 1:2 with points pt 6 lc rgb '#2a5f9f' title 'σ_e (e-base 0.1, 0.5, 1)'
set output
system('mv sigma_mu_e_vs_Ra.svg.tmp sigma_mu_e_vs_Ra.svg')
