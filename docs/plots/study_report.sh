#!/usr/bin/env bash
# Table and Pareto plot of one `demsph study` (docs/accuracy-vs-cost.md).
#
#   docs/plots/study_report.sh STUDY_OUT NAME [IMG_DIR]
#
# STUDY_OUT is the --out folder of `demsph study` (it holds study.csv). Writes
#   STUDY_OUT/NAME.md           a Markdown table, one row per run sorted by cost, with "Pareto" marking the runs
#                               no other run beats in both cost and error
#   IMG_DIR/study_NAME.png      rel_error against cost (wall seconds per simulated second), log-log, one point
#                               per ok run, the Pareto front as a line with its runs labelled by their axes
# IMG_DIR defaults to docs/img of this repository. Needs bash, awk and gnuplot (Debian: gnuplot-nox).
set -euo pipefail

usage() { echo "usage: $0 STUDY_OUT NAME [IMG_DIR]" >&2; exit 2; }
[[ $# -ge 2 && $# -le 3 ]] || usage
out=$1
name=$2
here=$(cd "$(dirname "$0")" && pwd)
img=${3:-$here/../img}
csv=$out/study.csv
[[ -f $csv ]] || { echo "$0: $csv: no such file (run demsph study first)" >&2; exit 1; }
mkdir -p "$img"

# Columns: run, axes..., status, steps, sim_time_s, wall_s, cost, particle_steps_per_s, value, reference, rel_error.
# The axes are the columns between "run" and "status". Rows of ok runs, sorted by cost, with a Pareto flag.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk -F, -v tmp="$tmp" '
  NR == 1 {
    for (i = 1; i <= NF; ++i) col[$i] = i
    naxes = col["status"] - 2
    header = "| run |"
    sep = "|---|"
    for (i = 2; i < col["status"]; ++i) { header = header " " $i " |"; sep = sep "---|" }
    print header " status | steps | simulated [s] | wall [s] | cost [wall s / simulated s] | particle-steps/s | value | reference | rel. error | Pareto |" > (tmp "/header")
    print sep "---|---|---|---|---|---|---|---|---|---|" > (tmp "/header")
    next
  }
  {
    label = ""
    for (i = 2; i < col["status"]; ++i) label = label (i > 2 ? " " : "") $i
    print $col["cost"], ($col["rel_error"] == "" ? "nan" : $col["rel_error"]), $0 > (tmp "/rows")
    if ($col["status"] == "ok") print $col["cost"], $col["rel_error"], "\"" label "\"" > (tmp "/points")
  }' "$csv"
sort -g -k1,1 "$tmp/rows" > "$tmp/sorted"
sort -g -k1,1 "$tmp/points" > "$tmp/points_sorted"
# The Pareto front: in order of cost, every ok run whose error is below all cheaper runs'.
awk 'BEGIN { best = 1e300 } { if ($2 < best) { best = $2; print } }' "$tmp/points_sorted" > "$tmp/front"

{
  cat "$tmp/header"
  awk -v front="$tmp/front" '
    BEGIN { while ((getline line < front) > 0) { split(line, f, " "); onfront[f[1] " " f[2]] = 1 } }
    {
      cost = $1; err = $2
      sub(/^[^ ]+ [^ ]+ /, "")
      n = split($0, c, ",")
      row = "|"
      for (i = 1; i <= n; ++i) {
        v = c[i]
        if (v ~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ && v ~ /[.e]/) v = sprintf("%.4g", v)
        row = row " " v " |"
      }
      print row " " ((cost " " err) in onfront ? "Pareto" : "") " |"
    }' "$tmp/sorted"
} > "$out/$name.md"

gnuplot <<EOF
set terminal pngcairo size 900,650 font ",10" noenhanced
set output "$img/study_$name.png"
set logscale xy
set xlabel "cost: wall seconds per simulated second"
set ylabel "relative error against the reference"
set title "demsph study $name: error against cost (one point per run; line: Pareto front)"
set key top right
set grid
plot "$tmp/points_sorted" using 1:2 with points pt 7 ps 1.2 title "runs (all labels: NAME.md)", \
     "$tmp/front" using 1:2 with linespoints lw 2 pt 6 ps 1.8 title "Pareto front", \
     "" using 1:2:3 with labels font ",8" left offset char 1,0.3 notitle
EOF
echo "wrote $out/$name.md and $img/study_$name.png"
