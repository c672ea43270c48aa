#!/usr/bin/env bash
# Every study of data/studies/ run by `demsph study`, then its table and Pareto plot (docs/accuracy-vs-cost.md):
#
#   docs/plots/run_studies.sh OUT_ROOT [STUDY ...]
#
# OUT_ROOT/NAME/ receives each study's study.csv, study.json, runs/ and NAME.md; docs/img/study_NAME.png its
# plot. Without STUDY arguments every data/studies/*.json is run. DEMSPH (default build/bin/demsph) is the
# binary; IMG_DIR (default docs/img) where the plots go. Serial: run it on a quiet machine, the costs are
# wall-clock times.
set -euo pipefail
[[ $# -ge 1 ]] || { echo "usage: $0 OUT_ROOT [STUDY ...]" >&2; exit 2; }
root=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
demsph=${DEMSPH:-$repo/build/bin/demsph}
img=${IMG_DIR:-$repo/docs/img}
studies=("$@")
if [[ ${#studies[@]} -eq 0 ]]; then
  for f in "$repo"/data/studies/*.json; do studies+=("$(basename "$f" .json)"); done
fi
for name in "${studies[@]}"; do
  "$demsph" study "$repo/data/studies/$name.json" --out "$root/$name"
  "$here/study_report.sh" "$root/$name" "$name" "$img"
done
