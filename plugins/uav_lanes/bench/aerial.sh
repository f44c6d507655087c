#!/usr/bin/env bash
# CSF's ground class against the class 2 of the real aerial LAS files in ../shared/data/aerial
# (the pipeline stops after the ground step on these: no rows), for a few cloth resolutions
# and rigidness values:  bash plugins/uav_lanes/bench/aerial.sh [OUT_DIR]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
cli="$root/build/bin/agrimap-cli"
data="${AGRIMAP_SHARED_DATA_DIR:-$root/../shared/data}/aerial"
out="${1:-/tmp/uav-aerial}"
printf '| file | cloth_resolution [m] | rigidness | precision | recall | accuracy | iterations |\n|---|---|---|---|---|---|---|\n'
for f in autzen-thin sample_c mvk-thin; do
  for cr in 0.5 1.0 2.0; do
    for rig in 1 2 3; do
      run="$out/$f-$cr-$rig"
      timeout 120 "$cli" run --pipeline uav_lanes --input "$data/$f.las" --set cloth_resolution=$cr \
        --set rigidness=$rig --set cell_size=2.0 --out "$run" -q > /dev/null 2>&1
      python3 - "$run/report.json" "$f" "$cr" "$rig" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
print("| %s | %s | %s | %.3f | %.3f | %.3f | %d |" % (sys.argv[2], sys.argv[3], sys.argv[4],
      m["ground.precision_vs_class2"], m["ground.recall_vs_class2"], m["ground.accuracy_vs_class2"],
      m["ground.iterations"]))
PY
    done
  done
done
