#!/bin/sh
# submit.sh [SBATCH-OPTION...] JOBSCRIPT -- the submit command of workflow/profiles/slurm-batched.
#
# snakemake-executor-plugin-cluster-generic fills the job's threads and resources into the
# profile's cluster-generic-submit-cmd and runs it through a shell with the job script's path
# appended; the first line printed is the job id. This runs `sbatch --parsable` with those
# options, after leaving out every option given as --NAME=none (slurm_account: none and
# slurm_partition: none mean the cluster's default), and writes the SLURM job's output to
# results/logs/slurm/NAME-ID.log (NAME: the rule, or the group and its rules; the folder is
# made first: sbatch does not make it). It prints what sbatch prints, ID or ID;CLUSTER.
LOGS=results/logs/slurm

mkdir -p "$LOGS" || exit 1
n=$#
for arg in "$@"; do
    shift
    case $arg in
        --*=none) ;;
        *) set -- "$@" "$arg" ;;
    esac
done
[ "$n" -gt 0 ] || { echo "usage: submit.sh [SBATCH-OPTION...] JOBSCRIPT" >&2; exit 2; }
exec sbatch --parsable --output="$LOGS/%x-%j.log" "$@"
