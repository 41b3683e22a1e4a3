# gnuplot script written by paper/rheology/basal_friction.py; rerun with: gnuplot figures.gp
set encoding utf8
set terminal svg size 720,560 dynamic
set key outside bottom center horizontal
set grid
set output 'basal_friction.svg.tmp'
set datafile separator ','
set xlabel 't after the tilt (s)'
set ylabel 'mu_b = tan(theta) - a / (g cos(theta))'
plot 'basal_friction.csv' using (strcol(1) eq '22deg' ? $3 : 1/0):5 with lines lw 2 lc 1 title '22deg' noenhanced, 0.404026 with lines dt 2 lc 1 notitle, 'basal_friction.csv' using (strcol(1) eq '24deg' ? $3 : 1/0):5 with lines lw 2 lc 2 title '24deg' noenhanced, 0.445229 with lines dt 2 lc 2 notitle, 'basal_friction.csv' using (strcol(1) eq '26deg' ? $3 : 1/0):5 with lines lw 2 lc 3 title '26deg' noenhanced, 0.487733 with lines dt 2 lc 3 notitle, 'basal_friction.csv' using (strcol(1) eq '28deg' ? $3 : 1/0):5 with lines lw 2 lc 4 title '28deg' noenhanced, 0.531709 with lines dt 2 lc 4 notitle, 'basal_friction.csv' using (strcol(1) eq '30deg' ? $3 : 1/0):5 with lines lw 2 lc 5 title '30deg' noenhanced, 0.577350 with lines dt 2 lc 5 notitle, 'basal_friction.csv' using (strcol(1) eq '30deg_pair_dem' ? $3 : 1/0):5 with lines lw 2 lc 6 title '30deg_pair_dem' noenhanced, 0.577350 with lines dt 2 lc 6 notitle, 'basal_friction.csv' using (strcol(1) eq '30deg_pair_lammps' ? $3 : 1/0):5 with lines lw 2 lc 7 title '30deg_pair_lammps' noenhanced, 0.577350 with lines dt 2 lc 7 notitle
set output
system('mv basal_friction.svg.tmp basal_friction.svg')
