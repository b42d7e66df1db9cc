"""Snakemake's own CPU per job on a synthetic DAG: N short jobs, all ready at once, one summary.

Usage: python benchmarks/scheduler_rounds.py [--jobs 1000] [--seconds 0.2] [--repeats 1]
                                             [--lift] [-- SNAKEMAKE-SETTINGS...]

Each run writes a throw-away workflow (``rule job``: sleep, write one file, with ``benchmark:``
like the study's jobs; ``rule summary``: all of them) to a temporary folder and runs
``snakemake --cores 2 --verbose`` there with the settings after ``--`` (none: Snakemake's
defaults with the greedy scheduler); ``--lift`` includes the study's
``workflow/rules/scheduling.smk`` (the workaround for the job rate limiter). It prints the wall
time, the CPU time of the main Snakemake process (sampled from /proc every 0.25 s), its CPU per
job, and the scheduling rounds (the ``Ready jobs`` lines of the verbose log) per job. It shows
the scheduler's cost on a DAG with none of the study's work in it: the ILC jobs of the evidence
are thousands of jobs ready at once, like these.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import tempfile
import time
from pathlib import Path

SNAKEFILE = """\
{include}N = int(config["jobs"])


rule all:
    input:
        "summary.txt",


rule summary:
    input:
        expand("out/{{i}}.txt", i=range(N)),
    output:
        "summary.txt",
    shell:
        "cat {{input}} > {{output}}"


rule job:
    output:
        "out/{{i}}.txt",
    benchmark:
        "bench/{{i}}.tsv"
    shell:
        "sleep {seconds}; echo {{wildcards.i}} > {{output}}"
"""
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")
SCHEDULING = Path(__file__).resolve().parents[1] / "workflow" / "rules" / "scheduling.smk"


def own_cpu(pid: int) -> float | None:
    """CPU seconds of a process's own threads, None once it is gone."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS


def one_run(jobs: int, seconds: float, settings: list[str], lift: bool
            ) -> tuple[float, float, int]:
    """Wall seconds, main-process CPU seconds and scheduling rounds of one run."""
    with tempfile.TemporaryDirectory(prefix="scheduler_rounds_") as tmp:
        work = Path(tmp)
        include = f'include: "{SCHEDULING}"\n\n\n' if lift else ""
        (work / "Snakefile").write_text(SNAKEFILE.format(seconds=seconds, include=include))
        cmd = ["snakemake", "all", "--cores", "2", "--scheduler", "greedy", "--verbose",
               *settings, "--config", f"jobs={jobs}"]
        log = work / "snakemake.log"
        t0 = time.perf_counter()
        with log.open("w") as out:
            proc = subprocess.Popen(cmd, cwd=work, stdout=out, stderr=subprocess.STDOUT)
            cpu = 0.0
            while proc.poll() is None:
                cpu = own_cpu(proc.pid) or cpu
                time.sleep(0.25)
        wall = time.perf_counter() - t0
        text = log.read_text()
        if proc.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed:\n" + "\n".join(text.splitlines()[-20:]))
        return wall, cpu, text.count("Ready jobs")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=1000)
    ap.add_argument("--seconds", type=float, default=0.2, help="each job's sleep")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--lift", action="store_true",
                    help="include workflow/rules/scheduling.smk (no job rate limiter locally)")
    ap.add_argument("settings", nargs=argparse.REMAINDER, help="after --: Snakemake settings")
    args = ap.parse_args()
    if args.jobs < 1 or args.repeats < 1 or args.seconds < 0:
        ap.error("--jobs and --repeats must be at least 1, --seconds at least 0")
    settings = args.settings[1:] if args.settings[:1] == ["--"] else args.settings
    label = " ".join(["--lift"] * args.lift + settings) or "(defaults)"
    for i in range(args.repeats):
        wall, cpu, rounds = one_run(args.jobs, args.seconds, settings, args.lift)
        print(f"{label}: run {i + 1}, {args.jobs} jobs of {args.seconds:g} s: wall {wall:.1f} s, "
              f"main process {cpu:.1f} CPU-s = {cpu / args.jobs:.3f} per job, "
              f"{rounds} scheduling rounds = {rounds / args.jobs:.1f} per job", flush=True)


if __name__ == "__main__":
    main()
