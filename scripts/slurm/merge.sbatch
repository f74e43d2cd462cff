#!/bin/bash
# Merges the shard folders of a kitchensim sweep (run after the array with
# --dependency=afterok:ARRAY_JOB_ID; see scripts/slurm/submit-sweep).
#SBATCH --job-name=kitchensim-merge
set -euo pipefail
kitchensim=$1 out=$2 shards=$3
dirs=()
for ((k = 0; k < shards; k++)); do dirs+=("$out/shard-$k"); done
exec "$kitchensim" merge "${dirs[@]}" --out "$out/merged"
