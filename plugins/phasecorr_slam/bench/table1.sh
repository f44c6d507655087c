#!/usr/bin/env bash
# Table 1 of Lepej & Rakun 2016 on agrisim's orchard rows: apple and vineyard x 16 and 32 m rows
# x laser at 0.4 and 1.2 m (the paper's eight runs) plus a 60 m vineyard row at 1.2 m. For each,
# `phasecorr` (defaults: the paper's registration, world-frame integration), the `paper` preset
# (as published: integration=paper), `phasecorr` with our additions on (512 px at 0.02 m,
# rotation from each side, two passes, no window, derotation, keyframes 0.3 m / 10 deg), and
# the defaults without the Hanning window, and `hector` (preset tim310-rows): the distance from the first to
# the last pose against the truth's, the final heading error, APE RMSE (SE(2)-aligned) and RPE
# RMSE over 1 m of path (translation [m], rotation [deg]) against ground_truth.tum and scans per
# second. No odometry is recorded: both methods are laser-only.
#
#   plugins/phasecorr_slam/bench/table1.sh BUILD_DIR OUT_DIR [JOBS]
#
# Writes OUT_DIR/table1.md (one row per run and method, then each method's mean +- std of the
# absolute errors over the paper's eight runs) and keeps every run's products.
set -euo pipefail
# APE translation RMSE [m], RPE translation [m] and rotation [deg] RMSE from `eval traj --json`
errors() {
  python3 -c 'import json,sys; d=json.load(sys.stdin)
print(d["ape"]["translation_m"]["rmse"], d["rpe"]["translation_m"]["rmse"], d["rpe"]["rotation_deg"]["rmse"])'
}
build=$(cd "$1" && pwd)
out=$2
jobs=${3:-1}
cli="$build/bin/agrimap-cli"
mkdir -p "$out"
out=$(cd "$out" && pwd)

scenes=()
for v in apple vineyard; do
  for l in 16 32; do
    for h in 0.4 1.2; do scenes+=("$v-$l-$h"); done
  done
done
scenes+=("vineyard-60-1.2")

methods=(phasecorr phasecorr-paper phasecorr-additions phasecorr-no-window phasecorr-refined hector)
# pipeline and options of a method
method_args() {
  case $1 in
    phasecorr) echo "phasecorr" ;;
    phasecorr-paper) echo "phasecorr --preset paper" ;;
    phasecorr-no-window) echo "phasecorr --set hanning=false" ;;
    phasecorr-additions)
      echo "phasecorr --set image_size=512 --set cell_size=0.02 --set crop=50" \
        "--set rotation_method=sides --set passes=2 --set hanning=false --set derotate=true" \
        "--set keyframe_distance=0.3 --set keyframe_angle=10" ;;
    phasecorr-refined) echo "phasecorr --preset refined" ;;
    hector) echo "hector --preset tim310-rows" ;;
  esac
}

# distance, true distance, heading error [deg] of a TUM trajectory against the truth
score() {
  awk 'function yaw(qx,qy,qz,qw){return atan2(2*(qw*qz+qx*qy),1-2*(qy*qy+qz*qz))}
       function wrap(a){while(a>3.14159265358979)a-=6.28318530717959;
                        while(a<-3.14159265358979)a+=6.28318530717959;return a}
       FNR==1{f++} /^#/||NF<8{next}
       {gsub(",", " "); split($0, v, " ");
        if(!(f in n)){x0[f]=v[2];y0[f]=v[3];a0[f]=yaw(v[5],v[6],v[7],v[8])}
        n[f]++; x1[f]=v[2];y1[f]=v[3];a1[f]=yaw(v[5],v[6],v[7],v[8])}
       END{d=sqrt((x1[1]-x0[1])^2+(y1[1]-y0[1])^2); t=sqrt((x1[2]-x0[2])^2+(y1[2]-y0[2])^2);
           h=wrap((a1[1]-a0[1])-(a1[2]-a0[2])); if(h<0)h=-h;
           printf "%.2f %.2f %.1f %d\n", d, t, h*57.2957795, n[1]}' "$1" "$2"
}

one_run() {
  local scene=$1 name=$2 pipeline args
  read -r pipeline args <<< "$(method_args "$name")"
  local dir="$out/$scene/$name"
  # A finished run is kept (delete OUT_DIR/RUN/METHOD to run it again).
  if [ ! -f "$dir/trajectory.tum" ]; then
    # shellcheck disable=SC2086
    "$cli" run --pipeline "$pipeline" --input "$out/$scene/sim/orchard.bag" $args --out "$dir" \
      -q > "$dir.log" 2>&1 || { echo "| $scene | $name | failed: $(tail -1 "$dir.log") |"; return; }
  fi
  local wall
  wall=$(grep -o '"wall_time_s": *[0-9.e+-]*' "$dir/report.json" | grep -o '[0-9.e+-]*$')
  read -r d t h frames <<< "$(score "$dir/trajectory.tum" "$out/$scene/sim/ground_truth.tum")"
  local ape rpe_t rpe_r
  read -r ape rpe_t rpe_r <<< "$("$cli" eval traj --ref "$out/$scene/sim/ground_truth.tum" \
        --est "$dir/trajectory.tum" --align se2 --delta 1 --delta-unit m --json 2>/dev/null |
        errors)"
  awk -v s="$scene" -v m="$name" -v d="$d" -v t="$t" -v h="$h" -v a="${ape:-nan}" \
      -v rt="${rpe_t:-nan}" -v rr="${rpe_r:-nan}" -v f="$frames" -v w="$wall" \
      'BEGIN{printf "| %s | %s | %.2f | %.2f | %.2f | %.1f | %.3f | %.3f | %.2f | %.0f |\n", s, m, d, t, (d>t?d-t:t-d), h, a, rt, rr, f/w}'
}
export -f errors one_run score method_args
export out cli

for scene in "${scenes[@]}"; do
  IFS='-' read -r v l h <<< "$scene"
  mkdir -p "$out/$scene"
  [ -f "$out/$scene/sim/orchard.bag" ] || "$cli" simulate orchard --set variant="$v" \
    --set row_length="$l" --set mount_height="$h" --set odometry=false --out "$out/$scene/sim" -q
done

{
  echo "| run | method | distance [m] | true [m] | distance error [m] | heading error [deg] | APE RMSE [m] | RPE/1 m [m] | RPE/1 m [deg] | scans/s |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  for scene in "${scenes[@]}"; do
    for m in "${methods[@]}"; do
      # the no-window variant on the paper's eight rows only
      [ "$m" = phasecorr-no-window ] && [ "$scene" = vineyard-60-1.2 ] && continue
      echo "$scene $m"
    done
  done | xargs -P "$jobs" -n 2 bash -c 'one_run "$0" "$1"' | sort
} > "$out/runs.md"

# Means and standard deviations over the paper's eight runs (not the 60 m one).
{
  echo "| method | distance error [m] | heading error [deg] | APE RMSE [m] | RPE/1 m [m] | RPE/1 m [deg] |"
  echo "|---|---:|---:|---:|---:|---:|"
  awk -F'|' 'NR>2 && $2 !~ /-60-/ {m=$3; gsub(/ /,"",m); e=$6+0; h=$7+0; n[m]++; se[m]+=e;
                                     sse[m]+=e*e; sh[m]+=h; ssh[m]+=h*h; sa[m]+=$8; st[m]+=$9;
                                     sr[m]+=$10}
       END{for(m in n){me=se[m]/n[m]; mh=sh[m]/n[m];
             printf "| %s | %.2f ± %.2f | %.1f ± %.1f | %.3f | %.3f | %.2f |\n", m, me,
                    sqrt(sse[m]/n[m]-me*me), mh, sqrt(ssh[m]/n[m]-mh*mh), sa[m]/n[m],
                    st[m]/n[m], sr[m]/n[m]}}' "$out/runs.md" | sort
} > "$out/means.md"
{ cat "$out/runs.md"; echo; cat "$out/means.md"; } > "$out/table1.md"
cat "$out/table1.md"
