#!/usr/bin/env bash
# The slurry's relative viscosity against its volume fraction and the spacing (issue 19, docs/validation.md
# "Slurry"): generates and runs the lapping gap of data/slurry/lapping_phi10.json at several φ, and the pure
# fluid at the same resolution, then writes the table and the plot.
#
#   docs/plots/slurry_study.sh OUT_ROOT
#
# For every φ of PHIS (default "0.01 0.02 0.05 0.1 0.15": the shipped spec's box holds no more than φ ≈ 0.19
# by random sequential addition) and every spacing of SPACINGS (default "1e-6"):
#   OUT_ROOT/cases/phi<φ>_l<l>.json   the spec's case (demsph generate slurry, volume_fraction and spacing set)
#   OUT_ROOT/phi<φ>_l<l>/             its run
# and per spacing the pure fluid (the φ = 0.01 case without its grains: the fluid packing fills their room),
# OUT_ROOT/phi0_l<l>/. The relative viscosity of each plate is the window mean of its body_force x component
# over the plane-Couette value η A V / s the generator writes as the monitor's reference; η_r0, the pure fluid's,
# is the resolution's own error (about 1 %, docs/validation.md "Couette"), and the table's η_r/η_r0 divides it
# out. Then, in OUT_ROOT/results.md: one row per run (φ asked and placed, grains, η_r of both plates, their
# mean over η_r0, wall time); the intrinsic viscosity [η] fitted to the dilute rows (φ ≤ 0.05: least squares of
# η_r/η_r0 − 1 = [η] φ through the origin); and the plot IMG_DIR/slurry_viscosity.png of η_r/η_r0 against φ
# with Einstein's 1 + 2.5 φ, 1 + [η] φ and Krieger–Dougherty (1 − φ/φ_m)^(−[η]_KD φ_m) for the parameters in
# KD (default "2.5:0.63 3.1:0.58": [η]:φ_m pairs; spheres at random close packing, and cubes' [η] = 3.1 with a
# lower φ_m; sources in docs/validation.md), and with the fitted [η] and φ_m = 0.63.
#
# Environment: DEMSPH (default build/bin/demsph), SPEC (default data/slurry/lapping_phi10.json), IMG_DIR
# (default docs/img), T_END (default the spec's time.end), SKIP_RUNS=1 (tables and plot from existing runs),
# RESUME=1 (run only what has no summary.json yet).
# Needs bash, jq, awk and gnuplot. A run of the shipped spec (10 µs) takes minutes on two cores.
set -euo pipefail

[[ $# -eq 1 ]] || { echo "usage: $0 OUT_ROOT" >&2; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
out=${1%/}
demsph=${DEMSPH:-$repo/build/bin/demsph}
spec=${SPEC:-$repo/data/slurry/lapping_phi10.json}
img_dir=${IMG_DIR:-$repo/docs/img}
phis=${PHIS:-0.01 0.02 0.05 0.1 0.15}
spacings=${SPACINGS:-1e-6}
kd=${KD:-2.5:0.63 3.1:0.58}
for tool in jq awk gnuplot; do
  command -v $tool >/dev/null || { echo "$0: $tool not found" >&2; exit 1; }
done
[[ -x $demsph ]] || { echo "$0: $demsph: not executable (build: cmake --build build --target demsph)" >&2; exit 1; }
mkdir -p "$out/cases" "$img_dir"

# run CASE DIR: demsph run, quiet, its wall time into DIR/wall_seconds; exit status 3 (unstable) is reported
# and tolerated (the row then says so).
run() {
  [[ ${SKIP_RUNS:-0} == 1 ]] && return 0
  [[ ${RESUME:-0} == 1 && -f $2/summary.json ]] && return 0
  local rc=0 t0=$SECONDS
  "$demsph" run "$1" --out "$2" --quiet || rc=$?
  if [[ $rc -eq 3 ]]; then
    echo "$(basename "$2"): stopped as unstable ($((SECONDS - t0)) s): $(jq -r '.status' "$2/summary.json")" >&2
  elif [[ $rc -ne 0 ]]; then
    echo "$0: demsph run $1 failed (exit status $rc)" >&2; exit 1
  else
    echo "$(basename "$2"): ok ($((SECONDS - t0)) s)" >&2
  fi
}

# generate PHI L CASE: the spec with volume_fraction PHI and spacing L (and T_END), generated into CASE.
generate() {
  local s="$out/cases/_spec_$(basename "$3")"
  jq --argjson phi "$1" --argjson l "$2" --arg tend "${T_END:-}" \
    '.grains.volume_fraction = $phi | .fluid.spacing = $l | .name += "_study" | .output.vtk = false
     | if $tend != "" then .time.end = ($tend | tonumber) else . end' "$spec" >"$s"
  "$demsph" generate slurry "$s" --out "$3.tmp" >/dev/null
  # The power balance over the same window as the plate forces (docs/validation.md, "Power balance").
  jq '.monitors.power = {"type": "power_balance", "window": .monitors.workpiece_force.window}' "$3.tmp" >"$3"
  rm -f "$s" "$3.tmp"
}

# balance DIR: the window means' (viscous + contact) / input of the power_balance monitor "power".
balance() {
  jq -r '.monitors.power.mean | ((.[1] + .[2]) / .[0])' "$1/summary.json"
}

# eta_r DIR MONITOR: the monitor's window mean x over its reference x (the plane-Couette force η A V / s).
eta_r() {
  jq -r --arg m "$2" '.monitors[$m] | (.mean[0] / .reference.value[0])' "$1/summary.json"
}

table="$out/results.md"
dat="$out/slurry_viscosity.dat"
: >"$dat"
{
  echo "| l [m] | φ asked | φ placed | grains | η_r workpiece | η_r lapping plate | mean / η_r0 | (viscous + contact) / input | status | wall [s] |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
} >"$table"
for l in $spacings; do
  # The pure fluid at this spacing: the first φ's case without its grains.
  first=${phis%% *}
  generate "$first" "$l" "$out/cases/phi${first}_l$l.json"
  jq '.name += "_fluid" | .bodies |= map(select(.name | startswith("grain_") | not)) | del(.monitors.grains)' \
    "$out/cases/phi${first}_l$l.json" >"$out/cases/phi0_l$l.json"
  run "$out/cases/phi0_l$l.json" "$out/phi0_l$l"
  r0w=$(eta_r "$out/phi0_l$l" workpiece_force)
  r0l=$(eta_r "$out/phi0_l$l" lapping_plate_force)
  r0=$(awk -v a="$r0w" -v b="$r0l" 'BEGIN { print (a + b) / 2 }')
  printf '| %s | 0 | 0 | 0 | %.4f | %.4f | 1 | %.4f | %s | %s |\n' "$l" "$r0w" "$r0l" "$(balance "$out/phi0_l$l")" \
    "$(jq -r .status "$out/phi0_l$l/summary.json")" "$(jq -r .wall_seconds "$out/phi0_l$l/summary.json")" >>"$table"
  echo "$l 0 1 1 1" >>"$dat"
  for phi in $phis; do
    c="$out/cases/phi${phi}_l$l.json"
    [[ -f $c ]] || generate "$phi" "$l" "$c"
    run "$c" "$out/phi${phi}_l$l"
    d="$out/phi${phi}_l$l"
    grains=$(jq '[.bodies[] | select(.name | startswith("grain_"))] | length' "$c")
    placed=$(jq -r '.description' "$c" | sed -nE 's/.*volume fraction ([0-9.e-]+) \(asked.*/\1/p')
    rw=$(eta_r "$d" workpiece_force)
    rl=$(eta_r "$d" lapping_plate_force)
    rel=$(awk -v a="$rw" -v b="$rl" -v r0="$r0" 'BEGIN { print (a + b) / 2 / r0 }')
    printf '| %s | %s | %s | %s | %.4f | %.4f | %.4f | %.4f | %s | %s |\n' "$l" "$phi" "${placed:-?}" "$grains" "$rw" "$rl" \
      "$rel" "$(balance "$d")" "$(jq -r .status "$d/summary.json")" "$(jq -r .wall_seconds "$d/summary.json")" >>"$table"
    echo "$l ${placed:-$phi} $rel $(awk -v a="$rw" -v r0="$r0" 'BEGIN { print a / r0 }') \
$(awk -v b="$rl" -v r0="$r0" 'BEGIN { print b / r0 }')" >>"$dat"
  done
done

# [η] from the dilute rows of the first spacing: least squares through the origin of y = η_r/η_r0 − 1 on φ.
l1=${spacings%% *}
intrinsic=$(awk -v l="$l1" '$1 == l && $2 > 0 && $2 <= 0.05 { sxy += $2 * ($3 - 1); sxx += $2 * $2 }
  END { if (sxx > 0) printf "%.3f", sxy / sxx; else print "nan" }' "$dat")
{
  echo
  echo "Intrinsic viscosity fitted to the rows with φ ≤ 0.05 at l = $l1 m: [η] = $intrinsic (Einstein's spheres: 2.5)."
} >>"$table"

kd_plot=""
# Krieger–Dougherty with the fitted [η] too (φ_m of spheres), to compare the shape of the curve at moderate φ.
[[ $intrinsic != nan ]] && kd="$kd $intrinsic:0.63"
for p in $kd; do
  e=${p%%:*}; m=${p##*:}
  kd_plot+=", (x < $m ? (1 - x / $m)**(-$e * $m) : 1/0) with lines dt 2 lw 2 title sprintf('Krieger-Dougherty [η] = %s, φ_m = %s', '$e', '$m')"
done
gnuplot <<EOF
set terminal pngcairo size 900,600 enhanced font ',11'
set output '$img_dir/slurry_viscosity.png'
set xlabel 'volume fraction φ (placed)'
set ylabel 'relative viscosity η_r / η_{r0}'
set title 'Slurry in a 10 µm lapping gap: η_r from the plate forces (mean of both plates)'
set key top left box opaque
set grid
set xrange [0:0.2]
set yrange [0.95:*]
plot '$dat' using 2:(\$1 == $l1 ? \$3 : 1/0) with points pt 7 ps 1.5 title 'demsph, mean of both plates', \
     '' using 2:(\$1 == $l1 ? \$4 : 1/0) with points pt 6 title 'workpiece', '' using 2:(\$1 == $l1 ? \$5 : 1/0) with points pt 4 title 'lapping plate', \
     1 + 2.5 * x with lines lw 2 title 'Einstein 1 + 2.5 φ', \
     ('$intrinsic' eq 'nan' ? 1/0 : 1 + $intrinsic * x) with lines lw 2 title 'fit 1 + [η] φ, [η] = $intrinsic'$kd_plot
EOF
echo "$table, $img_dir/slurry_viscosity.png" >&2
