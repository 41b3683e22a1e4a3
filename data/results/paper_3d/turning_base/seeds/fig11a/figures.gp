# gnuplot script written by paper/discrepancies_3d/table_seeds.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal
set grid
set output 'ratio_vs_Ra.svg.tmp'
set title '3D, turning base: base velocity against R_a at 6 s (Fig. 11a), two seeds for Sets 3-5'
set xlabel 'R_a'
set ylabel 'v_{xb} / v_{xs}'
set xrange [0.3:1.02]
set yrange [-0.02:1.05]
set arrow 1 from 0.51, graph 0 to 0.51, graph 1 nohead dt 3 lc rgb 'gray40'
set arrow 2 from 0.62, graph 0 to 0.62, graph 1 nohead dt 2 lc rgb 'gray40'
plot 'ratio_vs_Ra.dat' using 1:($5 > 1 ? $3 : 1/0):2:4 with xyerrorbars pt 7 lc rgb 'black' title 'Sets 3-5: mean of two seeds, half their difference', 'ratio_vs_Ra.dat' using 1:($5 == 1 ? $3 : 1/0) with points pt 6 lc rgb 'gray30' title 'Sets 1, 2, 6: one seed'
set output
system('mv ratio_vs_Ra.svg.tmp ratio_vs_Ra.svg')
