# Start-up Couette plots (paper §5.1, Figs. 10–11): called by make_plots.sh, one plot per call.
#   gnuplot -e "mode='force'; ..." couette.gp
# Variables (SI units), set with -e:
#   mode       'force' (one run's fixed-plate force history), 'all' (every run, F/F∞ against νt/s²) or
#              'profile' (one run's last velocity profile)
#   out        PNG file to write
#   title      plot title
#   s, V, nu, A, eta   gap [m], plate speed [m/s], kinematic viscosity [m²/s], plate area [m²], viscosity [Pa s]
#   csv, col   (force) series.csv and the 1-based column of the force component; sign (±1) applied to it
#   files, cols, labels, ss, nus, signs, norms   (all) space-separated lists, one entry per run: series.csv,
#              force column, legend, s, ν, sign, F∞ [N]
#   legend     (force, profile) the simulation curve's legend, e.g. 'demsph, wall_coupling virtual_particle'
#              (default 'demsph')
#   dat, t_end, ylo, yhi (profile) a two-column file (bin centre y [m], bin mean u [m/s]), its time [s] and the
#              range along y the bins span [m]
#
# The analytic start-up force (verification/analytic/couette.hpp, C2 and C4), τ = νt/s²:
#   τ ≥ 1/π: F/F∞ = 1 + 2 Σ_{n=1..8} (−1)^n exp(−n²π²τ)           (Fourier; tail < 1e-30 there)
#   τ < 1/π: F/F∞ = (2/sqrt(πτ)) Σ_{k=0..7} exp(−(2k+1)²/(4τ))     (images; tail < 1e-30 there)
# and the velocity u/V at η = y/s likewise (C1, C3).

if (!exists("legend")) legend = 'demsph'

set terminal pngcairo size 900,600 enhanced font ',11'
set output out
set datafile separator ','
set key top left box opaque
set grid

# gnuplot reports an underflowing erfc or exp as an undefined value: cut them off where they are below 1e-300.
erfc0(x) = x > 26 ? 0 : erfc(x)
exp0(x) = x < -690 ? 0 : exp(x)
ratioF(tau) = tau <= 0 ? 0 : (tau >= 1/pi ? \
  1 + 2*sum [n=1:8] ((-1)**n * exp0(-n*n*pi*pi*tau)) : \
  2/sqrt(pi*tau) * sum [k=0:7] exp0(-(2*k+1)**2/(4*tau)))
velU(eta, tau) = eta <= 0 ? 0 : (eta >= 1 ? (tau > 0 ? 1 : 0) : (tau <= 0 ? 0 : (tau >= 1/pi ? \
  eta + 2/pi * sum [n=1:8] ((-1)**n / real(n) * sin(n*pi*eta) * exp0(-n*n*pi*pi*tau)) : \
  sum [k=0:7] (erfc0(((2*k+1) - eta)/(2*sqrt(tau))) - erfc0(((2*k+1) + eta)/(2*sqrt(tau)))))))

if (mode eq 'force') {
  Finf = eta * A * V / s
  t99 = s*s*log(200)/(pi*pi*nu)
  set title title noenhanced
  set xlabel 'time t [µs]'
  set ylabel 'fixed-plate force F_x [µN]'
  set arrow from t99*1e6, graph 0 to t99*1e6, graph 1 nohead dt 3 lc rgb 'gray40'
  set label sprintf('t_{99} = %.3g µs', t99*1e6) at t99*1e6, graph 0.06 offset 0.5,0
  set offsets 0, 0, graph 0.12, 0
  set samples 500
  plot csv using ($1*1e6):(sign*column(col)*1e6) with lines lw 2 lc rgb '#1f77b4' title legend noenhanced, \
       [0:*] ratioF(x*1e-6*nu/(s*s)) * Finf * 1e6 with lines lw 2 dt 2 lc rgb 'black' \
         title sprintf('analytic start-up, F_∞ = ηAV/s = %.4g µN', Finf*1e6)
}

if (mode eq 'all') {
  set title title noenhanced
  set xlabel 'dimensionless time νt/s^2'
  set ylabel 'F / F_∞'
  set key bottom right
  set samples 500
  set xrange [0:1.5]   # the start-up is over by νt/s² ≈ 0.54 (t99); the short-gap runs last up to 400
  plot for [i=1:words(files)] word(files, i) \
         using ($1*word(nus, i)/(word(ss, i)**2)):(word(signs, i)*column(int(word(cols, i)))/word(norms, i)) \
         with lines lw 2 title word(labels, i) noenhanced, \
       ratioF(x) with lines lw 2 dt 2 lc rgb 'black' title 'analytic start-up', \
       1 with lines lw 1 lc rgb 'gray50' notitle
}

if (mode eq 'profile') {
  set datafile separator whitespace
  set title title noenhanced
  set xlabel 'u_x [m/s]'
  set ylabel 'y [µm]'
  set key top left
  set yrange [ylo*1e6:yhi*1e6]
  set parametric
  set trange [0:1]
  set samples 200
  plot V*t, s*t*1e6 with lines lw 1 lc rgb 'gray40' title 'steady linear profile Vy/s', \
       V*velU(t, t_end*nu/(s*s)), s*t*1e6 with lines lw 2 dt 2 lc rgb 'black' \
         title sprintf('analytic start-up at t = %.3g µs', t_end*1e6), \
       dat using 2:($1*1e6) with linespoints pt 7 lw 2 lc rgb '#d62728' title legend.': bin means' noenhanced
}
