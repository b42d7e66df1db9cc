"""Table I along the difficulty: each method's iterations saved and initial motion at each
difficulty level (a difficulty setting), over the level's generated fleets and on the study's
machines, against what the benchmark needs there; its Markdown tables and its figure."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .difficulty import charged_iterations

if TYPE_CHECKING:
    import matplotlib.pyplot as plt


def along_difficulty(rows: pd.DataFrame, benchmarks: pd.DataFrame, level: float) -> pd.DataFrame:
    """Per level (a difficulty setting), method, fidelity and
    metric, the average column's mean [Student-t interval at ``level``] over the level's
    generated fleets and the value on the study's machines; beside it the benchmark's mean
    iterations (over every pair, non-converged as budget + 1) and its non-converged runs, over
    the fleets and on the study's machines.

    ``rows``: tidy Table I rows with columns ``level`` and ``unit`` (a fleet seed, or "study"),
    and ``paper`` where Table I has the paper's value; ``benchmarks``: per level and unit,
    ``mean_iterations``, ``not_converged`` and ``pairs``.
    """
    from .evidence import t_interval

    out = []
    keys = ["level", "method", "fidelity", "metric"]
    average = rows[rows["system"] == "average"]
    for key, block in average.groupby(keys, sort=False):
        fleets = block[block["unit"] != "study"]
        study = block[block["unit"] == "study"]
        mean, _, lo, hi = t_interval(fleets["value"], level)
        bench = benchmarks[benchmarks["level"] == key[0]]
        bf, bs = bench[bench["unit"] != "study"], bench[bench["unit"] == "study"]
        out.append({
            **dict(zip(keys, key, strict=True)),
            "fleets_mean": mean, "fleets_ci_low": lo, "fleets_ci_high": hi,
            "n_fleets": int(fleets["value"].notna().sum()),
            "study": float(study["value"].iloc[0]) if len(study) else np.nan,
            "not_converged_fleets": int(fleets["n_not_converged"].sum()),
            "benchmark_iterations_fleets": float(bf["mean_iterations"].mean()),
            "benchmark_iterations_study": (float(bs["mean_iterations"].iloc[0]) if len(bs)
                                           else np.nan),
            "benchmark_not_converged_fleets": int(bf["not_converged"].sum()),
            "benchmark_pairs_fleets": int(bf["pairs"].sum()),
            "benchmark_not_converged_study": (int(bs["not_converged"].iloc[0]) if len(bs)
                                              else 0),
            "paper": (float(block["paper"].dropna().iloc[0]) if "paper" in block
                      and block["paper"].notna().any() else np.nan),
            "interval": f"t, {100 * level:g}%, over fleets",
        })
    return pd.DataFrame(out)


def benchmark_row(table: pd.DataFrame, budget: int) -> dict:
    """A benchmark dataset's mean iterations (non-converged as budget + 1), its non-converged
    runs and its pairs."""
    return {"mean_iterations": float(charged_iterations(table, budget).mean()),
            "not_converged": int((~table["converged"].astype(bool)).sum()),
            "pairs": len(table)}


def along_markdown(table: pd.DataFrame, metric: str, names: dict[str, str]) -> str:
    """One metric of ``along_difficulty`` as Markdown: a row per level, the benchmark's
    iterations, then each method's mean [interval] over fleets (the study's machines' value in
    brackets); the paper's average in a method's heading where Table I has it."""
    block = table[table["metric"] == metric]
    methods = list(dict.fromkeys(zip(block["method"], block["fidelity"].fillna(""), strict=True)))

    def heading(m: str, f: str) -> str:
        name = names.get(f"{m}/{f}" if f else m, f"{m} ({f})" if f else m)
        paper = _paper(block, m, f)
        return name if np.isnan(paper) else f"{name} (paper {paper:.0f})"

    head = ["level", "benchmark iterations: fleets (study)", "benchmark not converged",
            *[heading(m, f) for m, f in methods]]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for name, rows in block.groupby("level", sort=False):
        first = rows.iloc[0]
        cells = [name, f"{first['benchmark_iterations_fleets']:.2f} "
                       f"({first['benchmark_iterations_study']:.2f})",
                 f"{first['benchmark_not_converged_fleets']} of "
                 f"{first['benchmark_pairs_fleets']} ({first['benchmark_not_converged_study']})"]
        for m, f in methods:
            r = rows[(rows["method"] == m) & (rows["fidelity"].fillna("") == f)]
            if r.empty:
                cells.append("")
                continue
            r = r.iloc[0]
            ci = "" if np.isnan(r["fleets_ci_low"]) else (f" [{r['fleets_ci_low']:.0f}, "
                                                          f"{r['fleets_ci_high']:.0f}]")
            fleets = "-" if np.isnan(r["fleets_mean"]) else f"{r['fleets_mean']:.0f}{ci}"
            study = "" if np.isnan(r["study"]) else f" ({r['study']:.0f})"
            cells.append(fleets + study)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _paper(block: pd.DataFrame, method: str, fidelity: str) -> float:
    """The paper's value of a method in ``block`` (NaN when the paper has none)."""
    if "paper" not in block:
        return np.nan
    rows = block[(block["method"] == method) & (block["fidelity"].fillna("") == fidelity)]
    values = rows["paper"].dropna()
    return float(values.iloc[0]) if len(values) else np.nan


def savings_figure(table: pd.DataFrame, calibrated: str = "",
                   level: float = 0.95) -> plt.Figure:
    """Each method's iterations saved and initial motion (average column, mean and interval at
    ``level`` over fleets) against the benchmark's mean iterations of each difficulty level;
    the calibrated level marked, and the paper's averages as grey dotted lines (one per paper
    method: every burner-run fidelity shares the paper's burner-run value). A method without
    fleets (the study's machines only) is left out."""
    from .evidence import level_label
    from .figures import method_label, plt  # the study's figure backend and style

    metrics = [("iterations_saved", "iterations saved [%]"),
               ("initial_motion", "initial-motion improvement [%]")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    methods = list(dict.fromkeys(zip(table["method"], table["fidelity"].fillna(""),
                                     strict=True)))
    for ax, (metric, ylabel) in zip(axes, metrics, strict=True):
        block = table[table["metric"] == metric]
        papers: dict[str, float] = {}
        for k, (method, fidelity) in enumerate(methods):
            rows = block[(block["method"] == method) & (block["fidelity"].fillna("") == fidelity)]
            if rows["fleets_mean"].isna().all():
                continue
            x = rows["benchmark_iterations_fleets"].to_numpy()
            y = rows["fleets_mean"].to_numpy()
            err = np.vstack([y - rows["fleets_ci_low"].to_numpy(),
                             rows["fleets_ci_high"].to_numpy() - y])
            ax.errorbar(x, y, yerr=np.nan_to_num(err), marker="o", ms=4, capsize=2, lw=1,
                        color=f"C{k % 10}", label=method_label(method, fidelity))
            paper = _paper(block, method, fidelity)
            if not np.isnan(paper):
                papers.setdefault(method_label(method), paper)
        for name, paper in papers.items():
            ax.axhline(paper, color="0.35", ls=":", lw=1)
            ax.annotate(f"paper: {name} {paper:.0f}%", (0.99, paper), xycoords=("axes fraction",
                        "data"), ha="right", va="bottom", fontsize=7, color="0.35")
        if calibrated and (block["level"] == calibrated).any():
            ax.axvline(block[block["level"] == calibrated]["benchmark_iterations_fleets"].iloc[0],
                       color="0.4", ls="--", lw=0.8, label=f"calibrated ({calibrated})")
        ax.axhline(0, color="0.3", lw=0.8)
        ax.set_xlabel("benchmark: mean iterations over the level's fleets")
        ax.set_ylabel(ylabel)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="center right")
    fig.suptitle(f"Table I along the difficulty (average column; {level_label(level)} "
                 "intervals over fleets)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.83, 1))
    return fig
