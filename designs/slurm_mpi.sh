#!/bin/bash
# designs/slurm_mpi.sh - a whole study as one MPI job (Repose built with -DREPOSE_MPI=ON).
#
#   sbatch --nodes=4 designs/slurm_mpi.sh designs/pa3200_l8.toml
#
# One rank per node, each running --jobs jobs at once on its cores; rank 0 hands out the jobs
# longest first as ranks ask for them and writes results/<study>/ (on a file system every node
# can reach). A killed job keeps its finished runs: submit it again to resume.
#SBATCH --job-name=repose-mpi
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=24:00:00
set -euo pipefail
design=${1:?usage: sbatch --nodes=N designs/slurm_mpi.sh DESIGN.toml}
srun repose run "$design" --jobs "${SLURM_CPUS_PER_TASK:-1}"
