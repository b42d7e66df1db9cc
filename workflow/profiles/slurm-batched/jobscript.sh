#!/bin/sh
# properties = {properties}
#
# jobscript.sh -- the job script template of workflow/profiles/slurm-batched (Snakemake's
# `jobscript` setting). Snakemake fills in the job's properties and its command, and formats
# this file the way Python formats a string, so the shell's own braces below are doubled.
#
# The command starts one Snakemake process (remote mode, local executor) that runs the job's
# rules: a group job's members side by side, up to the --cores it is given. Snakemake gives it
# the profile's `cores` (or `all`, every CPU the node lets the job see, when the profile sets
# none); this script gives it the CPUs SLURM allocated to the job instead (SLURM_CPUS_PER_TASK,
# from sbatch --cpus-per-task), so a group's members never use more cores than the group job
# asked for. It writes the SLURM job id, the cores, the job's start and end (Unix seconds, to
# the millisecond) and the CPU time of its processes to the job's log, and exits with the
# command's status.
started=$(date +%s.%3N)
job=$(cat <<'SNAKEMAKE_JOB_COMMAND'
{exec_job}
SNAKEMAKE_JOB_COMMAND
)
cores=${{SLURM_CPUS_PER_TASK:-}}
if [ -n "$cores" ]; then
    job=$(printf '%s\n' "$job" | sed "s/ --cores [^ ]* / --cores $cores /")
    case $job in
        *" --cores $cores "*) ;;
        *) echo "jobscript.sh: no --cores in the job's command; it runs as Snakemake wrote it" ;;
    esac
fi
echo "jobscript.sh: SLURM job ${{SLURM_JOB_ID:-?}} on ${{SLURMD_NODENAME:-?}}," \
    "cores ${{cores:-as Snakemake gave}}, start $started"
(eval "$job")
rc=$?
echo "jobscript.sh: SLURM job ${{SLURM_JOB_ID:-?}} end $(date +%s.%3N) exit $rc"
echo "jobscript.sh: CPU time (user, system) of this script, then of the job's processes:"
times
exit "$rc"
