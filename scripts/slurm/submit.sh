#!/usr/bin/env bash
# Submits a benthic learning study to SLURM: a job array of SHARDS tasks (one shard each), then
# a merge job that runs when every task has succeeded.
#
#   scripts/slurm/submit.sh SHARDS OUT [STUDY]
#
# STUDY: hyperparameters, reward-weights, all (default) or algorithms. Environment (all optional):
#   EPISODES, RUNS_PER_WEIGHTING, CONFIG   passed to `benthic sweep` (--episodes, ...)
#   BENTHIC      the benthic binary (default: `benthic` on PATH of the compute nodes)
#   SBATCH_ARGS  extra sbatch options for both jobs, e.g. "--partition=short --account=lab"
#   WAIT=1       block until the merge job has finished (sbatch --wait) and return its status
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 SHARDS OUT [STUDY]" >&2
  exit 2
fi
shards=$1
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
  echo "invalid SHARDS $shards: expected a positive integer" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
out=$(realpath -m "$2")
study=${3:-all}
mkdir -p "$out/logs"
unset SHARD # would pin every array task to one shard
read -r -a extra <<<"${SBATCH_ARGS:-}"
array=$(sbatch --parsable "${extra[@]}" --array="0-$((shards - 1))" \
  --output="$out/logs/shard-%a.out" --export="ALL,STUDY=$study,OUT=$out" "$here/sweep.sbatch")
array=${array%%;*}
wait=()
if [[ "${WAIT:-0}" == 1 ]]; then wait=(--wait); fi
echo "submitted array job $array ($shards shards of study $study); merged report: $out/merged/report.md"
sbatch --parsable "${extra[@]}" "${wait[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge.out" --export="ALL,OUT=$out" "$here/merge.sbatch"
