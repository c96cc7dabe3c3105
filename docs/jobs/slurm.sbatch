#!/bin/bash
# A Slurm array job rendering a batch in 16 parts, each task its own (lighthouse/shards.py reads
# SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT: no --shard needed).
# --skip-existing: a requeued or preempted task keeps what it (or an earlier run) finished.
#SBATCH --job-name=lighthouse
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --output=logs/lighthouse-%A_%a.out

set -euo pipefail
# Without a GPU the node renders with Mesa's llvmpipe (EGL, or OSMesa): install libegl1 libegl-mesa0
# libgl1-mesa-dri (or libosmesa6) on the nodes; with one, EGL uses it.
srun lighthouse render scenes/*.yaml -o renders/ --skip-existing --jobs "${SLURM_CPUS_PER_TASK}"
