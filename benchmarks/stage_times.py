"""Per-rule job times of the last workflow run, from Snakemake's benchmark files.

Usage: python benchmarks/stage_times.py [results/benchmarks]
Prints, per rule: jobs, summed job seconds, mean, max, and peak memory (max_rss, MB). The wall
time of a stage on 2 cores is about the summed seconds / 2 for rules with many jobs.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "results/benchmarks")
    rows = []
    for path in sorted(root.rglob("*.tsv")):
        rel = path.relative_to(root)
        rule = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        t = pd.read_csv(path, sep="\t")
        rows.append({"rule": rule, "s": float(t["s"].iloc[0]),
                     "max_rss": float(t["max_rss"].iloc[0])})
    table = pd.DataFrame(rows).groupby("rule").agg(
        jobs=("s", "size"), total_s=("s", "sum"), mean_s=("s", "mean"), max_s=("s", "max"),
        max_rss_mb=("max_rss", "max"))
    print(table.sort_values("total_s", ascending=False).round(2).to_string())
    print(f"\nall jobs: {table['total_s'].sum():.0f} s of job time")


if __name__ == "__main__":
    main()
