#!/usr/bin/env bash
# The 2D robustness benchmark (issue 21): cartographer2d_scan on the seven shared CARMEN logs,
# each with the one shipped preset of its beam spacing (afpcp_bench reads it from the log's
# first scan), two logs at a time, and prints the Markdown table of the "2D robustness" notes
# of docs/benchmarks/afpcp.md: beams, scans, APE RMSE after SE(2) alignment, wall time,
# real-time factor, loop closures, doubtful nodes and stretches. Extra arguments go to every run (e.g. --set loop_huber_scale=1).
# Usage: plugins/afpcp_slam/bench/carmen_bench.sh [--logs "intel fhw"] [--img DIR] [--set K=V ...]
# Needs build/bench/afpcp_bench (cmake --build build --target afpcp_bench; the shipped presets
# it reads are copied by the plugin target agrimap_plugin_afpcp_slam).
# A full pass: ~15 min on a quiet two-core machine (Freiburg ~10 of them, 2026-12-15); under load
# far longer (2026-12-18: six logs in 35 min, Freiburg unfinished after 76 min).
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
