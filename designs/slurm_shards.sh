#!/bin/bash
# designs/slurm_shards.sh - a study split over a Slurm job array, then merged; each task requeues
# itself until its shard is finished.
#
#   sbatch --array=1-8 designs/slurm_shards.sh designs/pa3200_l8.toml
#   # when every task has finished:
#   repose merge designs/pa3200_l8.toml results/pa3200_l8_shard_*_of_8 --out results/pa3200_l8
#
# Each task runs its share of the jobs (balanced by estimated cost, the same split on every
# task) into results/<study>_shard_K_of_N on all the cores it is given. The time limit:
# --signal=B:USR1@300 has Slurm send SIGUSR1 to this script 300 s before it; the trap passes it to
# repose, which checkpoints its running jobs (within a second) and ends with exit code 130,
# "interrupted, resumable"; the script then requeues the task (--requeue), which resumes every
# job from its checkpoint, bit for bit. A task killed outright keeps its finished jobs and the
# checkpoints it had written: resubmit the same array index to resume.
#SBATCH --job-name=repose-shard
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --signal=B:USR1@300
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
design=${1:?usage: sbatch --array=1-N designs/slurm_shards.sh DESIGN.toml}
repose run "$design" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" &
run=$!
warned=0
trap 'warned=1; kill -USR1 "$run" 2> /dev/null || true' USR1
while kill -0 "$run" 2> /dev/null; do wait "$run" || true; done  # a trap ends a wait early
status=0
wait "$run" || status=$?
if [ "$warned" -eq 1 ] && [ "$status" -eq 130 ]; then
  scontrol requeue "$SLURM_JOB_ID"  # this array task's own id: continue in a new allocation
fi
exit "$status"
