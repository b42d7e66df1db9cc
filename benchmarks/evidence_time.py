"""Targets of the study from an empty results/, on fresh copies, recorded and paired.

Usage: python benchmarks/evidence_time.py [--against REV] [--repeats 1] [--keep DIR]
                                          [--targets all evidence]

Each repeat copies this checkout's tracked files (``study_time.fresh_copy``: no results/, no
.snakemake/) to a fresh folder and runs ``snakemake --cores 2 TARGETS`` there under
``breakdown.py record`` (the main Snakemake process's CPU and the machine's idle CPU sampled
every second); with ``--against REV``, the same for git revision REV first, the two back to
back. It prints each run's breakdown (``breakdown.py report``), then the wall times and their
paired ratios (this checkout / REV). ``--keep DIR`` keeps each run's folder
(``DIR/<label>-<repeat>``, results/ and the recording in results/breakdown) for later reports
and byte comparisons; without it the folders are removed.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

from breakdown import record, report
from study_time import fresh_copy, paired_ratios


def one_run(work: Path, targets: list[str], rev: str | None) -> float:
    """Wall seconds of the targets from an empty results/ in ``work`` (recorded there)."""
    work.mkdir(parents=True)
    fresh_copy(work, rev)
    out = work / "results" / "breakdown"
    cwd = os.getcwd()
    os.chdir(work)
    try:
        code = record(["snakemake", "--cores", "2", *targets], out, 1.0)
        if code != 0:
            sys.exit(f"{work}: snakemake {' '.join(targets)} failed (exit {code}); see {out}")
        report(out, work / "results")
    finally:
        os.chdir(cwd)
    return float((out / "run.tsv").read_text().splitlines()[1].split("\t")[1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", metavar="REV", help="git revision to run first, back to back")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--keep", type=Path, help="keep each run's folder here")
    ap.add_argument("--targets", nargs="+", default=["all", "evidence"])
    args = ap.parse_args()
    if args.repeats < 1:
        ap.error("--repeats must be at least 1")
    builds = {"this checkout": None} if args.against is None else {
        f"revision {args.against}": args.against, "this checkout": None}
    base = args.keep or Path(tempfile.mkdtemp(prefix="evidence_time_"))
    walls: dict[str, list[float]] = {label: [] for label in builds}
    try:
        for i in range(args.repeats):
            for label, rev in builds.items():
                name = f"{'rev-' + rev if rev else 'checkout'}-{i + 1}"
                print(f"\n== run {i + 1}, {label}: snakemake --cores 2 {' '.join(args.targets)}",
                      flush=True)
                walls[label].append(one_run(base / name, args.targets, rev))
    finally:
        if args.keep is None:
            shutil.rmtree(base, ignore_errors=True)
    print()
    for label, values in walls.items():
        print(f"{label}: wall " + ", ".join(f"{v:.1f} s" for v in values)
              + f" (median {statistics.median(values):.1f} s)")
    if args.against is not None:
        print(paired_ratios(walls, args.against))


if __name__ == "__main__":
    main()
