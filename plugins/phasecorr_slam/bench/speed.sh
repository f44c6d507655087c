#!/usr/bin/env bash
# Speed on one core (issue 16): scans per second of `phasecorr` (defaults: the paper's 1024 px),
# at 512 px, the `refined` preset and `hector` on one simulated row (540 scans), each printed
# against the 512 px run of the same pass, with the share of the registration (a forward FFT
# of each image of the current scan, an inverse per correlation) in the steps' time; then the
# FFT micro-benchmark (phasecorr_fft_bench).
#
#   plugins/phasecorr_slam/bench/speed.sh BUILD_DIR OUT_DIR [CORE]
#
# Needs agrimap-cli, phasecorr_slam.so, hector_slam.so and phasecorr_fft_bench. The machine's
# other load shares the core: run it when quiet, and read the ratios rather than the rates.
set -euo pipefail
build=$(cd "$1" && pwd)
out=$2
core=${3:-0}
cli="$build/bin/agrimap-cli"
mkdir -p "$out"
out=$(cd "$out" && pwd)
sim="$out/vineyard-16-1.2"
[ -f "$sim/orchard.bag" ] || "$cli" simulate orchard --set variant=vineyard --set row_length=16 \
  --set mount_height=1.2 --set odometry=false --out "$sim" -q

run() {  # name pipeline args...
  local name=$1
  shift
  rm -rf "${out:?}/$name"
  taskset -c "$core" "$cli" run --input "$sim/orchard.bag" --out "$out/$name" -q --pipeline "$@" \
    > "$out/$name.log" 2>&1
}
run phasecorr-512 phasecorr --set image_size=512 --set cell_size=0.02 --set crop=50
run phasecorr phasecorr
run phasecorr-refined phasecorr --preset refined
run hector hector --preset tim310-rows

# scans/s and the registration's share of the steps' time, from report.json
figures() {
  python3 - "$out/$1/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
steps = {s["id"]: s["total_ms"] for s in r["steps"]}
share = steps.get("registration", 0.0) / max(sum(steps.values()), 1e-9)
print(f'{r["metrics"]["run.frames_per_s"]:.2f} {100 * share:.0f}')
PY
}
read -r base _ <<< "$(figures phasecorr-512)"
echo "| run (core $core) | scans/s | x of phasecorr at 512 px | registration share [%] |"
echo "|---|---:|---:|---:|"
for name in phasecorr phasecorr-512 phasecorr-refined hector; do
  read -r rate share <<< "$(figures "$name")"
  [ "$name" = hector ] && share=—
  awk -v n="$name" -v r="$rate" -v b="$base" -v s="$share" \
    'BEGIN{printf "| %s | %.1f | %.2f | %s |\n", n, r, r/b, s}'
done
echo
taskset -c "$core" "$build/bench/phasecorr_fft_bench"
