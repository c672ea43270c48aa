#!/usr/bin/env bash
# YADE 2023.02 (its Polyhedra engine) and demsph on the same grain pairs and on the same bed, in one run of this
# script (docs/benchmarks.md, "YADE"). Correctness beside speed:
#  1. pairs: 200 overlapping pairs of the paper's random 18-plane grains (1 µm), written by
#     demsph_bench_yade_pairs --export-pairs; YADE's intersection volume and volume-law force against demsph's
#     exact overlap and linear_volume force, every disagreement listed (benchmarks/yade/pairs.py), with YADE
#     given the pairs in metres (scale 1, the case's own units) and also scaled by 1e3 and 1e6 (its geometry
#     has absolute tolerances in metres); the time per overlapping pair of each code, serial: YADE's
#     interaction loop alone (Ig2 + Ip2 + Law2, engine time and process CPU time, no Python), demsph's
#     halfspace_overlap + linear_volume (BM_YadePairs, Google Benchmark CPU time).
#  2. bed: data/cases/dem/grain_bed.json with normal_law linear_volume (YADE's law) for BED_TIME seconds of
#     simulated time: demsph run on 1 thread, YADE (benchmarks/yade/bed.py) with demsph's dt and step count;
#     free body-steps per wall and per CPU second.
#
#   benchmarks/yade_vs_demsph.sh [BUILD_DIR] [OUT_JSON] [BED_TIME]
#
# BUILD_DIR (default build) holds bin/demsph and bin/demsph_bench_yade_pairs; OUT_JSON (default
# benchmarks/results/yade_vs_demsph.json); BED_TIME (default 0.02 s: the grains land at about 6 ms and carry
# their weight by 20 ms). The machines are shared: CPU seconds are the numbers to compare, the wall seconds and
# the load average before and after are recorded beside them. It installs nothing: it says what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-benchmarks/results/yade_vs_demsph.json}
bed_time=${3:-0.02}
command -v yade > /dev/null || { echo "yade is not on PATH (apt-get install -y yade; docs/benchmarks.md, YADE)" >&2; exit 2; }
command -v jq > /dev/null || { echo "jq is needed to read the results (apt-get install -y jq)" >&2; exit 2; }
command -v python3 > /dev/null || { echo "python3 is needed to time demsph's run (apt-get install -y python3)" >&2; exit 2; }
for exe in demsph demsph_bench_yade_pairs; do
  [ -x "$build/bin/$exe" ] || { echo "no $build/bin/$exe: build it first (cmake --build $build --target $exe)" >&2; exit 2; }
done
yade -nx -j1 benchmarks/yade/check_polyhedra.py > /dev/null 2>&1 ||
  { echo "this yade has no Polyhedra engine (it needs CGAL): yade -nx benchmarks/yade/check_polyhedra.py" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

# ---- pairs -----------------------------------------------------------------------------------------------
"$build/bin/demsph_bench_yade_pairs" --export-pairs "$work/pairs.json"
"$build/bin/demsph_bench_yade_pairs" --benchmark_filter=BM_YadePairs --benchmark_min_time=2 \
  --benchmark_format=json > "$work/demsph_pairs.json"
demsph_cpu_us=$(jq '.benchmarks[0].cpu_time / 1000' "$work/demsph_pairs.json")   # ns per pair -> µs
demsph_wall_us=$(jq '.benchmarks[0].real_time / 1000' "$work/demsph_pairs.json")
for scale in 1 1e3 1e6; do
  # YADE's warnings about its separating-plane cache go to stderr, one per new contact: kept in the work dir.
  yade -nx -j1 benchmarks/yade/pairs.py "$work/pairs.json" "$work/yade_pairs_$scale.json" "$scale" 200 \
    2> "$work/yade_pairs_$scale.log" | grep '^pairs.py' || { cat "$work/yade_pairs_$scale.log" >&2; exit 1; }
done
yade_cpu_us=$(jq '.us_per_pair_cpu' "$work/yade_pairs_1.json")
yade_loop_us=$(jq '.us_per_pair_loop' "$work/yade_pairs_1.json")
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3g", a / b }'; }
echo "pairs: demsph $demsph_cpu_us µs CPU per overlapping pair ($demsph_wall_us wall), YADE $yade_cpu_us µs CPU" \
     "($yade_loop_us wall in its interaction loop): YADE/demsph = $(ratio "$yade_cpu_us" "$demsph_cpu_us") (CPU)"

# ---- bed -------------------------------------------------------------------------------------------------
jq --argjson t "$bed_time" '.model.normal_law = "linear_volume" | .time.end = $t | .output.vtk = false' \
  data/cases/dem/grain_bed.json > "$work/bed.json"
demsph_cpu=$(python3 -c '
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(r.ru_utime + r.ru_stime)' "$build/bin/demsph" run "$work/bed.json" --out "$work/ds_bed" --quiet --threads 1)
steps=$(jq '.steps' "$work/ds_bed/summary.json")
dt=$(jq '.dt' "$work/ds_bed/summary.json")
demsph_wall=$(jq '.wall_seconds' "$work/ds_bed/summary.json")
"$build/bin/demsph_bench_yade_pairs" --export-case "$work/bed.json" "$work/bed_bodies.json"
yade -nx -j1 benchmarks/yade/bed.py "$work/bed_bodies.json" "$work/bed.json" "$dt" "$steps" "$work/yade_bed.json" \
  2> "$work/yade_bed.log" | grep '^bed.py' || { cat "$work/yade_bed.log" >&2; exit 1; }
free=$(jq '.free_bodies' "$work/yade_bed.json")
demsph_rate_cpu=$(awk -v n="$free" -v s="$steps" -v t="$demsph_cpu" 'BEGIN { printf "%.4g", n * s / t }')
demsph_rate_wall=$(awk -v n="$free" -v s="$steps" -v t="$demsph_wall" 'BEGIN { printf "%.4g", n * s / t }')
yade_rate_cpu=$(jq '.free_body_steps_per_s_cpu' "$work/yade_bed.json")
echo "bed: demsph $demsph_rate_cpu free body-steps per CPU second ($demsph_rate_wall per wall second), YADE" \
     "$yade_rate_cpu: demsph/YADE = $(ratio "$demsph_rate_cpu" "$yade_rate_cpu") (CPU)"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

# ---- results ---------------------------------------------------------------------------------------------
mkdir -p "$(dirname "$out")"
jq -n \
  --arg date "$(date -u +%Y-%m-%dT%H:%M:%SZ)" --arg machine "$(uname -m), $(nproc) cores" \
  --arg load_before "$load_before" --arg load_after "$load_after" \
  --arg yade "$(jq -r '.yade_version' "$work/yade_pairs_1.json")" --arg commit "$(git rev-parse --short HEAD 2>/dev/null || echo unknown)" \
  --argjson dcpu "$demsph_cpu_us" --argjson dwall "$demsph_wall_us" \
  --slurpfile y1 "$work/yade_pairs_1.json" --slurpfile y3 "$work/yade_pairs_1e3.json" \
  --slurpfile y6 "$work/yade_pairs_1e6.json" --slurpfile ds "$work/ds_bed/summary.json" \
  --slurpfile yb "$work/yade_bed.json" --argjson dbcpu "$demsph_cpu" --argjson free "$free" \
  'def pairs_summary: {scale, real_interactions, us_per_pair_cpu, us_per_pair_loop, max_volume_rel_error,
                       median_volume_rel_error, max_force_rel_error, warm_max_volume_rel_error,
                       warm_median_volume_rel_error, normal_angle_deg_median, normal_angle_deg_max,
                       normals_beyond_deg, normals_beyond,
                       disagreements: [.disagreements[] | {index, demsph_volume, yade_volume, volume_rel_error,
                                                          demsph_force, yade_force, force_rel_error,
                                                          normal_angle_deg, reason}],
                       warm_disagreements: [.warm_disagreements[] | {index, volume_rel_error, reason}]};
  {date: $date, machine: $machine, load_average_before: $load_before, load_average_after: $load_after,
   demsph_commit: $commit, yade_version: $yade,
   pairs: {count: $y1[0].pairs, volume_tolerance: $y1[0].volume_tolerance, force_tolerance: $y1[0].force_tolerance,
           demsph_us_per_pair_cpu: $dcpu, demsph_us_per_pair_wall: $dwall,
           yade_us_per_pair_cpu: $y1[0].us_per_pair_cpu, yade_us_per_pair_loop_wall: $y1[0].us_per_pair_loop,
           yade_over_demsph_cpu: ($y1[0].us_per_pair_cpu / $dcpu), target_ratio: 30,
           yade: [($y1[0], $y3[0], $y6[0]) | pairs_summary]},
   bed: {case: "data/cases/dem/grain_bed.json with normal_law linear_volume", sim_time: $ds[0].sim_time,
         steps: $ds[0].steps, dt: $ds[0].dt, free_bodies: $free,
         demsph: {wall_seconds: $ds[0].wall_seconds, cpu_seconds: $dbcpu, contacts_max: $ds[0].contacts_max,
                  free_body_steps_per_s_cpu: ($free * $ds[0].steps / $dbcpu),
                  free_body_steps_per_s_wall: ($free * $ds[0].steps / $ds[0].wall_seconds),
                  floor_force_mean: $ds[0].monitors.floor_force.mean,
                  kinetic_energy_final: $ds[0].monitors.energy.final},
         yade: $yb[0],
         demsph_over_yade_cpu: (($free * $ds[0].steps / $dbcpu) / $yb[0].free_body_steps_per_s_cpu)}}' > "$out"
echo "load average before: $load_before, after: $load_after (written to $out)"
