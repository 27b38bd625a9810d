#!/usr/bin/env bash
# examples/slurm_array.sh on a real single-node Slurm cluster: munged, slurmctld and slurmd started
# here with a configuration in a temporary directory, every daemon stopped by its pid at the end.
#  1. The example sweep as a 3-task array plus the dependent merge job: the merged runs.csv equals
#     a one-machine `batch` of the same sweep, apart from wall times.
#  2. A task cancelled mid-way and the array resubmitted: the resumed shards merge to the same
#     runs.csv (nothing lost, nothing run twice).
# Exits 77 (ctest: skipped) with the reason when Slurm or munge is not installed or not root.
# Usage: slurm_test.sh DISCOVERAGE_BINARY SOURCE_DIR
set -uo pipefail
bin="$(realpath "$1")"
src="$(realpath "$2")"

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: $tool not found (Debian: apt-get install slurm-wlm munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIPPED: a private slurmd needs root (run as root, e.g. in CI)"
  exit 77
fi

source "$(dirname "$0")/harness.sh"
chmod 711 "$tmp"
pids=()
stop_cluster() {
  squeue -h -o %A 2>/dev/null | xargs -r scancel 2>/dev/null
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
  rm -rf "$tmp"
}
trap stop_cluster EXIT

fail_with_logs() {
  echo "FAILED: $1"
  for f in "$tmp"/*.log "$tmp"/out/*.out; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
  done
  exit 1
}

# Two free TCP ports for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

mungekey -c -k "$tmp/munge.key" >/dev/null 2>&1 || fail_with_logs "mungekey"
chmod 400 "$tmp/munge.key"
munged -F -f --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" >/dev/null 2>&1 &
pids+=($!)

host="$(hostname -s)"
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/out"
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=discoverage-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
for _ in $(seq 50); do munge -S "$tmp/munge.sock" -n >/dev/null 2>&1 && break; sleep 0.1; done
slurmctld -D -i >/dev/null 2>&1 &
pids+=($!)
slurmd -D >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -qx idle && break
  sleep 0.2
done
sinfo -h -o %t 2>/dev/null | grep -qx idle || fail_with_logs "the node did not come up idle"

export DISCOVERAGE="$bin"
cd "$src" || exit 1
sweep=examples/sweep.yaml
# The example asks for 8 CPUs per task; this node has fewer, and command-line options override
# the script's #SBATCH lines.
submit() {  # submit RESULTS [sbatch options...]: prints the job id
  local results="$1"; shift
  sbatch --parsable --cpus-per-task=1 --output="$tmp/out/slurm-%A_%a.out" "$@" \
    examples/slurm_array.sh "$sweep" "$results"
}
wait_for() {  # wait_for JOBID SECONDS: until the job (all its tasks) left the queue
  local job="$1" deadline=$((SECONDS + $2))
  while [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; do
    [ $SECONDS -lt $deadline ] || fail_with_logs "job $job still queued after $2 s"
    sleep 0.5
  done
}
completed() {  # completed JOBID: every task of the job ended COMPLETED
  local states
  states="$(scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | sort -u)"
  [ "$states" = "JobState=COMPLETED" ] || { echo "job $1: $states"; return 1; }
}
# runs.csv without wall_time_s, rows sorted by run index: what must not depend on where a run ran.
comparable() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i != "wall_time_s") keep[i] = 1 }
           { line = ""; for (i = 1; i <= NF; ++i) if (i in keep) line = line (line == "" ? "" : ",") $i
             print line }' "$1" | { read -r header; echo "$header"; sort -t, -k2,2n; }
}

"$bin" batch "$sweep" --out "$tmp/local" --jobs 2 >/dev/null 2>&1 || fail_with_logs "local batch"
comparable "$tmp/local/runs.csv" >"$tmp/local.csv"
runs=$(($(wc -l <"$tmp/local.csv") - 1))

# 1. Array of three shards, merge after them.
array=$(submit "$tmp/r1" --array=1-3) || fail_with_logs "sbatch of the array"
merge=$(MERGE=1 submit "$tmp/r1" --dependency=afterok:"$array") || fail_with_logs "sbatch of the merge"
wait_for "$array" 600
wait_for "$merge" 120
check "array tasks completed" completed "$array"
check "merge job completed" completed "$merge"
check "merged runs.csv equals the one-machine batch" \
  diff <(comparable "$tmp/r1/merged/runs.csv") "$tmp/local.csv"

# 2. Task 1 cancelled after its first finished run, then the whole array submitted again.
array=$(submit "$tmp/r2" --array=1-3) || fail_with_logs "sbatch of the second array"
deadline=$((SECONDS + 300))
rows() { if [ -f "$1" ]; then wc -l <"$1"; else echo 0; fi; }  # rows FILE: lines, 0 if absent
until [ "$(rows "$tmp/r2/shard_1/runs.csv")" -ge 2 ]; do
  [ $SECONDS -lt $deadline ] || fail_with_logs "shard 1 finished no run"
  sleep 0.1
done
scancel "${array}_1"
wait_for "$array" 600
partial=$(($(wc -l <"$tmp/r2/shard_1/runs.csv") - 1))
check "the cancelled task stopped before its shard was done" test "$partial" -lt $((runs / 3))
again=$(submit "$tmp/r2" --array=1-3) || fail_with_logs "sbatch of the resubmitted array"
merge=$(MERGE=1 submit "$tmp/r2" --dependency=afterok:"$again") || fail_with_logs "sbatch of the merge"
wait_for "$again" 600
wait_for "$merge" 120
check "resubmitted array completed" completed "$again"
check "after cancel and resubmit the merge equals the one-machine batch" \
  diff <(comparable "$tmp/r2/merged/runs.csv") "$tmp/local.csv"

echo "slurm: $passed passed, $failed failed ($runs runs per sweep)"
[ "$failed" -eq 0 ]
