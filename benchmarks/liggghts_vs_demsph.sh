#!/usr/bin/env bash
# LIGGGHTS 3.8 and demsph on the same SPH Couette deck, serially, in one run of this script (the machines are
# shared and noisy: the ratio of the two, taken minutes apart on the same machine, is the number to read).
#
#   benchmarks/liggghts_vs_demsph.sh [BUILD_DIR] [OUT_JSON]
#
# BUILD_DIR (default build) holds bin/demsph; OUT_JSON (default benchmarks/results/liggghts_vs_demsph.json).
# The case is data/cases/liggghts/couette_boundary_particles.json (1800 fluid + 1200 wall particles, 5000
# steps; docs/cross-check.md). Both codes step every particle of the scene, walls included, so the
# particle-steps are 3000 × 5000 for each. Times: LIGGGHTS' "Loop time of" (its step loop), demsph's
# summary.json wall_seconds (its step loop with the monitors; output VTK off in this case).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-benchmarks/results/liggghts_vs_demsph.json}
case=data/cases/liggghts/couette_boundary_particles.json
command -v liggghts > /dev/null || { echo "liggghts is not on PATH (apt-get install -y liggghts)" >&2; exit 2; }
[ -x "$build/bin/demsph" ] || { echo "no $build/bin/demsph: build first (README command 2)" >&2; exit 2; }
command -v jq > /dev/null || { echo "jq is needed to read summary.json (apt-get install -y jq)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/demsph" export liggghts "$case" "$work/lg" > /dev/null
(cd "$work/lg" && liggghts -in in.liggghts -log log.liggghts -screen none > /dev/null)
lg_seconds=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on .*/\1/p' "$work/lg/log.liggghts" | tail -1)
lg_atoms=$(sed -n 's/^Loop time of .* steps with \([0-9]*\) atoms.*/\1/p' "$work/lg/log.liggghts" | tail -1)
lg_steps=$(sed -n 's/^Loop time of .* for \([0-9]*\) steps.*/\1/p' "$work/lg/log.liggghts" | tail -1)

"$build/bin/demsph" run "$case" --out "$work/ds" --quiet > /dev/null
ds_seconds=$(jq '.wall_seconds' "$work/ds/summary.json")
ds_steps=$(jq '.steps' "$work/ds/summary.json")
ds_fluid=$(jq '.particles.fluid' "$work/ds/summary.json")
ds_particles=$((ds_fluid + 1200))  # the case's two walls of 600 particles each

lg_rate=$(awk -v n="$lg_atoms" -v s="$lg_steps" -v t="$lg_seconds" 'BEGIN { printf "%.4g", n * s / t }')
ds_rate=$(awk -v n="$ds_particles" -v s="$ds_steps" -v t="$ds_seconds" 'BEGIN { printf "%.4g", n * s / t }')
ratio=$(awk -v a="$ds_rate" -v b="$lg_rate" 'BEGIN { printf "%.3f", a / b }')
mkdir -p "$(dirname "$out")"
cat > "$out" <<EOF
{
  "case": "$case",
  "date": "$(date -u +%Y-%m-%dT%H:%M:%SZ)",
  "machine": "$(uname -m), $(nproc) cores",
  "liggghts": {"particles": $lg_atoms, "steps": $lg_steps, "seconds": $lg_seconds, "particle_steps_per_s": $lg_rate},
  "demsph": {"particles": $ds_particles, "steps": $ds_steps, "seconds": $ds_seconds, "particle_steps_per_s": $ds_rate},
  "demsph_over_liggghts": $ratio
}
EOF
echo "LIGGGHTS: $lg_atoms particles x $lg_steps steps in $lg_seconds s = $lg_rate particle-steps/s"
echo "demsph:   $ds_particles particles x $ds_steps steps in $ds_seconds s = $ds_rate particle-steps/s"
echo "demsph / LIGGGHTS = $ratio  (written to $out)"
