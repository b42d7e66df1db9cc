"""What each part of the evidence asks for from an empty results/: jobs per rule, and job seconds.

Usage:
    python benchmarks/plan_parts.py [--results results [DIR ...]] [--parts evidence_fleets ...]
                                    [--out plan_parts.csv]
    python benchmarks/plan_parts.py --summary plan_parts.csv   # the per-part table again

For each part (a target: ``evidence_splits``, ``evidence_fleets``, ..., and the whole ``all
evidence``), a dry run in a fresh copy of this checkout's tracked files (no results/, so every
job is planned) gives its jobs per rule (Snakemake's job stats). Beside them, each rule's mean
and median job seconds recorded in the benchmark files of the ``--results`` folders (every
``benchmarks`` folder below them: the study's and each evidence root's), and the products, two
estimates of the part's job seconds (the mean carries the slow periods of the recorded runs,
the median a typical job). A rule no folder has recorded is listed with no seconds, and
the part's estimate says how many of its jobs that leaves out.

The jobs are exact (the plan); the seconds are an estimate: the recorded jobs ran at other times
(this machine's speed drifts 2-3x) and at other sizes (a rule's jobs differ, e.g. simulated sets
of 1,000 and of 10,000 machines). Parts share jobs (the benchmark runs, the study's networks), so
their sum exceeds the whole; the whole is its own plan.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from stage_times import rule_of  # noqa: E402
from study_time import fresh_copy  # noqa: E402

PARTS = (
    "all",
    "evidence_precision", "evidence_splits", "evidence_fidelity", "evidence_fraction",
    "evidence_diagnosis", "evidence_credit", "evidence_priors", "evidence_fleets",
    "evidence_rules", "evidence_benchmark_difficulty", "evidence_calibration",
    "evidence_calibrated", "evidence_difficulty", "evidence_unmodelled_levels",
    "evidence_unmodelled", "evidence_identified", "evidence_twin", "evidence_virtual",
    "evidence_fleet_data", "evidence_reading",
    "all evidence",
)
JOB_STATS = re.compile(r"^Job stats:\njob\s+count\n[- ]+\n(.*?)^total\s+(\d+)", re.M | re.S)


def planned_jobs(work: Path, targets: list[str], timeout: float = 1800) -> dict[str, int]:
    """Rule -> jobs of a dry run of ``targets`` in ``work`` (no results: every job)."""
    out = subprocess.run(["snakemake", *targets, "-n", "--quiet", "rules"], cwd=work,
                         capture_output=True, text=True, timeout=timeout)
    text = out.stdout + out.stderr
    if out.returncode != 0:
        raise RuntimeError(f"snakemake -n {' '.join(targets)} failed:\n{text[-2000:]}")
    match = JOB_STATS.search(text)
    if match is None:
        return {}  # nothing to do
    jobs = {}
    for line in match[1].splitlines():
        rule, count = line.split()
        jobs[rule] = int(count)
    if sum(jobs.values()) != int(match[2]):
        raise RuntimeError(f"{targets}: the job stats do not add up to their total")
    return jobs


def recorded_seconds(folders: list[Path]) -> pd.DataFrame:
    """Per rule: recorded jobs, mean and median job seconds (every benchmarks folder below)."""
    rows = []
    for root in folders:
        for bench in root.glob("**/benchmarks"):
            if not bench.is_dir():
                continue
            for path in bench.rglob("*.tsv"):
                table = pd.read_csv(path, sep="\t")
                rows.append({"rule": rule_of(path.relative_to(bench)),
                             "s": float(table["s"].iloc[0])})
    jobs = pd.DataFrame(rows, columns=["rule", "s"])
    return jobs.groupby("rule")["s"].agg(recorded="size", mean_s="mean", median_s="median")


def part_table(part: str, jobs: dict[str, int], seconds: pd.DataFrame) -> pd.DataFrame:
    """One part's rows: rule, planned jobs, recorded mean and median seconds, estimate."""
    table = pd.DataFrame({"part": part, "rule": list(jobs), "jobs": list(jobs.values())})
    table = table.join(seconds, on="rule")
    table["est_job_s"] = table["jobs"] * table["mean_s"]
    table["est_median_s"] = table["jobs"] * table["median_s"]
    return table.sort_values("est_job_s", ascending=False, na_position="last")


def summary(table: pd.DataFrame) -> pd.DataFrame:
    """Per part: jobs, estimated job seconds, and the jobs of rules with no record."""
    known = table.dropna(subset=["mean_s"])
    out = table.groupby("part", sort=False).agg(jobs=("jobs", "sum"))
    out["est_job_s"] = known.groupby("part", sort=False)["est_job_s"].sum()
    out["est_median_s"] = known.groupby("part", sort=False)["est_median_s"].sum()
    out["hotstart_ilc"] = table[table["rule"] == "hotstart_ilc"].set_index("part")["jobs"]
    unknown = table[table["mean_s"].isna()].groupby("part", sort=False)["jobs"].sum()
    out["jobs_unrecorded"] = unknown
    return out.fillna(0).astype({"jobs": int, "hotstart_ilc": int, "jobs_unrecorded": int})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, nargs="+", default=[Path("results")],
                        help="folders whose benchmark files give the job seconds")
    parser.add_argument("--parts", nargs="+", default=list(PARTS),
                        help="targets, one part each (quote a part of several targets)")
    parser.add_argument("--out", type=Path, help="write every part's rows as CSV")
    parser.add_argument("--summary", type=Path, metavar="CSV",
                        help="only summarize the rows of an earlier --out")
    args = parser.parse_args()
    if args.summary:
        print(summary(pd.read_csv(args.summary)).round(0).to_string())
        return
    missing = [str(f) for f in args.results if not f.is_dir()]
    if missing:
        sys.exit(f"--results: no such folder: {', '.join(missing)}")
    seconds = recorded_seconds(args.results)
    tables = []
    with tempfile.TemporaryDirectory(prefix="plan_parts_") as tmp:
        work = Path(tmp)
        fresh_copy(work)
        for part in args.parts:
            table = part_table(part, planned_jobs(work, part.split()), seconds)
            tables.append(table)
            print(f"\n{part}:")
            print(table.drop(columns="part").round(2).to_string(index=False), flush=True)
    rows = pd.concat(tables, ignore_index=True)
    if args.out:
        rows.to_csv(args.out, index=False)
    print("\nper part (est_job_s, est_median_s: planned jobs x recorded mean, median seconds, "
          "rules with a record):")
    print(summary(rows).round(0).to_string())


if __name__ == "__main__":
    main()
