#!/usr/bin/env bash
# Table 4 (end-point error, APE) and Table 5 (stalks matched per sweep, association success)
# of the maize paper on agrisim maize, plus frames/s: maize_loam, and gicp_odometry / loam when
# `agrimap-cli plugins` lists them. Table 3 (ground filter modes, 10 sweeps at 20/48/60 days)
# with --table3. Reuses finished simulations and runs in OUT.
# Usage: plugins/maize_loam/bench/table4.sh [--table3] [OUT]
#   DURATIONS="48:69 60:30 95:106" (days:seconds at 0.5 m/s; default: the paper's 34/15/53 m)
#   CLI=build/bin/agrimap-cli
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
cli="${CLI:-$root/build/bin/agrimap-cli}"
table3=0
if [[ "${1:-}" == "--table3" ]]; then table3=1; shift; fi
out="${1:-/tmp/maize_table4}"
mkdir -p "$out"

simulate() {  # days seconds -> dir
  local dir="$out/sim_$1_$2s"
  if [[ ! -f "$dir/maize.bag" ]]; then
    "$cli" simulate maize --set growth_days="$1" --set duration="$2" --out "$dir" -q >&2
  fi
  echo "$dir"
}

run() {  # pipeline sim name [--set ...] -> run dir
  local p="$1" sim="$2" name="$3"
  shift 3
  local dir="$out/$name"
  if [[ ! -f "$dir/report.json" ]]; then
    "$cli" run --pipeline "$p" --input "$sim/maize.bag" --out "$dir" -q "$@" 2>"$dir.log" || true
  fi
  echo "$dir"
}

if [[ $table3 == 1 ]]; then
  echo "| days | mode | P [%] | R [%] | AP [%] |"
  echo "|---|---|---|---|---|"
  for days in 20 48 60; do
    sim="$(simulate "$days" 1)"  # 10 sweeps
    for mode in piecewise ransac iqr_ransac iqr_lsq; do
      # The paper's ROI (0-10 m ahead): Table 3 is its ground filter, not the turn settings.
      dir="$(run maize_loam "$sim" "t3_${days}_$mode" --set ground_mode="$mode" --set roi_behind=0)"
      python3 - "$dir/report.json" "$days" "$mode" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {100*m['ground.precision']:.2f} | "
      f"{100*m['ground.recall']:.2f} | {100*m['ground.ap']:.2f} |")
PY
    done
  done
  exit 0
fi

pipelines="maize_loam"
for p in gicp_odometry loam; do
  if "$cli" plugins 2>/dev/null | grep -q "pipeline $p "; then pipelines+=" $p"; fi
done
echo "| days | pipeline | path [m] | end [m] | end [%] | end xy [%] | end aligned [%] | APE mean [m] | APE rot [deg] | frames/s | matched/sweep | success [%] |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for dd in ${DURATIONS:-48:69 60:30 95:106}; do
  days="${dd%%:*}"
  secs="${dd##*:}"
  sim="$(simulate "$days" "$secs")"
  # The motion prior alone (agrisim's wheel odometry): maize_loam refusing every match.
  dir="$(run maize_loam "$sim" "prior_${days}_${secs}s" --set min_matches=100)"
  "$cli" eval traj --ref "$sim/ground_truth.tum" --est "$dir/trajectory.tum" --align origin \
    --max-diff 0.06 --json >"$dir/ape.json" 2>/dev/null
  python3 "$here/endpoint.py" "$sim/ground_truth.tum" "$dir/trajectory.tum" "$dir/report.json" \
    "$dir/ape.json" "$days" "wheel odometry"
  for p in $pipelines; do
    dir="$(run "$p" "$sim" "${p}_${days}_${secs}s")"
    [[ -f "$dir/trajectory.tum" ]] || { echo "| $days | $p | failed: see $dir.log |"; continue; }
    "$cli" eval traj --ref "$sim/ground_truth.tum" --est "$dir/trajectory.tum" --align origin \
      --max-diff 0.06 --json >"$dir/ape.json" 2>/dev/null
    python3 "$here/endpoint.py" "$sim/ground_truth.tum" "$dir/trajectory.tum" "$dir/report.json" \
      "$dir/ape.json" "$days" "$p"
  done
done
