#!/usr/bin/env bash
# A radiant render across the nodes of a Slurm job, one rank per node using all its cores:
#
#   sbatch --nodes=4 examples/slurm/render.sbatch SCENE.xml OUT.exr [radiant render options]
#
# Rank 0 (on the first node) writes OUT.exr and, every 10 minutes, OUT.exr.state: a job that
# hits its time limit resumes with `--resume OUT.exr.state` in the next job. RADIANT names the
# program (default: radiant on the PATH). See docs/distributed.md.
#SBATCH --job-name=radiant
#SBATCH --ntasks-per-node=1
#SBATCH --exclusive
#SBATCH --time=24:00:00
#SBATCH --output=radiant-%j.log
set -euo pipefail
scene=$1 out=$2
shift 2
# Every core of the node for the rank's threads, unless the options say --threads.
threads=(--threads "${SLURM_CPUS_ON_NODE:-1}")
for a in "$@"; do [ "$a" = --threads ] && threads=(); done
srun --mpi=pmix "${RADIANT:-radiant}" render "$scene" -o "$out" "${threads[@]}" \
  --checkpoint 600 "$@"
