#!/usr/bin/env bash
# Joins the shards of OUT/shards/* into OUT/merged (report.json, report.md, runs.csv, figures).
# Submitted by submit.sh with --dependency=afterok on the array job.
#SBATCH --job-name=benthic-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
set -euo pipefail
: "${OUT:?set OUT to the sweep folder}"
BENTHIC=${BENTHIC:-benthic}
shopt -s nullglob
shards=("$OUT"/shards/*)
if [[ ${#shards[@]} -eq 0 ]]; then
  echo "no shards in $OUT/shards" >&2
  exit 1
fi
exec "$BENTHIC" sweep merge "${shards[@]}" --out "$OUT/merged"
