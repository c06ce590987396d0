#!/bin/bash
# The paper preset on a cluster: Table 1 at full size (about 3.5e5 beads, 8 s, 3.2e5 steps).
#   sbatch slurm.sh            (submit again to continue: the run goes on from its latest
#                               complete checkpoint, dem/restart/<time>.complete)
# One MPI job holds OpenFOAM and LIGGGHTS on the same ranks: ntasks = numberOfSubdomains of
# the preset's decomposeParDict, cut along the stream (simple, n (1 1 N)); the DEM input takes
# the same grid (processors ${procs_x} ${procs_y} ${procs_z}), so both cut at the same planes.
#SBATCH --job-name=chuteDry-paper
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=12:00:00
#SBATCH --output=log.slurm-%j
cd "${SLURM_SUBMIT_DIR:-${0%/*}}" || exit 1
set -o pipefail
n=$(sed -n 's/^ *numberOfSubdomains *\([0-9]*\);.*/\1/p' presets/paper | head -1)
if [ -n "$SLURM_NTASKS" ] && [ "$SLURM_NTASKS" != "$n" ]; then
    echo "slurm.sh: --ntasks=$SLURM_NTASKS but presets/paper decomposes into $n" >&2
    exit 1
fi
# the project's environment, then the case's own Allrun (preset, mesh, decomposePar once,
# mpirun -np $n vansDemFoam -parallel, reconstructPar, post-processing)
./Allrun paper parallel
