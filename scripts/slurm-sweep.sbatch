#!/bin/bash
# A gyrosphere sweep as a Slurm job array: array task K of N runs slice K of N of the sweep
# (runs K, K+N, K+2N, ...) into one folder on a file system every node sees; afterwards
# `gyrosphere --headless --merge "$GYRO_OUT"` writes sweep.csv. Submit it with, for example:
#
#   export GYRO_SWEEP="--preset case3 --duration 70 --sweep K1=0.5:2:40 --sweep mu_i=0.05:0.2:25"
#   export GYRO_OUT=$HOME/sweeps/k1-mu
#   sbatch --array=1-50 scripts/slurm-sweep.sbatch
#
# Variables (sbatch passes the submitting shell's environment to the job):
#   GYRO_SWEEP  the sweep's options as for `gyrosphere --headless` (--preset or --params, --set,
#               --duration, the integrator options, every --sweep); no value may hold a space
#   GYRO_OUT    the sweep's folder (--out-dir), on a shared file system
#   GYRO_BIN    the program (default: gyrosphere, found on PATH)
# Set by Slurm: SLURM_ARRAY_TASK_ID (K), SLURM_ARRAY_TASK_COUNT (N) and SLURM_CPUS_PER_TASK
# (runs at a time within a task; 1 when not given). The array must be numbered 1-N with N at
# most the sweep's number of runs. A task stopped by its time limit keeps its finished runs:
# submitting the same array again runs only the others, and so does --merge DIR --resume.
#SBATCH --job-name=gyrosphere-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=gyrosphere-sweep-%A_%a.out
set -euo pipefail
: "${GYRO_SWEEP:?set GYRO_SWEEP to the sweep options, e.g. --preset case3 --sweep K1=0.5:2:40}"
: "${GYRO_OUT:?set GYRO_OUT to the sweep folder on a shared file system}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
: "${SLURM_ARRAY_TASK_COUNT:?submit with sbatch --array=1-N}"
# shellcheck disable=SC2086  # GYRO_SWEEP is a list of options, split on purpose
exec "${GYRO_BIN:-gyrosphere}" --headless $GYRO_SWEEP --out-dir "$GYRO_OUT" \
    --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --jobs "${SLURM_CPUS_PER_TASK:-1}"
