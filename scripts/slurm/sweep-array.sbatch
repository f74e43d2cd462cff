#!/bin/bash
# One shard of a kitchensim sweep as one task of a Slurm job array. Submit with
#   sbatch --array=0-(N-1) --cpus-per-task=J scripts/slurm/sweep-array.sbatch KITCHENSIM SPEC OUT
# (or let scripts/slurm/submit-sweep do it). `kitchensim sweep` takes its shard K/N from
# SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT (no --shard here): K is 0-based, so the array must
# be 0-(N-1) with step 1, and every task of any other array exits 2 before running anything
# (otherwise --array=1-N would run N-1 shards and silently leave shard 0 out).
# A task that is requeued or resubmitted resumes its shard folder where it stopped.
#SBATCH --job-name=kitchensim-sweep
set -euo pipefail
if (($# != 3)); then
  echo "sweep-array.sbatch: expected KITCHENSIM SPEC OUT, found $# arguments" >&2
  exit 2
fi
kitchensim=$1 spec=$2 out=$3
id=${SLURM_ARRAY_TASK_ID:-} count=${SLURM_ARRAY_TASK_COUNT:-}
min=${SLURM_ARRAY_TASK_MIN:-} max=${SLURM_ARRAY_TASK_MAX:-}
if [[ -z $id || -z $count ]]; then
  echo "sweep-array.sbatch: not a job array task: submit with sbatch --array=0-(N-1)" >&2
  exit 2
fi
if [[ $min != 0 || $max != $((count - 1)) ]]; then
  echo "sweep-array.sbatch: the array is $min-$max with $count tasks; a sweep in N shards" \
    "needs --array=0-(N-1) (shard K/N is task K)" >&2
  exit 2
fi
jobs=${SLURM_CPUS_PER_TASK:-1}
exec "$kitchensim" sweep "$spec" --jobs "$jobs" --out "$out/shard-$id"
