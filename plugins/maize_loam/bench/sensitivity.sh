#!/usr/bin/env bash
# Sensitivity of maize_loam to the values the paper leaves out (and to the ones we changed), and
# where it breaks: wind, tilt and rough ground, on 20 s (10 m) agrisim maize runs at 48 days.
# Usage: plugins/maize_loam/bench/sensitivity.sh [OUT]     CLI=build/bin/agrimap-cli
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cli="${CLI:-$here/../../../build/bin/agrimap-cli}"
out="${1:-/tmp/maize_sensitivity}"
mkdir -p "$out"

row() {  # label sim_dir [--set ...]
  local label="$1" sim="$2"
  shift 2
  local dir="$out/run_$(echo "$label" | tr -c 'a-zA-Z0-9_.=-' '_')"
  [[ -f "$dir/report.json" ]] || "$cli" run --pipeline maize_loam --input "$sim/maize.bag" \
    --out "$dir" -q "$@" 2>"$dir.log" || true
  [[ -f "$dir/trajectory.tum" ]] || { echo "| 48 | $label | failed: see $dir.log |"; return; }
  "$cli" eval traj --ref "$sim/ground_truth.tum" --est "$dir/trajectory.tum" --align origin \
    --max-diff 0.06 --json >"$dir/ape.json" 2>/dev/null || true
  python3 "$here/endpoint.py" "$sim/ground_truth.tum" "$dir/trajectory.tum" "$dir/report.json" \
    "$dir/ape.json" 48 "$label"
}

sim() {  # name [--set ...]
  local dir="$out/sim_$1"
  shift
  [[ -f "$dir/maize.bag" ]] || "$cli" simulate maize --set duration=20 "$@" --out "$dir" -q >&2
  echo "$dir"
}

echo "| days | setting | path [m] | end [m] | end [%] | end xy [%] | end aligned [%] | APE mean [m] | APE rot [deg] | frames/s | matched/sweep | success [%] |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
base="$(sim base)"
row "defaults" "$base"
row "wheel odometry only (min_matches=100)" "$base" --set min_matches=100
row "paper seed slice 0.05 m, MinPts 5" "$base" --set seed_thickness=0.05 --set dbscan_min_points=5
row "growth=median_direction" "$base" --set growth=median_direction
row "odometry_window=1 (previous sweep only)" "$base" --set odometry_window=1
row "vertical_lines=false" "$base" --set vertical_lines=false
for w in 0 2 5; do row "ground_weight=$w" "$base" --set ground_weight=$w; done
for h in 0.05 0.2; do row "huber=$h" "$base" --set huber=$h; done
for g in 0.06 0.2; do row "association_gate=$g" "$base" --set association_gate=$g; done
for m in 1 100; do row "map_every=$m" "$base" --set map_every=$m; done
row "ground_mode=iqr_ransac" "$base" --set ground_mode=iqr_ransac
row "wind 0" "$(sim wind0 --set wind=0)"
row "wind 0.2 m" "$(sim wind02 --set wind=0.2)"
row "tilt 0" "$(sim tilt0 --set tilt=0)" --set tilt=0
row "tilt -15" "$(sim tilt15 --set tilt=-15)" --set tilt=-15
row "rough: bumps 12/100 m2, 0.15 m, slope 5 %" \
  "$(sim rough --set bumps=12 --set bump_height=0.15 --set slope_along=0.05)"
