#!/bin/sh
# cancel.sh JOBID... -- the cancel command of workflow/profiles/slurm-batched.
#
# When a run is interrupted (Ctrl-C, SIGINT), snakemake-executor-plugin-cluster-generic runs
# `cancel.sh JOBID...` for its active jobs (one executable, no shell, up to
# cluster-generic-cancel-nargs ids per call, killed after 2 s). JOBID is what `sbatch
# --parsable` printed: ID, or ID;CLUSTER (cancelled with -M CLUSTER). This runs one `scancel`
# per cluster. A job that has ended meanwhile ("Invalid job id", "already completing or
# completed") is not an error; any other scancel error is printed and exits with its status.
if [ "$#" -eq 0 ]; then
    echo "usage: cancel.sh JOBID..." >&2
    exit 2
fi
errfile=$(mktemp) || exit 1
trap 'rm -f "$errfile"' EXIT
status=0

# cancel [CLUSTER] IDS...: one scancel; ignore the errors of jobs that are gone already.
cancel() {
    where=$1
    shift
    if [ -n "$where" ]; then scancel -M "$where" "$@" 2>"$errfile"; else scancel "$@" 2>"$errfile"; fi
    rc=$?
    [ "$rc" -eq 0 ] && return 0
    if grep -v -e 'Invalid job id' -e 'already completing or completed' "$errfile" | grep -q .; then
        cat "$errfile" >&2
        status=$rc
    fi
}

plain=
clusters=
for jobid in "$@"; do
    case $jobid in
        *\;*) c=${jobid#*;}
            case " $clusters " in *" $c "*) ;; *) clusters="$clusters $c" ;; esac ;;
        *) plain="$plain $jobid" ;;
    esac
done
# shellcheck disable=SC2086 # job ids are words without blanks
[ -n "$plain" ] && cancel "" $plain
for c in $clusters; do
    ids=
    for jobid in "$@"; do
        case $jobid in *";$c") ids="$ids ${jobid%%;*}" ;; esac
    done
    # shellcheck disable=SC2086
    cancel "$c" $ids
done
exit "$status"
