#!/usr/bin/env bash
# One shard of a benthic learning study per array task (see scripts/slurm/README.md).
#
#   sbatch --array=0-7 --export=ALL,STUDY=all,OUT=$PWD/sweep scripts/slurm/sweep.sbatch
#
# Task k of an array of N contiguous tasks runs `benthic sweep --shard k/N` into OUT/shards/k.
# A task that is requeued, preempted or resubmitted resumes its shard from the checkpoints there;
# to rerun one shard outside the array: sbatch --export=ALL,STUDY=all,OUT=...,SHARD=5/29 sweep.sbatch
#SBATCH --job-name=benthic-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=24:00:00
#SBATCH --requeue
set -euo pipefail
: "${OUT:?set OUT to the sweep folder (shards are written to OUT/shards/K)}"
STUDY=${STUDY:-all}
BENTHIC=${BENTHIC:-benthic}
if [[ -n "${SHARD:-}" ]]; then
  # One shard resubmitted outside its array: SHARD=K/N.
  k=${SHARD%%/*}
  n=${SHARD##*/}
else
  : "${SLURM_ARRAY_TASK_ID:?submit as a job array (sbatch --array=0-M ...) or set SHARD=K/N}"
  # Shard index from the task's position in the array, so --array=1-8 works as well as 0-7
  # (arrays with a step, e.g. 0-15:2, are not supported).
  k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
  n=${SLURM_ARRAY_TASK_COUNT:?this Slurm does not set SLURM_ARRAY_TASK_COUNT}
fi
args=(--study "$STUDY" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shards/$k")
if [[ -n "${EPISODES:-}" ]]; then args+=(--episodes "$EPISODES"); fi
if [[ -n "${RUNS_PER_WEIGHTING:-}" ]]; then args+=(--runs-per-weighting "$RUNS_PER_WEIGHTING"); fi
if [[ -n "${CONFIG:-}" ]]; then args+=(--config "$CONFIG"); fi
echo "benthic sweep ${args[*]} on $(hostname)"
exec "$BENTHIC" sweep "${args[@]}"
