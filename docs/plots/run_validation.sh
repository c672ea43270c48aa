#!/usr/bin/env bash
# Validation runs of the DEM–SPH coupling (paper §5; docs/validation.md) and their plots.
#
#   docs/plots/run_validation.sh OUT_ROOT
#
# Runs, one after the other (one core):
#   - every data/cases/paper/couette_*.json twice: as shipped (model.wall_coupling "virtual_particle") and a
#     copy with "wall_integral"; into OUT_ROOT/<name>_<wall>, with OUT_ROOT/<name>_<wall>.params for
#     make_plots.sh (s = the domain's y extent, V = the top plate's x velocity, A = Lx·Lz of the domain box,
#     eta = 0.09, rho = 1130);
#   - data/cases/paper/icosahedron_fixed.json and icosahedron_free.json with both wall couplings (copies with a
#     density_range monitor added), into OUT_ROOT/icosahedron_{fixed,free}_<wall>;
#   - icosahedron_fixed (virtual_particle) in lateral boxes of 14 and 30 µm (x and z extents of the domain box
#     and of the fluid region, the plates' tile counts, the grain at the box centre), into
#     OUT_ROOT/icosahedron_fixed_L14_virtual_particle and ..._L30_...;
# then writes OUT_ROOT/results.md (every number of docs/validation.md) and the PNGs into IMG_DIR:
#   couette_force_<run>.png, couette_profile_<run>.png (make_plots.sh), couette_force_all_<wall>.png,
#   icosahedron_{drag,torque,vel,spin}.png (icosahedron.gp).
# A run that stops as unstable (demsph exit status 3) is kept and reported; any other failure stops the script.
#
# Environment: DEMSPH (default build/bin/demsph of this repository), IMG_DIR (default docs/img),
# SKIP_RUNS=1 (re-use the runs under OUT_ROOT: only the tables and plots), SKIP_ICOSAHEDRON=1 (Couette only).
# Needs bash, jq, awk, sed and gnuplot. About 6 minutes on one core (Couette 2–15 s each, icosahedra 17–80 s).
set -euo pipefail

[[ $# -eq 1 ]] || { echo "usage: $0 OUT_ROOT" >&2; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
out=${1%/}
demsph=${DEMSPH:-$repo/build/bin/demsph}
img_dir=${IMG_DIR:-$repo/docs/img}
paper=$repo/data/cases/paper
walls="virtual_particle wall_integral"
for tool in jq awk sed gnuplot; do
  command -v $tool >/dev/null || { echo "$0: $tool not found" >&2; exit 1; }
done
[[ -x $demsph ]] || { echo "$0: $demsph: not executable (build: cmake --build build --target demsph)" >&2; exit 1; }
mkdir -p "$out/cases" "$img_dir"

# run CASE DIR: demsph run, quiet; exit status 3 (unstable) is reported and tolerated.
run() {
  local rc=0
  if [[ ${SKIP_RUNS:-0} == 1 ]]; then return 0; fi
  local t0=$SECONDS
  "$demsph" run "$1" --out "$2" --quiet || rc=$?
  if [[ $rc -eq 3 ]]; then
    echo "$(basename "$2"): stopped as unstable ($((SECONDS - t0)) s): $(jq -r '.status' "$2/summary.json")" >&2
  elif [[ $rc -ne 0 ]]; then
    echo "$0: demsph run $1 failed (exit status $rc)" >&2; exit 1
  else
    echo "$(basename "$2"): ok ($((SECONDS - t0)) s)" >&2
  fi
}

# with_wall CASE WALL OUT: a copy of CASE with model.wall_coupling set to WALL (sed) and without the monitors'
# "reference" keys (jq; metadata only, which a demsph built before them rejects; results.md lists the references).
with_wall() {
  sed -E "s/(\"wall_coupling\": *\")[a-z_]+\"/\1$2\"/" "$1" | jq 'del(.monitors[]?.reference)' >"$3"
  grep -q "\"wall_coupling\": *\"$2\"" "$3" || { echo "$0: $1: no model.wall_coupling to replace" >&2; exit 1; }
}

# The shipped cases, copied once at the start (they are not read again).
mkdir -p "$out/cases/paper"
cp "$paper"/couette_*.json "$paper"/icosahedron_fixed.json "$paper"/icosahedron_free.json "$out/cases/paper/"
paper=$out/cases/paper

# ---------------------------------------------------------------------------------------------------------------
# Couette (paper §5.1)
couette_names=()
for case in "$paper"/couette_*.json; do
  name=$(basename "$case" .json)
  couette_names+=("$name")
  s=$(jq '.domain.box[1][1] - .domain.box[0][1]' "$case")
  A=$(jq '(.domain.box[1][0] - .domain.box[0][0]) * (.domain.box[1][2] - .domain.box[0][2])' "$case")
  V=$(jq '[.bodies[] | select(.name == "top") | .motion.velocity[0]][0]' "$case")
  for wall in $walls; do
    copy=$out/cases/${name}_$wall.json
    with_wall "$case" "$wall" "$copy"
    printf 's=%s\nV=%s\neta=0.09\nrho=1130\nA=%s\n' "$s" "$V" "$A" >"$out/${name}_$wall.params"
    run "$copy" "$out/${name}_$wall"
  done
done

# ---------------------------------------------------------------------------------------------------------------
# Icosahedron (paper §5.2)
ico_runs=()
if [[ ${SKIP_ICOSAHEDRON:-0} != 1 ]]; then
  for kind in fixed free; do
    for wall in $walls; do
      copy=$out/cases/icosahedron_${kind}_$wall.json
      with_wall "$paper/icosahedron_$kind.json" "$wall" "$copy.tmp"
      jq '.monitors.density = {"type": "density_range"}' "$copy.tmp" >"$copy" && rm "$copy.tmp"
      run "$copy" "$out/icosahedron_${kind}_$wall"
      ico_runs+=("icosahedron_${kind}_$wall")
    done
  done
  # Lateral box sizes (fixed grain, virtual_particle): x and z extents L of the domain and the fluid region, the
  # plates' tile counts L/pitch, the grain at (L/2, y, L/2).
  for L in 14 30; do
    copy=$out/cases/icosahedron_fixed_L${L}_virtual_particle.json
    jq --argjson L "${L}e-6" --arg n "icosahedron_fixed_L$L" '
      .name = $n
      | .description = "icosahedron_fixed in a lateral box of \($L * 1e6 | round) x \($L * 1e6 | round) um (run_validation.sh)"
      | .domain.box[1][0] = $L | .domain.box[1][2] = $L
      | .fluid.region.box[1][0] = $L | .fluid.region.box[1][2] = $L
      | (.bodies[] | select(.tile != null) | .tile) |= (.counts = [($L / .pitch[0] + 0.5 | floor), .counts[1],
                                                                   ($L / .pitch[2] + 0.5 | floor)])
      | (.bodies[] | select(.name == "grain") | .position) |= [$L / 2, .[1], $L / 2]
      | .monitors.density = {"type": "density_range"} | del(.monitors[]?.reference)' "$paper/icosahedron_fixed.json" >"$copy"
    run "$copy" "$out/icosahedron_fixed_L${L}_virtual_particle"
  done
fi

# ---------------------------------------------------------------------------------------------------------------
# Tables: OUT_ROOT/results.md
res=$out/results.md
{
  echo "# Validation results ($(date -u +%Y-%m-%d), $("$demsph" --version 2>/dev/null | head -n 1))"
  echo
  echo "## Couette: fixed-plate force (mean over the last 20 % of the run)"
  echo
  echo "| case | wall_coupling | status | F [µN] | F_an = ηAV/s [µN] | F/F_an | u(first bin)/V | u_lin(first bin)/V | profile RMS / V | max \|F(t) − F_an(t)\| / F∞ | ρ range [kg/m³] | wall time [s] |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for name in "${couette_names[@]}"; do
    for wall in $walls; do
      d=$out/${name}_$wall
      [[ -f $d/summary.json ]] || continue
      s=$(sed -n 's/^s=//p' "$out/${name}_$wall.params") V=$(sed -n 's/^V=//p' "$out/${name}_$wall.params")
      A=$(sed -n 's/^A=//p' "$out/${name}_$wall.params")
      jq -r --arg name "$name" --arg wall "$wall" --argjson s "$s" --argjson V "$V" --argjson A "$A" '
        (0.09 * $A * $V / $s) as $Fan
        | .monitors.velocity_profile.mean as $u | ($u | length) as $n
        | ([range(0; $n) | (($u[.] - $V * (. + 0.5) / $n) / $V) | . * .] | add / $n | sqrt) as $rms
        | "| \($name) | \($wall) | \(.status) | \(.monitors.plate_force.mean[0] * 1e6 * 1000 | round / 1000) | \($Fan * 1e6 * 1000 | round / 1000) | \(.monitors.plate_force.mean[0] / $Fan * 10000 | round / 10000) | \($u[0] / $V * 10000 | round / 10000) | \(0.5 / $n * 10000 | round / 10000) | \($rms * 100 * 1000 | round / 1000) % |"
        ' "$d/summary.json" | tr -d '\n'
      # Start-up: the largest deviation from the analytic series over the output times, and the density range.
      awk -F, -v s="$s" -v nu="$(awk 'BEGIN { print 0.09 / 1130 }')" -v Finf="$(awk -v A="$A" -v V="$V" -v s="$s" 'BEGIN { print 0.09 * A * V / s }')" '
        NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
        { t = $1; tau = nu * t / (s * s); pi = atan2(0, -1)
          if (tau <= 0) r = 0
          else if (tau >= 1 / pi) { r = 1; for (n = 1; n <= 8; ++n) r += 2 * (n % 2 ? -1 : 1) * exp(-n * n * pi * pi * tau) }
          else { r = 0; for (k = 0; k <= 7; ++k) { e = -(2 * k + 1) ^ 2 / (4 * tau); if (e > -700) r += exp(e) }; r *= 2 / sqrt(pi * tau) }
          dev = $c["plate_force_x"] / Finf - r; if (dev < 0) dev = -dev; if (dev > m) m = dev
          if (NR == 2 || $c["density_min"] < lo) lo = $c["density_min"]
          if (NR == 2 || $c["density_max"] > hi) hi = $c["density_max"] }
        END { printf " %.2f %% | %.1f … %.1f |", 100 * m, lo, hi }' "$d/series.csv"
      jq -r '" \(.wall_seconds * 10 | round / 10) |"' "$d/summary.json"
    done
  done

  if [[ ${#ico_runs[@]} -gt 0 || -d $out/icosahedron_fixed_virtual_particle ]]; then
    echo
    echo "## Icosahedron (summary.json means over the last 50 % of the run; an unstable run: series.csv means over the window given)"
    echo
    echo "| run | wall_coupling | status | end time [µs] | window [µs] | F_x [µN] | F_y [µN] | T_z [µN·µm] | v_x [m/s] | ω_z [1/µs] | plate F_x [µN] | ρ range [kg/m³] | fluid particles removed from solids | wall time [s] |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    for d in "$out"/icosahedron_*/; do
      d=${d%/}
      [[ -f $d/summary.json ]] || continue
      name=$(basename "$d")
      wall=$(jq -r '.model.wall_coupling' "$d/summary.json")
      status=$(jq -r '.status' "$d/summary.json")
      t_last=$(tail -n 1 "$d/series.csv" | cut -d, -f1)
      # Window: the last 50 % of the run (as summary.json's means) if it finished, else [0.3, 0.9] of the last output.
      if [[ $status == ok ]]; then
        w0=$(awk -v t="$t_last" 'BEGIN { print 0.5 * t }') w1=$t_last
      else
        w0=$(awk -v t="$t_last" 'BEGIN { print 0.3 * t }') w1=$(awk -v t="$t_last" 'BEGIN { print 0.9 * t }')
      fi
      awk -F, -v w0="$w0" -v w1="$w1" -v name="$name" -v wall="$wall" -v status="$status" -v tl="$t_last" '
        NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
        { t = $1
          if (("density_min" in c)) { if (!seen || $c["density_min"] < lo) lo = $c["density_min"]; if (!seen || $c["density_max"] > hi) hi = $c["density_max"]; seen = 1 }
          if (t < w0 - 1e-12 || t > w1 + 1e-12) next
          # trapezoidal time average over the window
          if (have) { dt = t - tp; for (k in q) sum[k] += 0.5 * dt * (val(k) + prev[k]); T += dt }
          for (k in q) prev[k] = val(k); tp = t; have = 1 }
        function val(k) { return (q[k] in c) ? $c[q[k]] : 0 }
        BEGIN { q["fx"] = "body_force_x"; q["fy"] = "body_force_y"; q["tz"] = "body_torque_z"
                q["vx"] = "body_velocity_x"; q["wz"] = "body_angular_velocity_z"; q["px"] = "plate_force_x" }
        END {
          printf "| %s | %s | %s | %.2f | %.2f … %.2f |", name, wall, status, tl * 1e6, w0 * 1e6, w1 * 1e6
          if ("body_force_x" in c) printf " %.2f | %.2f | %.2f |", sum["fx"] / T * 1e6, sum["fy"] / T * 1e6, sum["tz"] / T * 1e12
          else printf " – | – | – |"
          if ("body_velocity_x" in c) printf " %.3f | %.3f |", sum["vx"] / T, sum["wz"] / T * 1e-6
          else printf " – | – |"
          printf " %.2f |", sum["px"] / T * 1e6
          if (seen) printf " %.0f … %.0f |", lo, hi; else printf " – |"
        }' "$d/series.csv"
      jq -r '" \(.coupling.removed_fluid_particles) | \(.wall_seconds * 10 | round / 10) |"' "$d/summary.json"
    done
  fi
} >"$res"
echo "tables: $res" >&2

# ---------------------------------------------------------------------------------------------------------------
# Plots. make_plots.sh writes one couette_force_all.png per call: call it once per wall coupling on a folder of
# links to that coupling's runs, and rename the all-runs plot.
for wall in $walls; do
  sub=$out/plots_$wall
  rm -rf "$sub" && mkdir -p "$sub"
  for name in "${couette_names[@]}"; do
    [[ -f $out/${name}_$wall/series.csv ]] || continue
    ln -s "../${name}_$wall" "$sub/${name}_$wall"
    ln -s "../${name}_$wall.params" "$sub/${name}_$wall.params"
  done
  [[ -n $(ls -A "$sub") ]] || continue
  "$here/make_plots.sh" "$sub" "$img_dir"
  mv "$img_dir/couette_force_all.png" "$img_dir/couette_force_all_$wall.png"
done
if [[ -d $out/icosahedron_fixed_virtual_particle ]]; then
  list() { local f="" l="" r; for r in "$@"; do [[ -f $out/$r/series.csv ]] && f+="$out/$r/series.csv " l+="$r "; done; echo "$f|$l"; }
  IFS='|' read -r files labels < <(list icosahedron_fixed_virtual_particle icosahedron_fixed_wall_integral \
    icosahedron_fixed_L14_virtual_particle icosahedron_fixed_L30_virtual_particle)
  for mode in drag torque; do
    gnuplot -e "mode='$mode'; out='$img_dir/icosahedron_$mode.png'; files='$files'; labels='$labels'" "$here/icosahedron.gp"
  done
  IFS='|' read -r files labels < <(list icosahedron_free_virtual_particle icosahedron_free_wall_integral)
  for mode in vel spin; do
    gnuplot -e "mode='$mode'; out='$img_dir/icosahedron_$mode.png'; files='$files'; labels='$labels'" "$here/icosahedron.gp"
  done
  echo "icosahedron: $img_dir/icosahedron_{drag,torque,vel,spin}.png" >&2
fi
