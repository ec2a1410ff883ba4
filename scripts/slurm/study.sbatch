#!/bin/bash
# Slurm batch script: the case study (Table 1, 100 runs per column) with its replications spread
# over 4 nodes × 8 ranks. Every rank runs the whole command on the same input; rank 0 writes OUT.
# Submit from the repository root after `make build`:  sbatch scripts/slurm/study.sbatch
# Results are byte-identical to `pedroute study` in one process (docs/distributed.md).
#SBATCH --job-name=pedroute-study
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=pedroute-study-%j.log
set -euo pipefail
SCENARIO=${SCENARIO:-scenarios/case-study.json}
OUT=${OUT:-out/case-study-$SLURM_JOB_ID}
# One thread per rank: the ranks already fill the cores. OUT must be on a file system every node
# sees only for rank 0, which alone writes it.
srun --mpi=pmix build/release/pedroute study "$SCENARIO" --runs 100 --threads "$SLURM_CPUS_PER_TASK" --out "$OUT"
