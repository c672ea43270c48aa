#!/usr/bin/env bash
# The picture of a slurry run (docs/slurry.md, "A picture"), from the run's own output.
#
#   docs/plots/slurry_picture.sh RUN_DIR [PNG]
#
# Generates the shipped slurry (demsph generate slurry SPEC), sets its time.end to T_END and output.interval to
# INTERVAL with output.vtk true (jq), runs it into RUN_DIR (the case as RUN_DIR/case.json), then draws PNG
# (default docs/img/slurry_side.png):
#   - top: the side view x–y of the last output (seen along −z), the fluid particles of the last fluid_NNNNNN.vtp
#     as discs coloured by their x velocity, the grains of the last bodies_NNNNNN.vtp as their faces that face
#     the viewer (filled, outlined, at their periodic images where they reach across x), the plates' front
#     layer of tiles in grey; the last output is the last time of scene.pvd (else of fluid.pvd);
#   - bottom (when series.csv has the slurry's body_force monitors workpiece_force and lapping_plate_force):
#     the plates' shear forces F_x (the lapping plate's with its sign turned) and the workpiece's normal force
#     F_y over time, beside η A V / s of the fluid alone (the monitors' reference in summary.json).
# The VTK files are read by vtp_side_view.awk (ASCII PolyData as reference/io/vtk.cpp writes it).
#
# Environment: DEMSPH (default build/bin/demsph of this repository), SPEC (default data/slurry/lapping_phi10.json),
# T_END (default 2e-6 s: 1.6 viscous times s^2/nu of the gap, the DEM sub-cycled in 570 fluid steps, about 30 s
# on one thread), INTERVAL (default 1e-7 s: 21 outputs of 1.8 MB each), THREADS (default 1: a sub-cycled
# slurry runs faster on one thread than on two, docs/slurry.md), SKIP_RUN=1 (draw the run already in
# RUN_DIR, any slurry run with VTK output: nothing is generated or run).
# Needs bash, jq, awk, sed and gnuplot.
set -euo pipefail

[[ $# -ge 1 && $# -le 2 ]] || { echo "usage: $0 RUN_DIR [PNG]" >&2; exit 2; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
run_dir=${1%/}
png=${2:-$repo/docs/img/slurry_side.png}
demsph=${DEMSPH:-$repo/build/bin/demsph}
spec=${SPEC:-$repo/data/slurry/lapping_phi10.json}
for tool in jq awk sed gnuplot; do
  command -v $tool >/dev/null || { echo "$0: $tool not found" >&2; exit 1; }
done

if [[ ${SKIP_RUN:-0} != 1 ]]; then
  [[ -x $demsph ]] || { echo "$0: $demsph: not executable (build: cmake --build build --target demsph)" >&2; exit 1; }
  mkdir -p "$run_dir"
  "$demsph" generate slurry "$spec" --out "$run_dir/case.generated.json" >&2
  jq --argjson t_end "${T_END:-2e-6}" --argjson interval "${INTERVAL:-1e-7}" \
    '.time.end = $t_end | .output.interval = $interval | .output.vtk = true' \
    "$run_dir/case.generated.json" >"$run_dir/case.json"
  rm "$run_dir/case.generated.json"
  t0=$SECONDS
  rc=0
  "$demsph" run "$run_dir/case.json" --out "$run_dir" --threads "${THREADS:-1}" --quiet >&2 || rc=$?
  [[ $rc -eq 0 || $rc -eq 3 ]] || { echo "$0: demsph run failed (exit status $rc)" >&2; exit 1; }
  echo "$0: run $(jq -r .status "$run_dir/summary.json") after $((SECONDS - t0)) s" >&2
fi

# The last output's two files: the last time of scene.pvd (part 0 the fluid, part 1 the bodies), else the last
# entries of fluid.pvd and bodies.pvd.
last_file() {  # last_file PVD PART
  sed -n "s/.*part=\"$2\" file=\"\([^\"]*\)\".*/\1/p" "$1" | tail -n 1
}
if [[ -f $run_dir/scene.pvd ]]; then
  fluid_vtp=$(last_file "$run_dir/scene.pvd" 0)
  bodies_vtp=$(last_file "$run_dir/scene.pvd" 1)
else
  [[ -f $run_dir/fluid.pvd && -f $run_dir/bodies.pvd ]] ||
    { echo "$0: $run_dir: no scene.pvd, fluid.pvd or bodies.pvd (a coupled run with output.vtk true?)" >&2; exit 1; }
  fluid_vtp=$(last_file "$run_dir/fluid.pvd" 0)
  bodies_vtp=$(last_file "$run_dir/bodies.pvd" 0)
fi
[[ -n $fluid_vtp && -n $bodies_vtp ]] || { echo "$0: $run_dir: the collection lists no files" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -v mode=fluid -f "$here/vtp_side_view.awk" "$run_dir/$fluid_vtp" >"$tmp/fluid.dat"
# The fluid's y range [µm]: the plates lie outside it, every grain reaches into it.
read -r ylo yhi < <(awk 'NR == 1 { lo = $2; hi = $2 } { if ($2 < lo) lo = $2; if ($2 > hi) hi = $2 }
                         END { print lo, hi }' "$tmp/fluid.dat")
: >"$tmp/b.grains"
: >"$tmp/b.plates"
awk -v mode=bodies -v ylo="$ylo" -v yhi="$yhi" -v out="$tmp/b" -f "$here/vtp_side_view.awk" "$run_dir/$bodies_vtp"
info() { sed -n "s/^$1=//p" "$tmp/b.info"; }
t_fluid=$(awk -v mode=time -f "$here/vtp_side_view.awk" "$run_dir/$fluid_vtp")
[[ $t_fluid == "$(info time)" ]] ||
  { echo "$0: $fluid_vtp (t = $t_fluid s) and $bodies_vtp (t = $(info time) s) are not of one time" >&2; exit 1; }

# The case's name and the workpiece monitor's reference η A V / s [N] from summary.json (a run stopped before its
# end has none: then from RUN_DIR/case.json, or the folder's name and no reference line).
summary=$run_dir/summary.json
case_name=$(basename "$run_dir")
fref=0
if [[ -f $summary ]]; then
  case_name=$(jq -r '.case' "$summary")
  fref=$(jq '.monitors.workpiece_force.reference.value[0] // 0' "$summary")
elif [[ -f $run_dir/case.json ]]; then
  case_name=$(jq -r '.name' "$run_dir/case.json")
  fref=$(jq '.monitors.workpiece_force.reference.value[0] // 0' "$run_dir/case.json")
fi
n_fluid=$(wc -l <"$tmp/fluid.dat")
title=$(printf '%s at t = %g ns: %s grains, %s fluid particles, seen along −z through the whole cell' "$case_name" \
  "$(awk -v t="$t_fluid" 'BEGIN { print t * 1e9 }')" "$(info grains)" "$n_fluid")

# series.csv: the columns of the plates' forces (0 when absent).
col() { awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) { print i; exit } print 0 }' \
          "$run_dir/series.csv"; }
cwx=$(col workpiece_force_x)
clx=$(col lapping_plate_force_x)
cwy=$(col workpiece_force_y)
csv=$run_dir/series.csv
[[ $cwx != 0 || $clx != 0 ]] || csv=''

gnuplot -e "out='$png'; title='$title'; fluid='$tmp/fluid.dat'; grains='$tmp/b.grains'; plates='$tmp/b.plates';
            x0=$(info x0); Lx=$(info Lx); ybot=$(info ybot); ytop=$(info ytop); s=$(info s); V=$(info V);
            l=$(info tile);
            csv='$csv'; cwx=$cwx; clx=$clx; cwy=$cwy; Fref=$fref" "$here/slurry_picture.gp"
echo "$0: $png from $run_dir/$fluid_vtp and $bodies_vtp" >&2
