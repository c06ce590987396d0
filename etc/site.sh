# The site file: where this machine's OpenFOAM v1912, LIGGGHTS 3.8 and MPI are, and how a
# parallel run is launched. etc/bashrc sources it first, so every Allrun, test and job script
# sees the same environment. The defaults are Debian 12's packages as bin/setup installs them;
# every value can be set in the environment instead (it wins over this file), or in a copy of
# this file named by CFDDEM_SITE (keep a cluster's copy outside the checkout:
# `export CFDDEM_SITE=$HOME/cfddem-site.sh` before `. etc/bashrc` or `sbatch`).

# A cluster's modules (placeholders: the names differ from site to site; `module avail`):
# module purge
# module load gcc/12 openmpi/4.1
# module load openfoam/v1912        # if it sets up OpenFOAM itself: CFDDEM_FOAM_BASHRC= below
# module load liggghts/3.8          # then LIGGGHTS_INC / LIGGGHTS_LIB to its folders

# OpenFOAM's etc/bashrc to source (the v1912 source tree bin/setup fetched, configured as
# Debian built its binaries); empty: OpenFOAM is already set up (a module did it)
: "${CFDDEM_FOAM_BASHRC=$CFDDEM_PROJECT/build/OpenFOAM-v1912/etc/bashrc}"
# OpenFOAM's MPI flavour for wmake (SYSTEMOPENMPI: the mpicc/mpirun on PATH)
: "${CFDDEM_WM_MPLIB:=SYSTEMOPENMPI}"

# LIGGGHTS: the folder holding its headers (library_cfd_coupling.h), found in the first of
# $LIGGGHTS_DIR/include/liggghts, $LIGGGHTS_DIR/src, /usr/include/liggghts and
# /usr/local/include/liggghts that has it; LIGGGHTS_LIB: the folder of libliggghts.so, empty
# for the linker's default folders (Debian's /usr/lib/x86_64-linux-gnu)
if [ -z "${LIGGGHTS_INC:-}" ]; then
    for _cfddem_d in ${LIGGGHTS_DIR:+"$LIGGGHTS_DIR/include/liggghts" "$LIGGGHTS_DIR/src"} \
                     /usr/include/liggghts /usr/local/include/liggghts; do
        if [ -f "$_cfddem_d/library_cfd_coupling.h" ]; then
            LIGGGHTS_INC=$_cfddem_d
            break
        fi
    done
    unset _cfddem_d
fi
: "${LIGGGHTS_LIB:=}"
export LIGGGHTS_INC LIGGGHTS_LIB

# How a case's parallel run starts (etc/caseFunctions): auto = srun inside a SLURM job,
# mpirun elsewhere; or srun, or mpirun
: "${CFDDEM_LAUNCHER:=auto}"
# srun's MPI plugin (Open MPI 4.1 under SLURM 22.05 starts only with pmix; `srun --mpi=list`)
: "${CFDDEM_SRUN_MPI:=pmix}"
# Where a job script puts its run folders (<case>-<preset>): on a cluster, the scratch space
: "${CFDDEM_RUNS:=$CFDDEM_PROJECT/runs}"
# How many times a job that reached its time limit resubmits itself to continue
: "${CFDDEM_MAX_RESUBMITS:=20}"
export CFDDEM_LAUNCHER CFDDEM_SRUN_MPI CFDDEM_RUNS CFDDEM_MAX_RESUBMITS
