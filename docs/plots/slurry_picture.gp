# The picture of a slurry run (docs/slurry.md "A picture"): called by slurry_picture.sh, which prepares the data.
#   gnuplot -e "fluid='...'; grains='...'; ..." slurry_picture.gp
# Variables, set with -e (lengths in µm, as the data files hold them):
#   out              PNG file to write
#   title            the top panel's title
#   fluid            one line per fluid particle: x [µm], y [µm], v_x [m/s]
#   grains, plates   the grains' and the plate tiles' faces seen from +z, closed polygons (x [µm], y [µm]) each
#                    followed by a blank line (vtp_side_view.awk)
#   x0, Lx           the periodic cell along x [µm]
#   ybot, ytop       the plates' lowest and highest y [µm]; s the gap [µm] (the workpiece's face is at y = 0)
#   V                the lapping plate's speed [m/s]
#   l                the fluid spacing [µm] (the particles are drawn as discs of radius l/4; the plates' tile edge)
#   csv              series.csv ('' for no force panel); cwx, clx, cwy: its 1-based columns of the workpiece's
#                    F_x, the lapping plate's F_x and the workpiece's F_y (0: not plotted)
#   Fref             η A V / s [N] of the fluid alone (0: not drawn)

set terminal pngcairo size 1000, (csv eq '' ? 960 : 1320) enhanced font ',12'
set output out
set multiplot

# ---- side view: x–y, seen from +z (the fluid particles of every z, the grains' faces that face the viewer)
if (csv ne '') { set origin 0, 0.31; set size 1, 0.71 } else { set origin 0, 0; set size 1, 1 }
set title title noenhanced
set size ratio -1
set xrange [x0 : x0 + Lx]
set yrange [ybot : ytop]
set xlabel 'x [µm]  (periodic)'
set ylabel 'y [µm]  (across the gap)'
set xtics 2 out nomirror
set ytics 2 out nomirror
set mxtics 2
set mytics 2
set cblabel 'fluid velocity v_x [m/s]'
set palette defined (0 '#30123b', 0.15 '#4662d7', 0.35 '#1ae4b6', 0.6 '#a2fc3c', 0.8 '#fb8022', 1 '#7a0403')
set colorbox vertical default
set rmargin 12
set style fill solid 1.0 noborder
unset key
set label 1 'workpiece (fixed)' at x0 + 0.5 * Lx, 0.5 * ybot center front textcolor rgb '#202020'
set label 2 sprintf('lapping plate, V = %g m/s {/Symbol \256}', V) at x0 + 0.5 * Lx, 0.5 * (s + ytop) center front \
  textcolor rgb '#202020'
plot plates with filledcurves closed fc rgb '#c8c8c8', \
     plates with lines lw 0.6 lc rgb '#8c8c8c', \
     fluid using 1:2:(0.25 * l):3 with circles lc palette fs solid 1.0 noborder, \
     grains with filledcurves closed fc rgb '#d8c8a0' fs transparent solid 0.6 noborder, \
     grains with lines lw 1.1 lc rgb '#1a1a1a'
unset label 1
unset label 2

# ---- the plates' forces over time
if (csv ne '') {
  set origin 0, 0
  set size 1, 0.31
  set size noratio
  unset title
  unset colorbox
  set rmargin 12
  set autoscale
  set xrange [*:*]
  set yrange [*:*]
  set xtics autofreq
  set ytics autofreq
  set xlabel 'time t [ns]'
  set ylabel 'force [µN]'
  set grid
  set key inside right center box opaque
  set datafile separator ','
  set offsets 0, 0, graph 0.08, graph 0.08
  plot (Fref != 0 ? Fref * 1e6 : NaN) with lines dt 2 lw 1.5 lc rgb '#606060' \
         title (Fref != 0 ? 'η A V / s (fluid alone)' : ''), \
       csv every ::1 using ($1 * 1e9):(cwx > 0 ? column(cwx) * 1e6 : NaN) with linespoints pt 7 ps 0.6 lw 2 \
         lc rgb '#1f77b4' title 'workpiece F_x', \
       csv every ::1 using ($1 * 1e9):(clx > 0 ? -column(clx) * 1e6 : NaN) with linespoints pt 5 ps 0.6 lw 2 \
         lc rgb '#d62728' title '−(lapping plate F_x)', \
       csv every ::1 using ($1 * 1e9):(cwy > 0 ? column(cwy) * 1e6 : NaN) with linespoints pt 9 ps 0.7 lw 2 \
         lc rgb '#2ca02c' title 'workpiece F_y (normal)'
}
unset multiplot
