#!/usr/bin/env bash
# A Slurm batch script for one gaitopt campaign over several nodes (submit: sbatch scripts/slurm-campaign.sh).
#SBATCH --job-name=gaitopt-campaign   # the name squeue shows
#SBATCH --nodes=4                     # machines to use
#SBATCH --ntasks-per-node=1           # one gaitopt rank per machine
#SBATCH --cpus-per-task=16            # cores per rank, used by its --threads workers
#SBATCH --time=12:00:00               # wall-time limit; an interrupted campaign resumes on resubmission
#SBATCH --output=gaitopt-%j.log       # progress and messages of rank 0 (%j: job id)
set -euo pipefail                     # stop at the first failing command
cd "$SLURM_SUBMIT_DIR"                # run where sbatch was called (the campaign folder is relative to it)
# Every rank runs the same command; rank 0 owns the folder, every rank evaluates with its threads.
srun --mpi=pmix ./build/gaitopt compare --budget 5000 --seeds 30 --threads "$SLURM_CPUS_PER_TASK" --out campaign
