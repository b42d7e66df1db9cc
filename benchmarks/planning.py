"""Dry-run time and job count of the whole study for generated fleets of 3, 10, 30, 100 machines.

Usage: python benchmarks/planning.py [--repeats R] [--machines 3 10 30 100]
Each fleet is the paper study's config with ``fleet/machines`` = M and, as in the paper (2 of 3
systems), systems 2..1+round(2M/3) training. The 100-machine fleet is config/fleet100.yaml's.
Every plan runs in a fresh copy of the workflow without results (so every job is planned), on the
cores this machine has; prints the median wall time of ``snakemake -n`` (which lists every job)
and of ``snakemake -n --quiet`` (which does not), and the number of jobs.
"""

from __future__ import annotations

import argparse
import re
import shutil
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 30.0  # the 100-machine plan (stretch: 10 s)


def train_systems(machines: int) -> list[int]:
    """Two thirds of the fleet trains, system 1 is held out (the paper: systems 2 and 3 of 3)."""
    return list(range(2, 2 + round(2 * machines / 3)))


def plan(work: Path, configfile: Path, quiet: bool) -> tuple[float, int]:
    """Wall seconds and job count of one dry run."""
    args = ["snakemake", "-n", "--configfile", str(configfile)] + (["--quiet"] if quiet else [])
    start = time.perf_counter()
    out = subprocess.run(args, cwd=work, capture_output=True, text=True, timeout=900)
    seconds = time.perf_counter() - start
    if out.returncode != 0:
        raise RuntimeError(out.stderr[-2000:])
    jobs = re.search(r"^total\s+(\d+)", out.stdout + out.stderr, flags=re.M)
    return seconds, int(jobs[1]) if jobs else -1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--machines", type=int, nargs="+", default=[3, 10, 30, 100])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp) / "study"  # the workflow without its results and Snakemake's records
        shutil.copytree(ROOT, work, ignore=shutil.ignore_patterns(
            "results", ".snakemake", ".git", "__pycache__", ".venv", "docs", "tests"))
        print(f"{'machines':>8} {'jobs':>7} {'snakemake -n':>13} {'-n --quiet':>11}  target")
        for m in args.machines:
            cfg = work / f"fleet{m}.yaml"
            cfg.write_text(yaml.safe_dump({"fleet": {"machines": m},
                                           "split": {"train_systems": train_systems(m)}}))
            listed, quiet, jobs = [], [], -1
            for _ in range(args.repeats):
                s, jobs = plan(work, cfg, quiet=False)
                listed.append(s)
                s, _ = plan(work, cfg, quiet=True)
                quiet.append(s)
            t_listed, t_quiet = statistics.median(listed), statistics.median(quiet)
            verdict = ""
            if m == 100:
                verdict = f"{TARGET_S:.0f} s: {'hit' if t_listed <= TARGET_S else 'miss'}"
            print(f"{m:>8} {jobs:>7} {t_listed:>11.1f} s {t_quiet:>9.1f} s  {verdict}", flush=True)


if __name__ == "__main__":
    main()
