# The Stokes suite's grain quantities against R/l with the dummy-particle coupling (docs/validation.md,
# "Stokes suite": the values of its table, from docs/plots/stokes_report.py). Run from the repository root:
#   gnuplot docs/plots/stokes_convergence.gp
$conv << EOD
# R/l  array_drag  rotating_torque  free_spin  settling_speed  held_torque   (each |value / reference - 1|)
2 0.199 0.264 0.296 0.248 0.484
4 0.080 0.107 0.137 0.080 0.230
8 NaN 0.0433 NaN NaN NaN
EOD
$targets << EOD
2 0.10
4 0.03
EOD
set terminal pngcairo size 800,560 font ",11"
set output 'docs/img/stokes_convergence.png'
set logscale xy
set xrange [1.7:9.5]
set yrange [0.015:0.7]
set xtics (2, 4, 8)
set xlabel 'grain radius / lattice spacing, R/l'
set ylabel '|value / reference - 1|'
set termoption noenhanced
set title 'Stokes suite, dummy_particles: the grain quantities against R/l'
set key top right
plot $conv u 1:2 w lp pt 7 t 'array drag / Hasimoto', \
     '' u 1:3 w lp pt 5 t 'rotating torque / Stokes', \
     '' u 1:4 w lp pt 9 t 'free spin / (shear rate/2)', \
     '' u 1:5 w lp pt 11 t 'settling speed / Hasimoto', \
     '' u 1:6 w lp pt 13 t 'held grain in shear: torque / Stokes', \
     0.25*(2/x)**1.5 dt 2 lc rgb 'gray' t 'order 1.5 (the target)', \
     0.25*(2/x) dt 3 lc rgb 'gray' t 'order 1', \
     $targets u 1:2 w p pt 2 ps 2 lc rgb 'red' t 'targets (10 % at R/l = 2, 3 % at R/l = 4)'
