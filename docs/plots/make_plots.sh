#!/usr/bin/env bash
# Start-up Couette plots from demsph runs (paper §5.1, Figs. 10–11). See docs/plots/README.md.
#
#   docs/plots/make_plots.sh RUN_ROOT [IMG_DIR]
#
# RUN_ROOT holds run folders written by `demsph run CASE.json --out RUN_ROOT/NAME`; every folder named
# couette_* with a series.csv is plotted. IMG_DIR defaults to docs/img of this repository. Per run NAME it writes
#   couette_force_NAME.png    fixed-plate force F_x(t) against the analytic start-up series
#   couette_profile_NAME.png  the last velocity profile against the linear (steady) and the start-up profile
# and, over all runs, couette_force_all.png (F/F∞ against νt/s²). The legends name the wall coupling of each run
# (model.wall_coupling of its summary.json; the all-runs legend appends it to the folder name unless that holds it).
#
# Parameters come from a key=value file, RUN_ROOT/NAME/couette.params or else RUN_ROOT/NAME.params (the first
# found; '#' starts a comment; SI units):
#   s=10e-6            gap between the plates [m]                                   (required)
#   V=5                speed of the upper plate, along +x [m/s]                     (required)
#   eta=0.09           dynamic viscosity [Pa s]                                     (required)
#   rho=1130           fluid density [kg/m^3]; ν = eta/rho                          (required unless nu=)
#   nu=7.9646e-5       kinematic viscosity [m^2/s]                                  (instead of rho)
#   A=200e-12          area of the fixed plate [m^2]                                (required)
#   force=plate_force_x   series.csv column of the fixed-plate force                (default plate_force_x)
#   sign=1             factor applied to that column (-1 if the monitor reports the plate's reaction)
#   profile=velocity_profile   prefix of the profile's columns (NAME_0, NAME_1, ...) (default velocity_profile)
#   profile_lo=0       lower end of the range the profile bins divide [m]: the case's domain along y (default 0)
#   profile_hi=10e-6   upper end [m] (default s)
# A run without a params file is skipped with a message. Needs bash, awk and gnuplot (Debian: gnuplot-nox).
set -euo pipefail

usage() { echo "usage: $0 RUN_ROOT [IMG_DIR]" >&2; exit 2; }
[[ $# -ge 1 && $# -le 2 ]] || usage
run_root=${1%/}
[[ -d $run_root ]] || { echo "$0: $run_root: not a directory" >&2; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
img_dir=${2:-$here/../img}
mkdir -p "$img_dir"
command -v gnuplot >/dev/null || { echo "$0: gnuplot not found (Debian package gnuplot-nox)" >&2; exit 1; }
gp=$here/couette.gp
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# 1-based index of column $2 in the header of CSV $1, or nothing.
column_index() { head -n 1 "$1" | tr -d '\r' | awk -F, -v c="$2" '{ for (i = 1; i <= NF; ++i) if ($i == c) { print i; exit } }'; }

all_files="" all_cols="" all_labels="" all_s="" all_nu="" all_signs="" all_norms=""
plotted=0
for run in "$run_root"/couette_*/; do
  [[ -d $run ]] || continue
  run=${run%/}
  name=$(basename "$run")
  csv=$run/series.csv
  if [[ ! -f $csv ]]; then echo "$name: no series.csv, skipped" >&2; continue; fi
  params=""
  for p in "$run/couette.params" "$run_root/$name.params"; do
    if [[ -f $p ]]; then params=$p; break; fi
  done
  if [[ -z $params ]]; then echo "$name: no couette.params or $name.params, skipped" >&2; continue; fi

  # Read key=value lines (no shell evaluation of the file).
  unset -v s V eta rho nu A
  force=plate_force_x sign=1 profile=velocity_profile profile_lo=0 profile_hi=""
  while IFS= read -r line || [[ -n $line ]]; do
    line=${line%%#*}
    line=$(echo "$line" | tr -d '[:space:]')
    [[ -z $line ]] && continue
    key=${line%%=*} value=${line#*=}
    case $key in
      s|V|eta|rho|nu|A|force|sign|profile|profile_lo|profile_hi) printf -v "$key" '%s' "$value" ;;
      *) echo "$params: unknown key '$key'" >&2; exit 1 ;;
    esac
  done <"$params"
  for k in s V eta A; do
    [[ -n ${!k:-} ]] || { echo "$params: '$k=' is required" >&2; exit 1; }
  done
  if [[ -z ${nu:-} ]]; then
    [[ -n ${rho:-} ]] || { echo "$params: give 'rho=' or 'nu='" >&2; exit 1; }
    nu=$(awk -v e="$eta" -v r="$rho" 'BEGIN { printf "%.12e", e / r }')
  fi
  profile_hi=${profile_hi:-$s}
  # Normalise the numbers to %e: gnuplot's string-to-number conversion (used for the lists of the 'all' plot)
  # refuses a mantissa without a decimal point, as in "1e-6".
  for k in s V eta nu A sign profile_lo profile_hi; do
    n=$(awk -v x="${!k}" 'BEGIN { if (x !~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) exit 1; printf "%.12e", x }') ||
      { echo "$params: '$k=${!k}' is not a number" >&2; exit 1; }
    printf -v "$k" '%s' "$n"
  done

  # The wall coupling the run used (summary.json's model.wall_coupling), for the legends.
  wall=""
  [[ -f $run/summary.json ]] && wall=$(sed -n 's/.*"wall_coupling": *"\([A-Za-z0-9_]*\)".*/\1/p' "$run/summary.json" | head -n 1)
  legend="demsph${wall:+, wall_coupling $wall}"

  col=$(column_index "$csv" "$force")
  if [[ -z $col ]]; then echo "$csv: no column '$force'" >&2; exit 1; fi
  finf=$(awk -v e="$eta" -v a="$A" -v v="$V" -v g="$s" 'BEGIN { printf "%.12e", e * a * v / g }')
  gnuplot -e "mode='force'; out='$img_dir/couette_force_$name.png'; title='$name: fixed-plate force'; \
s=$s; V=$V; nu=$nu; A=$A; eta=$eta; csv='$csv'; col=$col; sign=$sign; legend='$legend'" "$gp"

  # The last row's profile: bins of equal width over [profile_lo, profile_hi], in column order NAME_0, NAME_1, ...
  head -n 1 "$csv" | tr -d '\r' | tr ',' '\n' >"$tmp/header"
  bins=$(grep -c -E "^${profile}_[0-9]+$" "$tmp/header" || true)
  if [[ $bins -gt 0 ]]; then
    tail -n 1 "$csv" | tr -d '\r' | awk -F, -v p="$profile" -v lo="$profile_lo" -v hi="$profile_hi" -v n="$bins" '
      NR == FNR { name[FNR] = $0; next }
      { for (i = 1; i <= NF; ++i) if (index(name[i], p "_") == 1) {
          b = substr(name[i], length(p) + 2)
          if (b ~ /^[0-9]+$/) printf "%.10g %s\n", lo + (b + 0.5) * (hi - lo) / n, $i
        } }' "$tmp/header" - >"$tmp/profile.dat"
    t_end=$(tail -n 1 "$csv" | cut -d, -f1)
    gnuplot -e "mode='profile'; out='$img_dir/couette_profile_$name.png'; \
title='$name: velocity profile at the end'; s=$s; V=$V; nu=$nu; dat='$tmp/profile.dat'; t_end=$t_end; \
ylo=$profile_lo; yhi=$profile_hi; legend='$legend'" "$gp"
  else
    echo "$name: no '${profile}_0...' columns, no profile plot" >&2
  fi

  label=$name
  [[ -n $wall && $name != *"$wall"* ]] && label+="_$wall"
  all_files+="$csv " all_cols+="$col " all_labels+="$label " all_s+="$s " all_nu+="$nu "
  all_signs+="$sign " all_norms+="$finf "
  plotted=$((plotted + 1))
  echo "$name: $img_dir/couette_force_$name.png${bins:+ and couette_profile_$name.png}"
done

if [[ $plotted -eq 0 ]]; then
  echo "$0: no couette_* run with series.csv and parameters under $run_root" >&2
  exit 1
fi
gnuplot -e "mode='all'; out='$img_dir/couette_force_all.png'; title='start-up Couette: fixed-plate force'; \
files='$all_files'; cols='$all_cols'; labels='$all_labels'; ss='$all_s'; nus='$all_nu'; signs='$all_signs'; \
norms='$all_norms'" "$gp"
echo "all runs: $img_dir/couette_force_all.png"
