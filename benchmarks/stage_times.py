"""Per-rule job times and peak memory of the last workflow run, against the speed targets.

Usage: python benchmarks/stage_times.py [results]
Reads Snakemake's benchmark files (results/benchmarks, and results/evidence/**/benchmarks for the
evidence's other study roots: splits, fleets, virtual machines), the ILC run times the ILC jobs log
(results/logs) and the simulated set's size. Prints, per rule: jobs, summed, median and longest
job seconds and peak resident memory (max_rss, MB); then each target with hit or miss (medians).
The wall time of a stage on 2 cores is about its summed seconds / 2 for rules with many jobs.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

ILC_RULES = ("benchmark_ilc", "hotstart_ilc")
NETWORK_RULES = ("train_network", "learning_curve")


def rule_of(rel: Path) -> str:
    """The rule of a benchmark file (relative to its benchmarks folder): its folder, or its name
    without the fidelity (``train_network_consistent-lag2``: ``train_network``)."""
    if len(rel.parts) > 1:
        return rel.parts[0]
    if rel.stem == "train_network_consistent_sim_only":
        return "train_network_sim_only"
    return re.sub(r"_(approximate|plant|consistent)(-[a-z0-9_]+)?$", "", rel.stem)


def job_table(root: Path, evidence: bool = False) -> pd.DataFrame:
    """Every job's seconds and peak memory: the study's (results/benchmarks), or the evidence
    studies' (every results/evidence/**/benchmarks: splits, fleets, the virtual machines)."""
    folders = sorted(root.glob("evidence/**/benchmarks")) if evidence else [root / "benchmarks"]
    rows = []
    for folder in folders:
        for path in sorted(folder.rglob("*.tsv")):
            t = pd.read_csv(path, sep="\t")
            rows.append({"rule": rule_of(path.relative_to(folder)), "s": float(t["s"].iloc[0]),
                         "max_rss": float(t["max_rss"].iloc[0])})
    return pd.DataFrame(rows, columns=["rule", "s", "max_rss"])


def logged_run_seconds(root: Path, rule: str) -> list[float]:
    """The 'ILC run: x s' lines the ILC jobs write to their logs."""
    out = []
    for log in (root / "logs" / rule).glob("*.log"):
        m = re.search(r"ILC run: ([\d.]+) s", log.read_text())
        if m:
            out.append(float(m.group(1)))
    return out


def verdict(value: float, target: float, unit: str) -> str:
    """A figure beside its target, with hit or miss."""
    hit = "hit" if value <= target else "miss"
    return f"{value:8.2f} {unit:<3} target <= {target:g} {unit}: {hit}"


def rule_table(jobs: pd.DataFrame) -> pd.DataFrame:
    """Per rule: jobs, summed, median and longest seconds, peak memory (MB)."""
    return jobs.groupby("rule").agg(jobs=("s", "size"), total_s=("s", "sum"),
                                    median_s=("s", "median"), max_s=("s", "max"),
                                    max_rss_mb=("max_rss", "max"))


def figures(root: Path, table: pd.DataFrame | None = None
            ) -> dict[str, tuple[float, float | None, str]]:
    """The speed issue's figures of a run: name -> (value, target or None, unit), medians.

    ``table``: the run's ``rule_table``, if already read."""
    table = rule_table(job_table(root)) if table is None else table
    out: dict[str, tuple[float, float | None, str]] = {}
    for rule in ILC_RULES:
        if rule not in table.index:
            continue
        job = float(table.loc[rule, "median_s"])
        out[f"{rule} job (median)"] = (job, 0.5, "s")
        run = logged_run_seconds(root, rule)
        if run:
            out[f"{rule} ILC run (median)"] = (float(np.median(run)), 0.3, "s")
            out[f"{rule} start-up (job - run)"] = (job - float(np.median(run)), None, "s")
    shards = sorted((root / "simulated").glob("**/shard*.npz"))
    if shards and "simulate" in table.index:
        samples = sum(len(np.load(p)["index"]) for p in shards)
        out[f"simulate, per 1000 samples ({samples})"] = (
            1000 * float(table.loc["simulate", "total_s"]) / samples, 30, "s")
    light = table[~table.index.isin(NETWORK_RULES)]
    if len(light):
        out["peak memory, every job but the network's"] = (float(light["max_rss_mb"].max()),
                                                             1024, "MB")
    return out


def show(name: str, value: float, target: float | None, unit: str) -> str:
    """One line of a figure, with its verdict when it has a target."""
    tail = verdict(value, target, unit) if target is not None else f"{value:8.2f} {unit}"
    return name.ljust(34) + tail


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "results")
    table = rule_table(job_table(root))
    print(table.sort_values("total_s", ascending=False).round(2).to_string())
    print(f"\nall jobs: {table['total_s'].sum():.0f} s of job time\n")
    extra = job_table(root, evidence=True)
    if len(extra):
        ev = extra.groupby("rule").agg(jobs=("s", "size"), total_s=("s", "sum"),
                                       median_s=("s", "median"))
        print("evidence studies (results/evidence/**/), jobs of the evidence's other study roots:")
        print(ev.sort_values("total_s", ascending=False).round(2).to_string())
        print(f"evidence studies: {ev['total_s'].sum():.0f} s of job time (the evidence's "
              "shared jobs, e.g. the oracle, segments and simulated sets, are counted above)")
        print(f"every job under {root}: {table['total_s'].sum() + ev['total_s'].sum():.0f} s "
              "of job time\n")
    for name, (value, target, unit) in figures(root, table).items():
        line = show(name, value, target, unit)
        if name.startswith("peak memory"):
            heavy = table[(table["max_rss_mb"] > 1024) & ~table.index.isin(NETWORK_RULES)]
            line += f" ({', '.join(heavy.index)})" if len(heavy) else ""
        print(line)


if __name__ == "__main__":
    main()
