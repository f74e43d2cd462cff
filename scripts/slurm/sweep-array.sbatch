#!/bin/bash
# One shard of a kitchensim sweep as one task of a Slurm job array. Submit with
#   sbatch --array=0-(N-1) --cpus-per-task=J scripts/slurm/sweep-array.sbatch KITCHENSIM SPEC OUT
# (or let scripts/slurm/submit-sweep do it). `kitchensim sweep` takes its shard K/N from
# SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT: K is 0-based, so the array must start at 0.
# A task that is requeued or resubmitted resumes its shard folder where it stopped.
#SBATCH --job-name=kitchensim-sweep
set -euo pipefail
kitchensim=$1 spec=$2 out=$3
jobs=${SLURM_CPUS_PER_TASK:-1}
exec "$kitchensim" sweep "$spec" --jobs "$jobs" --out "$out/shard-$SLURM_ARRAY_TASK_ID"
