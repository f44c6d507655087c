#!/usr/bin/env bash
# `agrimap-cli sweep --slurm` through a real Slurm: starts munge and a single-node Slurm
# (slurmctld + slurmd, Debian's slurm-wlm) in a temporary folder, submits the 2x2 job array,
# waits for it, gathers it with `sweep --collect` and checks the table. Exits 77 (ctest
# SKIPPED) with the reason when slurm-wlm or munge is missing or the cluster does not come up.
# Usage: slurm_sweep_test.sh AGRIMAP_CLI DEMO_DIR
set -uo pipefail
cli="$1"
demo="$2"
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch scontrol; do
  command -v "$tool" > /dev/null || skip "$tool not found (apt-get install slurm-wlm munge)"
done
tmp="$(mktemp -d /tmp/agrimap-slurm.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
host="$(hostname -s)"
user="$(id -un)"
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/munge"
chmod 700 "$tmp/munge"
mungekey -c -k "$tmp/munge/munge.key" || skip "mungekey failed"
munged --force -S "$tmp/munge/sock" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/pid" --log-file="$tmp/munge/log" --seed-file="$tmp/munge/seed" ||
  skip "munged did not start: $(cat "$tmp/munge/log" 2> /dev/null | tail -1)"
pids+=("$(cat "$tmp/munge/pid")")
cat > "$tmp/slurm.conf" << CONF
ClusterName=agrimaptest
SlurmctldHost=$host
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=sweep Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -i > "$tmp/ctld.out" 2>&1 &
pids+=($!)
slurmd -D > "$tmp/d.out" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 1 40); do
  if scontrol show node "$host" 2> /dev/null | grep -qE "State=(IDLE|MIXED)"; then up=1; break; fi
  sleep 0.5
done
[ -n "$up" ] || skip "the single-node Slurm did not come up: $(tail -1 "$tmp/slurmctld.log" \
  2> /dev/null) / $(tail -1 "$tmp/slurmd.log" 2> /dev/null)"
out="$tmp/sweep"
"$cli" sweep "$demo/demo.agrimap.json" --vary map_resolution=0.05,0.1 \
  --vary motion_filter_distance=0.1,0.3 --expect "$demo/demo.expect.json" --slurm -q \
  --out "$out" > /dev/null || { echo "FAIL: sweep --slurm"; exit 1; }
timeout 300 sbatch --wait -D "$tmp" "$out/sweep.slurm" ||
  { echo "FAIL: the job array failed"; tail -5 "$out"/cells/slurm-*.log; exit 1; }
"$cli" sweep --collect "$out" -q > "$tmp/collect.txt" ||
  { echo "FAIL: sweep --collect"; cat "$tmp/collect.txt"; exit 1; }
done_rows="$(grep -c ',done,' "$out/sweep.csv")"
[ "$done_rows" = 4 ] || { echo "FAIL: $done_rows of 4 cells done"; cat "$out/sweep.csv"; exit 1; }
grep -q '^best .*: ape_rmse ' "$tmp/collect.txt" ||
  { echo "FAIL: no best line"; cat "$tmp/collect.txt"; exit 1; }
[ -f "$out/best.agrimap.json" ] || { echo "FAIL: no best.agrimap.json"; exit 1; }
echo "PASS: 4 array tasks ran through Slurm; $(cat "$tmp/collect.txt")"
