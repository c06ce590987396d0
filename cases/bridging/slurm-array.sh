#!/bin/bash
# The clogging sweep on a cluster: one SLURM array task per (treatment, opening/d_p, seed), each
# a serial run (bigParticle kernels must not be cut by processor boundaries), then a job that
# collects them (runs.csv, summary.csv, critical.json, clogging.png). From any folder:
#   cases/bridging/slurm-array.sh [cfddem.sweep arguments] [-- sbatch options]
#   sbatch cases/bridging/slurm-array.sh [cfddem.sweep arguments]      (the same, from a job)
# This one script counts the runs (cfddem.sweep --count), submits the array of exactly that
# many tasks and the collect job after it, all with the same sweep arguments, so the array
# runs the sweep it was counted from. Without arguments: the full sweep below (SWEEP).
# A relative --out is taken from the folder the script was called in (every task runs there).
# The environment is etc/site.sh's. Collect by hand: python -m cfddem.sweep <arguments> --collect
#SBATCH --job-name=bridging
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=%x-%A_%a.out

# this script's path, not the folder sbatch was called in (SLURM runs a copy of the script
# from its spool folder: the submitted path is in the job's record)
self=$0
[ -n "$SLURM_JOB_ID" ] && self=$(scontrol show job -o "$SLURM_JOB_ID" | sed -n '/ Command=/{s/.* Command=\([^ ]*\).*/\1/p;q}')
here=$(cd "${self%/*}" && pwd) || exit 1
self=$here/${self##*/}
. "$here/../../etc/bashrc" || exit 1

SWEEP_DEFAULT="--treatments dry prescribed coupled --ratios 1.5 2 2.5 3 3.5 4 4.5 5 5.5 6 7 8
               --seeds 20 --out $here/post/sweep"
role=submit
case "${1:-}" in
    --task) role=task; shift ;;          # an array task (the submitter passes these two)
    --collect-job) role=collect; shift ;;
esac
sweep=() sbatchOpts=()
while [ "$#" -gt 0 ] && [ "$1" != -- ]; do sweep+=("$1"); shift; done
[ "${1:-}" = -- ] && { shift; sbatchOpts=("$@"); }
# shellcheck disable=SC2206
[ "${#sweep[@]}" -gt 0 ] || sweep=($SWEEP_DEFAULT)

case "$role" in
    task)
        exec python -m cfddem.sweep "${sweep[@]}" --slurm "${SLURM_ARRAY_TASK_ID:?not an array task}" ;;
    collect)
        exec python -m cfddem.sweep "${sweep[@]}" --collect ;;
esac

n=$(python -m cfddem.sweep "${sweep[@]}" --count) || exit 1
if ! [ "$n" -ge 1 ] 2>/dev/null; then
    echo "slurm-array.sh: the sweep '${sweep[*]}' has no runs" >&2
    exit 1
fi
# from a job: the same folder the job was submitted from, for the relative paths
[ -n "${SLURM_SUBMIT_DIR:-}" ] && cd "$SLURM_SUBMIT_DIR"
array=$(sbatch --parsable --array="0-$((n - 1))" "${sbatchOpts[@]}" "$self" --task "${sweep[@]}") \
    || exit 1
array=${array%%;*}
collect=$(sbatch --parsable --dependency="afterany:$array" --job-name=bridging-collect \
          --output=%x-%j.out "${sbatchOpts[@]}" "$self" --collect-job "${sweep[@]}") || exit 1
echo "bridging sweep: $n runs: array job $array (tasks 0-$((n - 1))), collect job $collect" \
     "after it; sweep: ${sweep[*]}"
