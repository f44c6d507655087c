#!/usr/bin/env bash
# The 30 s budget of LAS -> lanes (issue 18): agrimap-cli run on agrisim's berry scene with
# every export and without the cloud exports (--formats pgm,tif: the grids and lane_files),
# RUNS times each, then reading, hashing and each cloud writer alone (build/bench/uav_export_bench).
#   bash plugins/uav_lanes/bench/speed.sh [OUT_DIR] [AREA_HA=1.6] [RUNS=2]
# Prints Markdown rows: read + steps (report.json's wall_time_s), each step, the input hash,
# each product's export (export_ms), the wall time and peak RSS of the whole process.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
cli="$root/build/bin/agrimap-cli"
out="${1:-/tmp/uav-bench}"
area="${2:-1.6}"
runs="${3:-2}"
scene="$out/berry-$area"
mkdir -p "$out"
[ -f "$scene/uav.las" ] || "$cli" simulate uav --set crop=berry --set area_ha=$area --out "$scene" -q
printf '| exports | run | read + steps [s] | ground / grid / structure / topology / lanes [s] | input hash [s] | exports [s] | total wall [s] | peak memory [MB] |\n|---|---|---|---|---|---|---|---|\n'
for what in all no-clouds; do
  formats=""
  if [ $what = no-clouds ]; then formats="--formats pgm,tif"; fi
  for i in $(seq 1 "$runs"); do
    run="$out/speed-$what-$i"
    rm -rf "$run"
    /usr/bin/time -v -o "$run.time" "$cli" run --pipeline uav_lanes --input "$scene/uav.las" \
      --preset berry $formats --out "$run" -q > /dev/null
    python3 - "$run" "$what" "$i" <<'PY'
import json, re, sys
run, what, i = sys.argv[1:4]
r = json.load(open(run + "/report.json"))
steps = " / ".join("%.2f" % (s["total_ms"] / 1000.0) for s in r["steps"])
exports = ", ".join("%s %.2f" % (k, v / 1000.0) for k, v in r["export_ms"].items() if v > 1)
tv = open(run + ".time").read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", tv).group(1)
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv).group(1)) / 1024.0
print("| %s | %s | %.2f | %s | %.2f | %s | %s | %.0f |" % (what, i, r["wall_time_s"], steps,
      r["input_hash_ms"] / 1000.0, exports, wall, rss))
PY
  done
done
printf '\n| what | file | size | speed | [s] |\n|---|---|---|---|---|\n'
"$root/build/bench/uav_export_bench" "$scene/uav.las" "$out/speed-writers"
rm -rf "$out/speed-writers"
