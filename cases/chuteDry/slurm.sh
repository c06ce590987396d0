#!/bin/bash
# This case on a cluster, as a SLURM job, submitted from any folder:
#   sbatch [sbatch options] cases/chuteDry/slurm.sh [paper|small|<preset file>] [--run-dir DIR]
# paper (the default): Table 1 at full size (about 3.5e5 beads, 8 s, 3.2e5 steps).
# The run goes to its own folder, DIR or $CFDDEM_RUNS/chuteDry-<preset> (etc/site.sh; on a
# cluster, scratch space): a copy of this case, with the job's log log.slurm-<job id>.
# The environment (modules, OpenFOAM, LIGGGHTS, MPI) is etc/site.sh's; the ranks start with
# srun on the job's --ntasks (here 16, the preset's numberOfSubdomains; small: 2). Another
# count works too (./Allrun <preset> parallel N: the preset's cuts across the width kept
# where the count divides by them). One MPI job holds OpenFOAM and LIGGGHTS on the same
# ranks, both cut at the same planes.
# Ten minutes before the time limit SLURM signals the job (--signal): the solver writes a
# checkpoint (time folder + dem/restart/<time>.complete) and stops, and the job resubmits
# itself to continue from it (at most CFDDEM_MAX_RESUBMITS times). Submitting the same
# command again also continues; a complete run is left as it is.
#SBATCH --job-name=chuteDry
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --signal=B:USR1@600
#SBATCH --output=%x-%j.out

# a signal can come before the functions below are read (a time limit shorter than the
# --signal lead sends USR1 at the start): note it at once, slurmRunStoppable acts on it
trap '_slurmEarlyStop=USR1' USR1
trap '_slurmEarlyStop=${_slurmEarlyStop:-TERM}' TERM

# this script's folder, not the one sbatch was called in (SLURM runs a copy of the script
# from its spool folder: the submitted path is in the job's record)
self=$0
[ -n "$SLURM_JOB_ID" ] && self=$(scontrol show job -o "$SLURM_JOB_ID" | sed -n '/ Command=/{s/.* Command=\([^ ]*\).*/\1/p;q}')
here=$(cd "${self%/*}" && pwd) || exit 1
project=$here/../..
[ -f "$project/etc/slurmFunctions" ] || project=${CFDDEM_PROJECT:?a copy of the case: set CFDDEM_PROJECT}
. "$project/etc/caseFunctions" || exit 1
. "$CFDDEM_PROJECT/etc/slurmFunctions" || exit 1
. "$CFDDEM_PROJECT/cases/chuteShared/chuteFunctions" || exit 1

chuteJob "$self" paper "$@"
