"""The study locally and through the SLURM profiles, back to back on fresh copies, repeated.

Usage: python benchmarks/cluster_time.py [--repeats 2] [--profiles local slurm-batched]
                                         [--fleet M] [-- SNAKEMAKE-ARGUMENTS...]

The profiles need a running SLURM cluster (``tests/cluster/slurm.sh start``). Each repeat runs
``snakemake all`` once per profile, in the order given, each on a fresh copy of this checkout's
tracked files (no results/, no .snakemake/): ``--cores 2`` for ``local``, ``--workflow-profile
workflow/profiles/P`` for a profile P. Every run gets the arguments after ``--``; by default
``--configfile config/smoke.yaml``, or with ``--fleet M`` a config file of the paper's study on
a generated fleet of M machines, two thirds of them training (as ``planning.py`` plans it). It
prints each run's wall time, the machine's load average before it, its SLURM jobs and the
CPU-seconds per ILC job: the ILC job's own (the ``cpu_time`` of its benchmark file) and, for
slurm-batched, its group job's CPU time per member (the job logs, from the job script's
``times``); then each profile's wall time over the local run's, per repeat. ``--timeline``
also prints, for each slurm-batched run, every SLURM job's start and end (seconds after the
run's start), its cores, its CPU time and its members.
"""

from __future__ import annotations

import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml
from planning import train_systems
from study_time import fresh_copy

ILC_RULES = ("benchmark_ilc", "hotstart_ilc")
FLEET = "fleet_time.yaml"  # the config file of --fleet, in each fresh copy
TIMES = re.compile(r"^(\d+)m([\d.]+)s (\d+)m([\d.]+)s$", re.M)


def command(profile: str, extra: list[str]) -> list[str]:
    run = ["--cores", "2"] if profile == "local" else [
        "--workflow-profile", f"workflow/profiles/{profile}"]
    return ["snakemake", "all", *run, *extra]


def ilc_cpu(results: Path) -> tuple[int, float]:
    """The number of ILC jobs and their mean own CPU-seconds (benchmark files, cpu_time)."""
    values = []
    for rule in ILC_RULES:
        for tsv in (results / "benchmarks").glob(f"**/{rule}/*.tsv"):
            with open(tsv) as fh:
                values.append(float(next(csv.DictReader(fh, delimiter="\t"))["cpu_time"]))
    return len(values), statistics.mean(values) if values else float("nan")


def cpu_seconds(log_text: str) -> float | None:
    """The CPU time of a SLURM job's processes, from the job script's ``times`` (user + system)."""
    found = TIMES.findall(log_text)
    if len(found) < 2:
        return None
    um, us, sm, ss = found[-1]
    return 60 * int(um) + float(us) + 60 * int(sm) + float(ss)


def timeline(results: Path, t0: float) -> list[tuple[float, float, int, float, int, str]]:
    """(start, end, cores, CPU-seconds, members, name) of each SLURM job of a batched run."""
    rows = []
    for log in (results / "logs" / "slurm").glob("*.log"):
        text = log.read_text()
        start = re.search(r"^jobscript\.sh: .* cores (\d+), start (\d+\.\d+)$", text, re.M)
        end = re.search(r"^jobscript\.sh: SLURM job \S+ end (\d+\.\d+)", text, re.M)
        if start and end:
            rows.append((float(start[2]) - t0, float(end[1]) - t0, int(start[1]),
                         cpu_seconds(text) or 0.0,
                         len(set(re.findall(r"benchmark: (\S+\.tsv)", text))), log.stem))
    return sorted(rows)


def group_cpu_per_member(results: Path) -> float | None:
    """CPU-seconds of the batched profile's ILC group jobs per ILC job they ran (job logs)."""
    cpu, members = 0.0, 0
    for log in (results / "logs" / "slurm").glob("ilc_*.log"):
        text = log.read_text()
        if (seconds := cpu_seconds(text)) is not None:
            cpu += seconds
            members += len(set(re.findall(r"benchmark: (\S+\.tsv)", text)))
    return cpu / members if members else None


def one_run(profile: str, extra: list[str], fleet: int | None) -> dict:
    with tempfile.TemporaryDirectory(prefix="cluster_time_") as tmp:
        work = Path(tmp)
        fresh_copy(work)
        if fleet is not None:
            (work / FLEET).write_text(yaml.safe_dump({"fleet": {"machines": fleet},
                                                      "split": {"train_systems":
                                                                train_systems(fleet)}}))
        cmd = command(profile, extra)
        load = os.getloadavg()[0]
        t0, started = time.perf_counter(), time.time()
        done = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        log = done.stdout + done.stderr
        if done.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed (exit {done.returncode}):\n"
                     + "\n".join(log.splitlines()[-30:]))
        jobs = len(re.findall(r"with (?:SLURM jobid|external jobid)", log))
        n, own = ilc_cpu(work / "results")
        return {"wall": wall, "load": load, "jobs": jobs, "ilc": n, "own": own,
                "group": group_cpu_per_member(work / "results"),
                "timeline": timeline(work / "results", started)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=2, help="runs of each profile")
    ap.add_argument("--profiles", nargs="+", default=["local", "slurm-batched"],
                    help="local, or folders of workflow/profiles")
    ap.add_argument("--fleet", type=int, metavar="M", help="a generated fleet of M machines")
    ap.add_argument("--timeline", action="store_true", help="every SLURM job of batched runs")
    ap.add_argument("snakemake", nargs="*", help="arguments of every run (after --)")
    args = ap.parse_args()
    default = ["--configfile", FLEET if args.fleet else "config/smoke.yaml"]
    extra = args.snakemake or default
    if args.repeats < 1:
        ap.error("--repeats must be at least 1")
    print(f"snakemake all ... {' '.join(extra)}")
    walls: dict[str, list[float]] = {p: [] for p in args.profiles}
    for i in range(args.repeats):
        for profile in args.profiles:
            r = one_run(profile, extra, args.fleet)
            walls[profile].append(r["wall"])
            group = "" if r["group"] is None else f", group job CPU {r['group']:.2f} s per ILC job"
            print(f"run {i + 1}, {profile}: {r['wall']:.1f} s (load before {r['load']:.1f}); "
                  f"{r['jobs']} SLURM jobs; {r['ilc']} ILC jobs, own CPU {r['own']:.2f} s each"
                  f"{group}", flush=True)
            if args.timeline and r["timeline"]:
                print("  start    end  cores  CPU s  members  SLURM job")
                for start, end, cores, cpu, members, name in r["timeline"]:
                    print(f"{start:7.1f} {end:6.1f} {cores:6d} {cpu:6.1f} {members:8d}  {name}")
    if "local" in walls:
        for profile in args.profiles:
            if profile == "local":
                continue
            ratios = [b / a for a, b in zip(walls["local"], walls[profile], strict=True)]
            print(f"{profile} / local, per repeat: " + ", ".join(f"{x:.2f}" for x in ratios)
                  + f" (median {statistics.median(ratios):.2f})")


if __name__ == "__main__":
    main()
