#!/usr/bin/env bash
# YADE's Polyhedra as a second peer for demsph's exact overlap (docs/benchmarks.md, "YADE"): the grain pairs of
# demsph_bench_yade_pairs (the paper's random 18-plane grains, 1 µm, vertex-on-face overlaps of 0.01–0.1 µm),
# YADE's intersection volume and volume-law force against demsph's halfspace_overlap and linear_volume force.
#  - In the pairs' own units (metres, scale 1), the first 20 pairs: every volume and force within 1e-6
#    relative, on the first step (YADE searches an inside point) and on the next (it starts from the last
#    contact point). Both codes intersect the same half-spaces in double precision; the measured spread is
#    ~1e-11, so 1e-6 leaves five decades for rounding and fails on any difference of law or geometry (a
#    stiffness mapped wrongly by a factor 2 is a relative error of 0.5 or 1).
#  - Scaled to millimetres (scale 1e3, where YADE's absolute limits of 1e-9 to 2e-11 m are far below the
#    grains' features), all 200 pairs on the second step, within the same 1e-6.
# Skipped (exit 77) when yade, or its Polyhedra engine, is not installed: yade is a peer for the benchmarks,
# not a dependency (apt-get install -y yade).
#
#   yade_pairs_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
command -v yade > /dev/null || { echo "yade is not on PATH: skipped (apt-get install -y yade)"; exit 77; }
command -v jq > /dev/null || { echo "jq is not on PATH: skipped (apt-get install -y jq)"; exit 77; }
yade -nx -j1 "$src/benchmarks/yade/check_polyhedra.py" > /dev/null 2>&1 ||
  { echo "this yade has no Polyhedra engine: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/demsph_bench_yade_pairs" --export-pairs "$work/pairs.json"
jq '.pairs |= .[0:20]' "$work/pairs.json" > "$work/first20.json"
status=0
check() {  # $1 result file, $2 jq filter of the disagreements that must be empty, $3 pairs expected, $4 label
  local n bad
  n=$(jq '.real_interactions' "$1")
  bad=$(jq -c "[$2[] | {index, volume_rel_error, force_rel_error, reason}]" "$1")
  if [ "$n" != "$3" ] || [ "$bad" != "[]" ]; then
    echo "FAIL $4: $n of $3 pairs made a YADE interaction; beyond 1e-6: $bad"
    status=1
  else
    echo "ok $4: $n pairs, max relative volume error $(jq "$5" "$1")"
  fi
}
yade -nx -j1 "$src/benchmarks/yade/pairs.py" "$work/first20.json" "$work/m.json" 1 1 2> "$work/m.log" | grep '^pairs.py'
check "$work/m.json" .disagreements 20 "scale 1, first step" .max_volume_rel_error
check "$work/m.json" .warm_disagreements 20 "scale 1, second step" .warm_max_volume_rel_error
yade -nx -j1 "$src/benchmarks/yade/pairs.py" "$work/pairs.json" "$work/mm.json" 1e3 1 2> "$work/mm.log" | grep '^pairs.py'
check "$work/mm.json" .warm_disagreements 200 "scale 1e3, second step" .warm_max_volume_rel_error
exit $status
