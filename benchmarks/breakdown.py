"""Where a workflow run's time goes: stages, Snakemake's own CPU, job start-up, idle CPU.

Usage:
    python benchmarks/breakdown.py record [--out DIR] -- snakemake --cores 2 all evidence
    python benchmarks/breakdown.py report [DIR] [--results results]

``record`` runs the command (in the current folder), keeps its log (``DIR/snakemake.log``) and
samples, every ``--interval`` seconds, the CPU time of the command's own process (the main
Snakemake process: its threads, not its children) and the machine's CPU counters of
``/proc/stat`` (``DIR/samples.tsv``); then it prints the report. ``report`` prints, for a
recorded run (default DIR: ``results/breakdown``):

- the wall time, the CPU capacity (cores x wall) and how it was used: idle, the main Snakemake
  process, the jobs' processes and the rest (Snakemake's job processes outside the benchmark's
  view, the system);
- per stage (a group of rules): jobs, when it ran (first job start, last job end, seconds after
  the run's start, from the log's time stamps), the summed job seconds (benchmark files) and the
  idle CPU share while it was the only stage running;
- for the ILC jobs: the job time against the ``ILC run:`` time each job logs (start-up = job
  minus run), median and sum;
- the main Snakemake process's CPU per finished job.

Job seconds are the benchmark files' ``s`` (a job's wall time from its process's start to its
end). The idle share is the machine's (``/proc/stat``: idle and iowait over all counters).
"""

from __future__ import annotations

import argparse
import os
import re
import shlex
import statistics
import subprocess
import sys
import threading
import time
from datetime import datetime
from pathlib import Path

import numpy as np
import pandas as pd

# The stages of the study and its evidence, by rule (the rest: "summaries").
STAGES = {
    "build": ("build_solver", "build_rollout"),
    "benchmark": ("benchmark_ilc", "benchmark_dataset", "fleet", "split"),
    "simulated sets": ("simulate", "burner_run", "fidelity_labels"),
    "training": ("train_forest", "train_network", "train_network_sim_only", "learning_curve"),
    "predictions": ("predict", "hybrid_predict"),
    "hot starts": ("hotstart_ilc",),
}
ILC_RULES = ("benchmark_ilc", "hotstart_ilc")
STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
JOB = re.compile(r"^(?:local)?rule (\w+):$")
JOBID = re.compile(r"^\s+jobid: (\d+)$")
FINISHED = re.compile(r"^Finished jobid: (\d+) \(Rule: (\w+)\)$")
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def stage_of(rule: str) -> str:
    """The stage a rule belongs to."""
    for stage, rules in STAGES.items():
        if rule in rules:
            return stage
    return "summaries"


def proc_cpu(pid: int) -> float | None:
    """CPU seconds (user + system) of a process's own threads, None once it is gone."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS  # utime, stime


def machine_cpu() -> tuple[float, float]:
    """Seconds of all CPUs since boot: (idle + iowait, total), from /proc/stat."""
    values = [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    idle = values[3] + values[4]
    return idle / CLOCK_TICKS, sum(values[:8]) / CLOCK_TICKS


def record(command: list[str], out: Path, interval: float) -> int:
    """Run ``command``, sample it into ``out``, return its exit code."""
    out.mkdir(parents=True, exist_ok=True)
    log = (out / "snakemake.log").open("w")
    samples = (out / "samples.tsv").open("w")
    samples.write("t\tmain_cpu_s\tidle_s\ttotal_s\n")
    t0 = time.time()
    proc = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    stop = threading.Event()
    last = [0.0]

    def sample() -> None:
        while True:
            cpu = proc_cpu(proc.pid)
            if cpu is not None and proc.poll() is None:
                last[0] = cpu
            idle, total = machine_cpu()
            samples.write(f"{time.time() - t0:.2f}\t{last[0]:.2f}\t{idle:.2f}\t{total:.2f}\n")
            samples.flush()
            if stop.wait(interval):
                return

    thread = threading.Thread(target=sample, daemon=True)
    thread.start()
    code = proc.wait()
    stop.set()
    thread.join()
    log.close()
    samples.close()
    shown = shlex.join(command).replace("\t", "\\t").replace("\n", "\\n")  # one TSV field
    (out / "run.tsv").write_text(
        "start\twall_s\texit\tcores\tcommand\n"
        f"{t0:.3f}\t{time.time() - t0:.2f}\t{code}\t{os.cpu_count()}\t{shown}\n")
    return code


def job_windows(log_text: str, t0: float) -> pd.DataFrame:
    """Every job of the log: rule, jobid, start and end (seconds after ``t0``, 1 s stamps)."""
    rows: dict[int, dict] = {}
    stamp = t0
    rule = None
    for line in log_text.splitlines():
        if m := STAMP.match(line):
            stamp = datetime.strptime(m[1], "%a %b %d %H:%M:%S %Y").timestamp() - t0
        elif m := JOB.match(line):
            rule = m[1]
        elif (m := JOBID.match(line)) and rule is not None:
            rows[int(m[1])] = {"rule": rule, "start": stamp, "end": float("nan")}
            rule = None
        elif m := FINISHED.match(line):
            rows.setdefault(int(m[1]), {"rule": m[2], "start": float("nan")})["end"] = stamp
    table = pd.DataFrame.from_dict(rows, orient="index")
    table.index.name = "jobid"
    return table


def benchmark_seconds(results: Path) -> pd.DataFrame:
    """Every benchmark file under ``results``: rule and job seconds."""
    rows = []
    for path in results.rglob("benchmarks/**/*.tsv"):
        rel = path.relative_to(path.parents[0 if path.parent.name == "benchmarks" else 1])
        rule = rel.parts[0] if len(rel.parts) > 1 else re.sub(
            r"_(approximate|plant|consistent.*)$", "", path.stem)
        with path.open() as fh:
            fh.readline()
            first = fh.readline().split("\t")
        rows.append({"rule": rule, "s": float(first[0])})
    return pd.DataFrame(rows, columns=["rule", "s"])


def ilc_split(results: Path) -> tuple[list[float], list[float]]:
    """Job seconds and logged ILC run seconds of every ILC job with both, matched by job."""
    jobs, runs = [], []
    for bench in results.rglob("benchmarks/*_ilc/*.tsv"):
        rule = bench.parent.name
        if rule not in ILC_RULES:
            continue
        log = bench.parents[2] / "logs" / rule / (bench.stem + ".log")
        try:
            m = re.search(r"ILC run: ([\d.]+) s", log.read_text())
        except OSError:
            continue
        if m is None:
            continue
        with bench.open() as fh:
            fh.readline()
            jobs.append(float(fh.readline().split("\t")[0]))
        runs.append(float(m[1]))
    return jobs, runs


def idle_between(samples: pd.DataFrame, start: float, end: float) -> float:
    """The machine's idle share between two times of the run (nan if no samples)."""
    t = samples["t"].to_numpy()
    lo = max(int(np.searchsorted(t, start, side="right")) - 1, 0)  # last sample at or before
    hi = min(int(np.searchsorted(t, end, side="left")), len(t) - 1)  # first at or after
    if hi <= lo:
        return float("nan")
    idle = samples["idle_s"].iloc[hi] - samples["idle_s"].iloc[lo]
    total = samples["total_s"].iloc[hi] - samples["total_s"].iloc[lo]
    return idle / total if total > 0 else float("nan")


def report(out: Path, results: Path) -> None:
    """Print the breakdown of a recorded run."""
    run = pd.read_csv(out / "run.tsv", sep="\t").iloc[0]
    samples = pd.read_csv(out / "samples.tsv", sep="\t")
    wall, cores = float(run["wall_s"]), int(run["cores"])
    windows = job_windows((out / "snakemake.log").read_text(), float(run["start"]))
    finished = int(windows["end"].notna().sum())
    main_cpu = float(samples["main_cpu_s"].max())
    idle = idle_between(samples, 0, wall)
    bench = benchmark_seconds(results)
    job_s = float(bench["s"].sum())
    capacity = cores * wall
    print(f"command: {run['command']}")
    print(f"wall time {wall:.1f} s, {finished} jobs finished, {cores} CPUs: "
          f"{capacity:.0f} CPU-s of capacity")
    print(f"  idle (machine)                {idle * capacity:8.0f} CPU-s  {idle:6.1%}")
    print(f"  main Snakemake process        {main_cpu:8.0f} CPU-s  {main_cpu / capacity:6.1%}"
          f"  ({main_cpu / max(finished, 1):.3f} CPU-s per job)")
    print(f"  jobs (benchmark files, wall)  {job_s:8.0f} s      {job_s / capacity:6.1%}"
          f"  ({len(bench)} files)")
    jobs, runs = ilc_split(results)
    if jobs:
        startup = [j - r for j, r in zip(jobs, runs, strict=True)]
        print(f"  of which ILC jobs             {sum(jobs):8.0f} s      {len(jobs)} jobs: "
              f"ILC run {sum(runs):.0f} s, start-up {sum(startup):.0f} s; median job "
              f"{statistics.median(jobs):.3f} s, run {statistics.median(runs):.3f} s, "
              f"start-up {statistics.median(startup):.3f} s")
    print("\nstages (seconds after the run's start; job seconds from the benchmark files):")
    windows["stage"] = windows["rule"].map(stage_of)
    bench["stage"] = bench["rule"].map(stage_of)
    rows = []
    for stage, part in windows.groupby("stage", sort=False):
        start, end = float(part["start"].min()), float(part["end"].max())
        rows.append({"stage": stage, "jobs": len(part), "first start": start, "last end": end,
                     "span_s": end - start,
                     "job_s": float(bench.loc[bench["stage"] == stage, "s"].sum()),
                     "idle": idle_between(samples, start, end)})
    table = pd.DataFrame(rows).sort_values("first start").set_index("stage")
    table["idle"] = table["idle"].map(lambda v: f"{v:.0%}")
    print(table.to_string(float_format=lambda v: f"{v:.1f}"))
    print("\nidle CPU share over the run, by tenth:")
    edges = [wall * k / 10 for k in range(11)]
    shares = [idle_between(samples, a, b) for a, b in zip(edges, edges[1:], strict=False)]
    print("  " + " ".join(f"{s:5.0%}" for s in shares))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="mode", required=True)
    rec = sub.add_parser("record", help="run a command and sample it")
    rec.add_argument("--out", type=Path, default=Path("results/breakdown"))
    rec.add_argument("--interval", type=float, default=1.0, help="seconds between samples")
    rec.add_argument("--results", type=Path, default=Path("results"))
    rec.add_argument("command", nargs=argparse.REMAINDER)
    rep = sub.add_parser("report", help="print the breakdown of a recorded run")
    rep.add_argument("out", type=Path, nargs="?", default=Path("results/breakdown"))
    rep.add_argument("--results", type=Path, default=Path("results"))
    args = ap.parse_args()
    if args.mode == "record":
        command = args.command[1:] if args.command[:1] == ["--"] else args.command
        if not command:
            ap.error("record: give the command after --")
        if args.interval <= 0:
            ap.error("--interval must be above 0")
        code = record(command, args.out, args.interval)
        report(args.out, args.results)
        sys.exit(code)
    if not (args.out / "run.tsv").is_file():
        sys.exit(f"{args.out}: no recorded run (run.tsv); record one first")
    report(args.out, args.results)


if __name__ == "__main__":
    main()
