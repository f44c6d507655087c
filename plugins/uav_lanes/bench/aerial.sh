#!/usr/bin/env bash
# CSF on the real aerial LAS files against their class 2, its sensitivity to cloth_resolution,
# rigidness and class_threshold, beside a grid-minimum baseline (build/bench/uav_ground_bench),
# and the ground step's time through the CLI (autzen-thin: no CRS, coordinates in feet):
#   bash plugins/uav_lanes/bench/aerial.sh [DATA_DIR]   (default $AGRIMAP_SHARED_DATA_DIR)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
data="${1:-${AGRIMAP_SHARED_DATA_DIR:-$root/../shared/data}}/aerial"
bench="$root/build/bench/uav_ground_bench"
cli="$root/build/bin/agrimap-cli"
# file, metres per unit (autzen-thin has no VLRs: its feet are given; mvk-thin's CRS names US
# survey feet, which the reader converts), class left out of the scores (12: overlap).
for spec in "autzen-thin 0.3048 -1" "mvk-thin 1 12" "sample_c 1 -1"; do
  set -- $spec
  printf '\n%s\n\n| run | value | precision | recall | accuracy | time [ms] | cloth |\n' "$1"
  printf '|---|---|---|---|---|---|---|\n'
  "$bench" "$data/$1.las" "$2" 2 "$3"
done
printf '\n| autzen-thin through agrimap-cli run | ground step [s] | wall [s] |\n|---|---|---|\n'
out="$(mktemp -d)"
for sets in "--set cloth_resolution=2 --set cell_size=2" \
            "--set unit_m=0.3048 --set cloth_resolution=2 --set cell_size=2"; do
  start=$(date +%s.%N)
  # The run stops at the structure step (no rows in a town); report.json has the ground step.
  timeout 120 "$cli" run --pipeline uav_lanes --input "$data/autzen-thin.las" $sets \
    --out "$out/run" -q > /dev/null 2>&1 || true
  end=$(date +%s.%N)
  python3 - "$out/run/report.json" "$sets" "$start" "$end" <<'PY'
import json, sys
try:
    steps = {s["id"]: s for s in json.load(open(sys.argv[1]))["steps"]}
    g = "%.2f" % (steps["ground"]["total_ms"] / 1000.0)
except Exception:
    g = "did not finish"
print("| `%s` | %s | %.1f |" % (sys.argv[2], g, float(sys.argv[4]) - float(sys.argv[3])))
PY
  rm -rf "$out/run"
done
rm -rf "$out"
