#!/usr/bin/env bash
# LIGGGHTS 3.8 and demsph on the same SPH Couette deck, in one run of this script (the machines are shared and
# noisy: the ratios, taken minutes apart on the same machine, are the numbers to read): LIGGGHTS serially and on
# 2 MPI ranks, demsph on 1 and on 2 threads, REPEATS times in turn.
#
#   benchmarks/liggghts_vs_demsph.sh [BUILD_DIR] [OUT_JSON] [REPEATS]
#
# BUILD_DIR (default build) holds bin/demsph; OUT_JSON (default benchmarks/results/liggghts_vs_demsph.json);
# REPEATS (default 1). The case is data/cases/liggghts/couette_boundary_particles.json (1800 fluid + 1200 wall
# particles, 5000 steps; docs/cross-check.md). Both codes step every particle of the scene, walls included, so
# the particle-steps are 3000 × 5000 for each. Times: LIGGGHTS' "Loop time of" (its step loop), demsph's
# summary.json wall_seconds (its step loop with the monitors; output VTK off in this case). The threads of
# demsph wait passively (OMP_WAIT_POLICY=passive) unless the caller's environment says otherwise: on a shared
# machine a spinning thread takes the core its partner needs. The load average before and after is recorded.
# It installs nothing: it says what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-benchmarks/results/liggghts_vs_demsph.json}
repeats=${3:-1}
case=data/cases/liggghts/couette_boundary_particles.json
command -v liggghts > /dev/null || { echo "liggghts is not on PATH (apt-get install -y liggghts)" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "mpirun is not on PATH (apt-get install -y openmpi-bin)" >&2; exit 2; }
[ -x "$build/bin/demsph" ] || { echo "no $build/bin/demsph: build first (README command 2)" >&2; exit 2; }
command -v jq > /dev/null || { echo "jq is needed to read summary.json (apt-get install -y jq)" >&2; exit 2; }
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/demsph" export liggghts "$case" "$work/lg" > /dev/null
walls=1200  # the case's two walls of 600 particles each

# One LIGGGHTS run ($1 ranks): "atoms steps seconds".
liggghts_run() {
  local ranks=$1
  rm -f "$work/lg/log.liggghts"
  if [ "$ranks" = 1 ]; then
    (cd "$work/lg" && liggghts -in in.liggghts -log log.liggghts -screen none > /dev/null)
  else
    (cd "$work/lg" && mpirun --allow-run-as-root -np "$ranks" liggghts -in in.liggghts \
       -log log.liggghts -screen none > /dev/null 2>&1)
  fi
  local line
  line=$(grep '^Loop time of' "$work/lg/log.liggghts" | tail -1)
  echo "$(sed -n 's/.* steps with \([0-9]*\) atoms.*/\1/p' <<< "$line") $(sed -n 's/.* for \([0-9]*\) steps.*/\1/p' <<< "$line") $(sed -n 's/^Loop time of \([0-9.eE+-]*\) on .*/\1/p' <<< "$line")"
}
# One demsph run ($1 threads): "particles steps seconds".
demsph_run() {
  "$build/bin/demsph" run "$case" --out "$work/ds" --quiet --threads "$1" > /dev/null
  echo "$(( $(jq '.particles.fluid' "$work/ds/summary.json") + walls )) $(jq '.steps' "$work/ds/summary.json") $(jq '.wall_seconds' "$work/ds/summary.json")"
}
rate() { awk -v n="$1" -v s="$2" -v t="$3" 'BEGIN { printf "%.4g", n * s / t }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
entry() {  # "particles steps seconds" -> JSON
  read -r n s t <<< "$1"
  echo "{\"particles\": $n, \"steps\": $s, \"seconds\": $t, \"particle_steps_per_s\": $(rate "$n" "$s" "$t")}"
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
runs=""
for r in $(seq "$repeats"); do
  lg1=$(liggghts_run 1)
  lg2=$(liggghts_run 2)
  ds1=$(demsph_run 1)
  ds2=$(demsph_run 2)
  r_lg1=$(rate $lg1); r_lg2=$(rate $lg2); r_ds1=$(rate $ds1); r_ds2=$(rate $ds2)
  echo "run $r: LIGGGHTS 1 rank $r_lg1, 2 ranks $r_lg2; demsph 1 thread $r_ds1, 2 threads $r_ds2 particle-steps/s;" \
       "demsph(1)/LIGGGHTS(1) = $(ratio "$r_ds1" "$r_lg1"), demsph(2)/demsph(1) = $(ratio "$r_ds2" "$r_ds1")," \
       "demsph(2)/LIGGGHTS(2) = $(ratio "$r_ds2" "$r_lg2")"
  runs="$runs${runs:+,
}    {\"liggghts_1_rank\": $(entry "$lg1"), \"liggghts_2_ranks\": $(entry "$lg2"),
     \"demsph_1_thread\": $(entry "$ds1"), \"demsph_2_threads\": $(entry "$ds2"),
     \"demsph_1_over_liggghts_1\": $(ratio "$r_ds1" "$r_lg1"), \"demsph_2_over_demsph_1\": $(ratio "$r_ds2" "$r_ds1"),
     \"demsph_2_over_liggghts_2\": $(ratio "$r_ds2" "$r_lg2")}"
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
mkdir -p "$(dirname "$out")"
cat > "$out" <<EOF
{
  "case": "$case",
  "date": "$(date -u +%Y-%m-%dT%H:%M:%SZ)",
  "machine": "$(uname -m), $(nproc) cores",
  "load_average_before": "$load_before",
  "load_average_after": "$load_after",
  "omp_wait_policy": "$OMP_WAIT_POLICY",
  "runs": [
$runs
  ]
}
EOF
echo "load average before: $load_before, after: $load_after (written to $out)"
