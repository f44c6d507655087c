#!/usr/bin/env bash
# The 2D robustness benchmark (issue 21): cartographer2d_scan on the seven shared CARMEN logs,
# each with the one shipped preset of its beam spacing (afpcp_bench reads it from the log's
# first scan), two logs at a time, and prints the Markdown table of docs/benchmarks/afpcp.md
# (e): beams, scans, APE RMSE after SE(2) alignment, wall time, real-time factor, doubtful
# stretches. Extra arguments go to every run (e.g. --set loop_huber_scale=1).
# Usage: plugins/afpcp_slam/bench/carmen_bench.sh [--logs "intel fhw"] [--img DIR] [--set K=V ...]
# Needs build/bench/afpcp_bench (cmake --build build --target afpcp_bench afpcp_slam).
# A full pass takes about 25 minutes on two cores, most of it Freiburg's (~10 min alone).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
data="${AGRIMAP_SHARED_DATA_DIR:-$(cd "$root/.." && pwd)/shared/data}"
logs="freiburg-campus intel acapulco belgioioso fhw csail edmonton"  # longest first
args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --logs) logs="$2"; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
work="$(mktemp -d "${TMPDIR:-/tmp}/carmen_bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
bench="${AFPCP_BENCH:-$root/build/bench/afpcp_bench}"  # another build of it, to compare
export bench data work
printf '%s\n' $logs | xargs -P 2 -I{} bash -c \
  '"$bench" --data "$data" --parts r --log {} "$@" >"$work/{}.row"' \
  _ "${args[@]+"${args[@]}"}"
"$bench" --data "$data" --parts r --header
for l in intel csail freiburg-campus acapulco belgioioso edmonton fhw; do
  [[ -f "$work/$l.row" ]] && cat "$work/$l.row"
done
echo
echo "carmen_bench: $(( $(date +%s) - start )) s on $(nproc) cores, $(date -u +%Y-%m-%d)" >&2
