#!/bin/sh
# status.sh JOBID -- the status command of workflow/profiles/slurm-batched.
#
# snakemake-executor-plugin-cluster-generic runs `status.sh 'JOBID'` for every active job at
# each status check and needs exactly one line on stdout: running, success or failed. JOBID is
# what `sbatch --parsable` printed: ID, or ID;CLUSTER on a multi-cluster site (-M CLUSTER).
#
# How it decides (each step only when the one before it does not know the job):
#   1. squeue -j ID: a job it lists is decided by the state it shows (pending, running,
#      completing, suspended and the like: running);
#   2. the job has left squeue: `scontrol show job ID` (the controller keeps ended jobs for
#      MinJobAge): success only for JobState=COMPLETED with ExitCode=0:0, failed for any other
#      ended state, running while it says the job is active;
#   3. the controller no longer knows the job ("Invalid job id"): sacct, when the cluster has an
#      accounting database, decides the same way;
#   4. no accounting database, or no record in it: failed. A job SLURM no longer knows is never
#      reported running, so a run cannot wait forever on it.
# A SLURM command that fails for another reason (the controller does not answer) is tried
# TRIES times, PAUSE seconds apart (3 and 2; environment: SLURM_STATUS_TRIES, SLURM_STATUS_PAUSE);
# then this script exits 1 with the error, and Snakemake stops ("Failed to obtain job status").
# A state this script does not know exits 1 as well.
TRIES=${SLURM_STATUS_TRIES:-3}
PAUSE=${SLURM_STATUS_PAUSE:-2}

if [ "$#" -ne 1 ] || [ -z "$1" ]; then
    echo "usage: status.sh JOBID" >&2
    exit 2
fi
id=${1%%;*}
cluster=
case $1 in *\;*) cluster=${1#*;} ;; esac

# ask CMD ARGS...: run a SLURM command with -M CLUSTER when the job id names one; its stdout
# in $out (lines "CLUSTER: name" removed), stderr in $err; returns its exit status.
ask() {
    cmd=$1
    shift
    errfile=$(mktemp) || exit 1
    if [ -n "$cluster" ]; then
        out=$("$cmd" -M "$cluster" "$@" 2>"$errfile")
    else
        out=$("$cmd" "$@" 2>"$errfile")
    fi
    rc=$?
    out=$(printf '%s\n' "$out" | grep -v '^CLUSTER: ')
    err=$(cat "$errfile")
    rm -f "$errfile"
    return "$rc"
}

# ask_retry CMD ARGS...: ask, again after PAUSE seconds while the command fails for another
# reason than an unknown job id. Returns 0 (answer in $out), 3 (SLURM does not know the job).
ask_retry() {
    n=1
    while :; do
        ask "$@" && return 0
        case $err in *"Invalid job id"*) return 3 ;; esac
        if [ "$n" -ge "$TRIES" ]; then
            echo "status.sh: '$*' failed $TRIES times (exit $rc): $err" >&2
            exit 1
        fi
        n=$((n + 1))
        sleep "$PAUSE"
    done
}

# verdict STATE EXITCODE: print running, success or failed for a SLURM job state and exit code
# (EXITCODE empty when the source has none); exit 1 for a state not known here.
verdict() {
    case $1 in
        PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | STOPPED | RESIZING | \
            REQUEUED | REQUEUE_FED | REQUEUE_HOLD | RESV_DEL_HOLD | SIGNALING | STAGE_OUT)
            echo running ;;
        COMPLETED)
            if [ -z "$2" ] || [ "$2" = 0:0 ]; then echo success; else echo failed; fi ;;
        FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | PREEMPTED | BOOT_FAIL | \
            DEADLINE | REVOKED | SPECIAL_EXIT)
            echo failed ;;
        *)
            echo "status.sh: job $id has a state not known here: '$1'" >&2
            exit 1 ;;
    esac
}

# 1. squeue lists the jobs that have not ended (its default states).
if ask_retry squeue -h -j "$id" -o %T; then
    state=$(printf '%s\n' "$out" | head -n 1 | tr -d '[:space:]')
    if [ -n "$state" ]; then
        verdict "$state" ""
        exit 0
    fi
fi

# 2. The job has left squeue: the controller's record of it, with its exit code.
if ask_retry scontrol show job -o "$id"; then
    state=$(printf '%s\n' "$out" | sed -n 's/.*[[:space:]]JobState=\([A-Z_]*\).*/\1/p' | head -n 1)
    code=$(printf '%s\n' "$out" | sed -n 's/.*[[:space:]]ExitCode=\([0-9]*:[0-9]*\).*/\1/p' | head -n 1)
    if [ -n "$state" ]; then
        verdict "$state" "${code:-unknown}"
        exit 0
    fi
fi

# 3. The controller has forgotten the job: the accounting database, if there is one.
if ask sacct -n -X -P -o State,ExitCode -j "$id"; then
    line=$(printf '%s\n' "$out" | sed -n '/./{p;q;}')
    if [ -n "$line" ]; then
        state=${line%%|*}
        verdict "${state%% *}" "${line#*|}"  # "CANCELLED by 0" -> CANCELLED
        exit 0
    fi
    why="sacct has no record of it"
else
    why="sacct: ${err:-exit $rc}"
fi

# 4. Nobody knows the job: it has ended, and nothing says it succeeded.
echo "status.sh: SLURM no longer knows job $1 (not in squeue or scontrol; $why): failed" >&2
echo failed
