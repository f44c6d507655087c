#!/usr/bin/env bash
# Table 3 (grid and structure maps against labels.tif), Table 5 (lanes against lanes.geojson),
# Table 4 (rAoC of 500 random routes, the lanes and the reference lanes at 1.5 / 2.5 / 4.5 m,
# build/bench/uav_raoc_bench) and the time and peak memory of every stage, for agrisim's uav
# scenes, through the CLI:
#   bash plugins/uav_lanes/bench/tables.sh [OUT_DIR] [BERRY_HA] [APPLE_HA]
# Runs berry (--preset berry) and apple (--preset apple) at the paper's areas by default (1.6 ha,
# 0.76 ha); reuses a simulated scene that exists. -1 in the last column: no sample within 1 m.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
cli="$root/build/bin/agrimap-cli"
raoc="$root/build/bench/uav_raoc_bench"
out="${1:-/tmp/uav-bench}"
berry_ha="${2:-1.6}"
apple_ha="${3:-0.76}"
mkdir -p "$out"
printf '| scene | map | mIoU | accuracy | F1 | F2 | rows found / rows | lane MAE [m] | lane RMSE [m] | MAE, RMSE within 1 m of a lane [m] (samples left out) |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
times=""
for crop in berry apple; do
  area=$berry_ha
  if [ $crop = apple ]; then area=$apple_ha; fi
  scene="$out/$crop-$area"
  [ -f "$scene/uav.las" ] || "$cli" simulate uav --set crop=$crop --set area_ha=$area --out "$scene" -q
  preset="--preset $crop"
  run="$out/$crop-$area-run"
  /usr/bin/time -v -o "$run.time" "$cli" run --pipeline uav_lanes --input "$scene/uav.las" \
    $preset --out "$run" -q > /dev/null
  rows=$(python3 -c "import json;print(json.load(open('$scene/scene.json'))['rows'])")
  found=$(python3 -c "import json;print(int(json.load(open('$run/report.json'))['metrics']['structure.rows']))")
  lanes=$("$cli" eval lanes --path "$run/lanes.geojson" --ref "$scene/lanes.geojson" --json)
  near=$("$cli" eval lanes --path "$run/lanes.geojson" --ref "$scene/lanes.geojson" --max-distance 1.0 \
    --json 2>/dev/null || echo '{"deviation": {"mae_m": -1, "rmse_m": -1, "beyond_max_distance": -1}}')
  mae=$(python3 -c "import json,sys;d=json.loads(sys.argv[1])['deviation'];n=json.loads(sys.argv[2])['deviation'];print('%.3f | %.3f | %.3f, %.3f (%d of %d)'%(d['mae_m'],d['rmse_m'],n['mae_m'],n['rmse_m'],n['beyond_max_distance'],d['samples']))" "$lanes" "$near")
  for map in grid_map structure_map; do
    codes="1=drivable,2=crop_row,3=crops,4=other_vegetation,5=obstacle"
    # The structure map's reference is the crop row area (paper Sec. 2.6): crop row = positive.
    if [ $map = structure_map ]; then codes="1=drivable,2=crops,3=crops,4=other_vegetation,5=obstacle"; fi
    m=$("$cli" eval map --map "$run/$map.tif" --labels "$scene/labels.tif" --label-codes "$codes" --json)
    python3 - "$m" "$crop" "$map" "$found / $rows" "$mae" <<'PY'
import json, sys
d = json.loads(sys.argv[1])["labels"]
print("| %s | %s | %.3f | %.3f | %.3f | %.3f | %s | %s |" % (sys.argv[2], sys.argv[3], d["miou"],
      d["accuracy"], d["f1"], d["f2"], sys.argv[4], sys.argv[5]))
PY
  done
  times="$times $crop:$run"
done
printf '\n| scene | points | ground [s] | grid [s] | structure [s] | topology [s] | lanes [s] | total wall [s] | peak memory [MB] |\n|---|---|---|---|---|---|---|---|---|\n'
for t in $times; do
  crop=${t%%:*}; run=${t#*:}
  python3 - "$run" "$crop" <<'PY'
import json, re, sys
run, crop = sys.argv[1], sys.argv[2]
r = json.load(open(run + "/report.json"))
steps = {s["id"]: s for s in r.get("steps", [])}
def sec(i):
    return "%.2f" % (steps[i]["total_ms"] / 1000.0) if i in steps else "?"
tv = open(run + ".time").read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", tv).group(1)
mem = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv).group(1)) / 1024
pts = json.load(open(run.replace("-run", "") + "/scene.json"))["points"]
print("| %s | %.2f M | %s | %s | %s | %s | %s | %s | %.0f |" % (crop, pts / 1e6, sec("ground"), sec("grid"),
      sec("structure"), sec("topology"), sec("lanes"), wall, mem))
PY
done
printf '\n| scene | paths | rAoC 1.5 m [%%] | rAoC 2.5 m [%%] | rAoC 4.5 m [%%] |\n|---|---|---|---|---|\n'
for t in $times; do
  crop=${t%%:*}; run=${t#*:}; scene=${run%-run}
  "$raoc" "$run/lane_graph.geojson" "$run/lanes.geojson" "$scene/lanes.geojson" \
    "$scene/labels.tif" 500 1 > "$run.raoc.json"
  python3 - "$run.raoc.json" "$crop" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for key, name in (("random", "%d random routes" % r["random_routes"]), ("lanes", "lanes"),
                  ("reference", "reference centre lanes")):
    cells = ["%.2f +- %.2f" % (r[key][w]["mean"], r[key][w]["std"]) for w in ("1.5", "2.5", "4.5")]
    n = r[key]["1.5"]["paths"]
    print("| %s | %s (%d) | %s |" % (sys.argv[2], name, n, " | ".join(cells)))
PY
done
