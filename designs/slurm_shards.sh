#!/bin/bash
# designs/slurm_shards.sh - a study split over a Slurm job array, then merged.
#
#   sbatch --array=1-8 designs/slurm_shards.sh designs/pa3200_l8.toml
#   # when every task has finished:
#   repose merge designs/pa3200_l8.toml results/pa3200_l8_shard_*_of_8 --out results/pa3200_l8
#
# Each task runs its share of the jobs (balanced by estimated cost, the same split on every
# task) into results/<study>_shard_K_of_N on all the cores it is given. A task that is killed
# (time limit, pre-emption) keeps its finished jobs: resubmit the same array index to resume.
#SBATCH --job-name=repose-shard
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
set -euo pipefail
design=${1:?usage: sbatch --array=1-N designs/slurm_shards.sh DESIGN.toml}
repose run "$design" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
