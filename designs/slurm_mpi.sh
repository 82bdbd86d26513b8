#!/bin/bash
# designs/slurm_mpi.sh - a whole study as one MPI job (Repose built with -DREPOSE_MPI=ON) that
# requeues itself until the study is finished.
#
#   sbatch --nodes=4 designs/slurm_mpi.sh designs/pa3200_l8.toml
#
# One rank per node, each running --jobs jobs at once on its cores; rank 0 hands out the jobs
# longest first as ranks ask for them and writes results/<study>/ (on a file system rank 0's
# node can reach), the other ranks' checkpoints included.
#
# The time limit: --signal=B:USR1@300 has Slurm send SIGUSR1 to this script 300 s before it; the
# trap passes it to srun, which passes it to every rank. Each rank checkpoints its running jobs
# (within a second) and the study ends with exit code 130, "interrupted, resumable"; the script
# then requeues the job (--requeue), and the next allocation resumes every job from its
# checkpoint, bit for bit, with any number of nodes. A SIGTERM (scancel, pre-emption) checkpoints
# the same way but is not requeued here (a pre-empted job with --requeue is requeued by Slurm).
#SBATCH --job-name=repose-mpi
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
#SBATCH --signal=B:USR1@300
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
design=${1:?usage: sbatch --nodes=N designs/slurm_mpi.sh DESIGN.toml}
srun repose run "$design" --jobs "${SLURM_CPUS_PER_TASK:-1}" &
step=$!
warned=0
trap 'warned=1; kill -USR1 "$step" 2> /dev/null || true' USR1
while kill -0 "$step" 2> /dev/null; do wait "$step" || true; done  # a trap ends a wait early
status=0
wait "$step" || status=$?
if [ "$warned" -eq 1 ] && [ "$status" -eq 130 ]; then
  scontrol requeue "$SLURM_JOB_ID"  # the time limit came first: continue in a new allocation
fi
exit "$status"
