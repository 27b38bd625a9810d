#!/usr/bin/env bash
# A sweep as a Slurm job array: N tasks, each runs its shard (1-based K = task id) and resumes
# when the task is requeued or resubmitted; afterwards one dependent job merges the shards.
#
#   sbatch --array=1-8 examples/slurm_array.sh examples/sweep.yaml results
#   # when all tasks are done (or chained with --dependency=afterok:<array job id>):
#   MERGE=1 sbatch examples/slurm_array.sh examples/sweep.yaml results
#
# The shard count N is the size of the array (SLURM_ARRAY_TASK_COUNT), so the same script works
# for any --array=1-N. Every task must see the same sweep file: the shards record a copy, and
# merge refuses shards of different sweeps and names every missing or duplicated run.
#
#SBATCH --job-name=discoverage-sweep
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

sweep="${1:?usage: slurm_array.sh SWEEP.yaml RESULTS_DIR}"
results="${2:?usage: slurm_array.sh SWEEP.yaml RESULTS_DIR}"
bin="${DISCOVERAGE:-build/release/apps/discoverage}"

if [ "${MERGE:-0}" = 1 ]; then
  shards=("$results"/shard_*)
  exec "$bin" merge "${shards[@]}" --out "$results/merged"
fi

K="${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}"
N="${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N}"
mkdir -p "$results"
# --resume: a requeued task (preemption, time limit, node failure) continues where it stopped.
exec "$bin" batch "$sweep" --out "$results/shard_$K" --shard "$K/$N" --resume --jobs "${SLURM_CPUS_PER_TASK:-1}"
