#!/usr/bin/env bash
# Installs what is missing, builds agrimap and opens the workbench on the bundled demo
# project: a simulated greenhouse run (agrisim, generated at build time) mapped by AF-PCP
# SLAM. Without a display it says so and runs the same demo headless into ./agrimap-demo-out/:
# trajectory.tum / trajectory.csv, map.pgm + map.yaml (Nav2 map_server), map.tif (GeoTIFF)
# and report.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(pwd)/agrimap-demo-out"
bash "$root/scripts/build.sh"
project="$root/build/share/agrimap/demo/demo.agrimap.json"
if [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  echo "demo: opening the workbench on $project"
  exec "$root/build/bin/agrimap" --project "$project"
fi
echo "demo: no display found (DISPLAY is '${DISPLAY:-}'): running the demo headless"
"$root/build/bin/agrimap-cli" run "$project" --out "$out"
echo "demo: trajectory, map and report.json are in $out:"
ls -l "$out"
