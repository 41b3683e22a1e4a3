# gnuplot script written by paper/fig15/table.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,520 dynamic
set key outside bottom center horizontal
set grid
$MU << EOD
0.5 0.41070121
0.6 0.055288669
0.7 0.01097713
EOD
$E << EOD
0.5 0.02113542
0.6 0.010611721
0.7 0.0017609356
EOD
set output 'sigma_mu_e_vs_Ra.svg.tmp'
set title '2D, Set 11 and the flat plane at 25°: σ_μ and σ_e against R_a (Fig. 15)'
set xlabel 'R_a'
set ylabel 'standard deviation of v_{xb}/v_{xs}'
set xrange [-0.03:1.03]
set arrow from 0.51, graph 0 to 0.51, graph 1 nohead dt 3 lc rgb 'gray40'
set arrow from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray40'
plot $MU using 1:2 with points pt 7 lc rgb '#c0392b' title 'σ_μ (μ-base 0.1, 0.5, 1)', $E using 1:2 with points pt 6 lc rgb '#2a5f9f' title 'σ_e (e-base 0.1, 0.5, 1)'
set output
system('mv sigma_mu_e_vs_Ra.svg.tmp sigma_mu_e_vs_Ra.svg')
