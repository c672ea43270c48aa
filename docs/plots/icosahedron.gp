# Icosahedron in Couette flow (paper §5.2, Figs. 14–16): called by run_validation.sh, one plot per call.
#   gnuplot -e "mode='drag'; ..." icosahedron.gp
# Variables, set with -e:
#   mode     'drag'   (fixed grain: F_x(t) of the body_force monitor 'body_force', column body_force_x)
#            'torque' (fixed grain: T_z(t), column body_torque_z)
#            'vel'    (free grain: v_x(t), column body_velocity_x)
#            'spin'   (free grain: ω_z(t), column body_angular_velocity_z)
#   out      PNG file to write
#   files, labels   space-separated lists, one entry per run: series.csv, legend (no spaces)
# Reference lines (method.md §5): drag 6πηR_t U = 14.63 µN unbounded, × Faxén K = 1.206 = 17.65 µN between the
# walls; torque 8πηR_r³γ̇/2 = 2.93 µN·µm (about −z); free grain v = 5.0 m/s, ω_z = −γ̇/2 = −0.25 µs⁻¹ (the paper's
# Fig. 16 expects γ̇ = 0.5 µs⁻¹).

set terminal pngcairo size 900,600 enhanced font ',11'
set output out
set datafile separator ','
set key bottom right box opaque
set grid
set xlabel 'time t [µs]'
set xrange [0:*]

col(name) = name
n = words(files)

if (mode eq 'drag') {
  set title 'fixed icosahedron: drag F_x on the grain'
  set ylabel 'F_x [µN]'
  set yrange [0:25]
  plot for [i=1:n] word(files, i) using ($1*1e6):(column('body_force_x')*1e6) with lines lw 2 \
         title word(labels, i) noenhanced, \
       14.63 with lines lw 1 dt 2 lc rgb 'black' title 'Stokes, unbounded: 6πηR_tU = 14.63 µN', \
       17.65 with lines lw 1 dt 4 lc rgb 'black' title 'with Faxén wall factor K = 1.206: 17.65 µN'
}

if (mode eq 'torque') {
  set title 'fixed icosahedron: torque T_z on the grain'
  set ylabel 'T_z [µN·µm]'
  set yrange [-10:2]
  set key top right
  plot for [i=1:n] word(files, i) using ($1*1e6):(column('body_torque_z')*1e12) with lines lw 2 \
         title word(labels, i) noenhanced, \
       -2.93 with lines lw 1 dt 2 lc rgb 'black' title 'Stokes: −8πηR_r^3 γ̇/2 = −2.93 µN·µm', \
       -5.86 with lines lw 1 dt 4 lc rgb 'gray40' title "paper's Eq. 41 (2× too high): −5.86 µN·µm"
}

if (mode eq 'vel') {
  set title 'free icosahedron: velocity v_x of the grain'
  set ylabel 'v_x [m/s]'
  set yrange [0:7]
  plot for [i=1:n] word(files, i) using ($1*1e6):(column('body_velocity_x')) with lines lw 2 \
         title word(labels, i) noenhanced, \
       5.0 with lines lw 1 dt 2 lc rgb 'black' title 'midplane fluid velocity 5.0 m/s'
}

if (mode eq 'spin') {
  set title 'free icosahedron: angular velocity ω_z of the grain'
  set ylabel 'ω_z [1/µs]'
  set yrange [-1:0.2]
  set key top right
  plot for [i=1:n] word(files, i) using ($1*1e6):(column('body_angular_velocity_z')*1e-6) with lines lw 2 \
         title word(labels, i) noenhanced, \
       -0.25 with lines lw 1 dt 2 lc rgb 'black' title 'Stokes: −γ̇/2 = −0.25 µs^{-1}', \
       -0.5 with lines lw 1 dt 4 lc rgb 'gray40' title "paper's Fig. 16: −γ̇ = −0.5 µs^{-1}"
}
