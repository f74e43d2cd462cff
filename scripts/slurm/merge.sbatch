#!/bin/bash
# Merges the shard folders of a kitchensim sweep (run after the array with
# --dependency=afterok:ARRAY_JOB_ID; see scripts/slurm/submit-sweep).
#SBATCH --job-name=kitchensim-merge
set -euo pipefail
if (($# != 3)); then
  echo "merge.sbatch: expected KITCHENSIM OUT SHARDS, found $# arguments" >&2
  exit 2
fi
kitchensim=$1 out=$2 shards=$3
dirs=()
for ((k = 0; k < shards; k++)); do dirs+=("$out/shard-$k"); done
exec "$kitchensim" merge "${dirs[@]}" --out "$out/merged"
