#!/bin/bash
# The clogging sweep on a cluster: one SLURM array task per (treatment, opening/d_p, seed), each
# a serial run (bigParticle kernels must not be cut by processor boundaries); then collect.
#   sbatch --array=0-$(( $(python -m cfddem.sweep $SWEEP --count) - 1 )) cases/bridging/slurm-array.sh
#   python -m cfddem.sweep $SWEEP --collect          # runs.csv, summary.csv, critical.json, PNG
# with the same SWEEP arguments in all three (exported below as the default).
#SBATCH --job-name=bridging
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=bridging-%A_%a.out
set -e
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/../..}"
SWEEP=${SWEEP:-"--treatments dry prescribed coupled --ratios 1.5 2 2.5 3 3.5 4 4.5 5 5.5 6 7 8 --seeds 20 --out cases/bridging/post/sweep"}
. etc/bashrc
python -m cfddem.sweep $SWEEP --slurm "${SLURM_ARRAY_TASK_ID:?run as a SLURM array task}"
