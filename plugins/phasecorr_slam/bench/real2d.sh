#!/usr/bin/env bash
# Both pipelines on real 2D laser logs (issue 16): Intel and CSAIL (CARMEN, 180/361 beams over
# 180 deg, corrected poses as the reference), BreezySLAM exp1 (682 beams over 240 deg) and the
# CCNY bag (681 beams over 240 deg). These are buildings, not orchards: the point is that
# neither method falls over on other beam counts and fields of view. Per run: scans, path
# length, APE RMSE (SE(2)-aligned) against the CARMEN logs' corrected poses (paired by scan:
# CSAIL's stamps are unusable), scans/s, and the map as OUT/<log>-<method>.png.
#
#   plugins/phasecorr_slam/bench/real2d.sh BUILD_DIR OUT_DIR [JOBS]
#
# Needs agrimap-cli and the two plugins (targets agrimap-cli phasecorr_slam.so hector_slam.so).
set -euo pipefail
# APE translation RMSE [m] from `eval traj --json` (its "ape" holds rotation_deg first)
ape_rmse() { python3 -c 'import json,sys; print(json.load(sys.stdin)["ape"]["translation_m"]["rmse"])'; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(cd "$1" && pwd)
out=$2
jobs=${3:-1}
data="${AGRIMAP_SHARED_DATA_DIR:-$here/../../../../shared/data}"
cli="$build/bin/agrimap-cli"
[ -d "$data/laser2d" ] || { echo "real2d.sh: no shared data in $data (set AGRIMAP_SHARED_DATA_DIR)" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)

input_of() {
  case $1 in
    intel | csail) echo "$data/laser2d/carmen/$1-corrected.log.gz" ;;
    exp1) echo "$data/laser2d/breezyslam/exp1.dat" ;;
    ccny) echo "$data/bags/ccny_laser_scan_matcher_demo.bag" ;;
  esac
}
# Buildings: no row filter, the whole field of view, a range for rooms; the CARMEN logs keep a
# scan every ~0.1-0.5 m and up to 30 deg, so the peak search is widened.
phasecorr_args() {
  case $1 in
    intel | csail)
      echo "--set range_max=30 --set fov=360 --set row_filter=false --set image_size=512" \
        "--set cell_size=0.12 --set crop=50 --set max_shift=1.0 --set max_rotation=45" ;;
    *)
      echo "--set range_max=5.6 --set fov=360 --set row_filter=false --set image_size=512" \
        "--set cell_size=0.025 --set crop=50 --set max_rotation=20" ;;
  esac
}
method_args() {
  case $2 in
    phasecorr) echo "phasecorr $(phasecorr_args "$1")" ;;
    phasecorr-refined)
      echo "phasecorr $(phasecorr_args "$1") --set refine=correlative_ceres" \
        "--set refine_translation_weight=1 --set refine_rotation_weight=0.5" \
        "--set refine_angular_window=15 --set reject_motion=straight" ;;
    hector) echo "hector" ;;
  esac
}

one_run() {
  local log=$1 name=$2 pipeline args
  read -r pipeline args <<< "$(method_args "$log" "$name")"
  local dir="$out/$log/$name"
  mkdir -p "$out/$log"
  if [ ! -f "$dir/trajectory.tum" ]; then
    # shellcheck disable=SC2086
    "$cli" run --pipeline "$pipeline" --input "$(input_of "$log")" $args --out "$dir" -q \
      > "$dir.log" 2>&1 || { echo "| $log | $name | failed: $(tail -1 "$dir.log") |"; return; }
  fi
  python3 "$here/pgm_to_png.py" "$dir/map.pgm" "$out/$log-$name.png"
  local wall frames path ape=—
  wall=$(grep -o '"wall_time_s": *[0-9.e+-]*' "$dir/report.json" | grep -o '[0-9.e+-]*$')
  frames=$(grep -vc '^#' "$dir/trajectory.tum")
  path=$(awk '!/^#/{if(n++)s+=sqrt(($2-x)^2+($3-y)^2); x=$2; y=$3} END{printf "%.1f", s}' \
    "$dir/trajectory.tum")
  case $log in
    intel | csail)
      # the FLASER poses, stamped as the estimate's poses of the same scans
      zcat "$(input_of "$log")" | awk '$1=="FLASER"{n=$2; th=$(n+5);
          printf "%s %s 0 0 0 %.9f %.9f\n", $(n+3), $(n+4), sin(th/2), cos(th/2)}' |
        paste -d' ' <(grep -v '^#' "$dir/trajectory.tum" | cut -d' ' -f1) - > "$dir/reference.tum"
      ape=$("$cli" eval traj --ref "$dir/reference.tum" --est "$dir/trajectory.tum" --align se2 \
        --json 2>/dev/null | ape_rmse)
      ape=$(printf "%.3f" "$ape") ;;
  esac
  local warnings
  warnings=$(grep -c 'warning: \[' "$dir.log" || true)
  awk -v l="$log" -v m="$name" -v f="$frames" -v p="$path" -v a="$ape" -v w="$wall" \
      -v n="$warnings" 'BEGIN{printf "| %s | %s | %d | %s | %s | %.0f | %d |\n", l, m, f, p, a, f/w, n}'
}
export -f ape_rmse one_run method_args phasecorr_args input_of
export out cli data here

{
  echo "| log | method | scans | path [m] | APE RMSE [m] | scans/s | warnings |"
  echo "|---|---|---:|---:|---:|---:|---:|"
  for log in intel csail exp1 ccny; do
    for m in phasecorr phasecorr-refined hector; do echo "$log $m"; done
  done | xargs -P "$jobs" -n 2 bash -c 'one_run "$0" "$1"' | sort
} > "$out/real2d.md"
cat "$out/real2d.md"
