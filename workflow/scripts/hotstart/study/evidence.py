"""Evidence beyond one Table I: Table I over many splits, with the mean, the standard
deviation and a Student-t interval per cell, and its Markdown summary. The starts the
evidence compares without learning are in ``baselines``."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

METHOD_NAMES = {"direct": "Direct", "burner": "Burner-run", "copy": "Copy (baseline)",
                "oracle": "Oracle (reference)", "mean": "Mean (baseline)",
                "transfer": "Transfer (baseline)", "drive_model": "Drive model (baseline)",
                "true_model": "True model (reference)"}
FIDELITY_NAMES = {"consistent_sim_only": "consistent, simulated set only"}


def level_label(level: float) -> str:
    """A confidence level as the tables and figures print it: 0.95 -> '95%'."""
    return f"{100 * level:g}%"


def system_label(system: str) -> str:
    """A system's column name: '1' -> 'Sys. 1'; 'average' and 'pooled' as they are."""
    return f"Sys. {system}" if str(system).isdigit() else str(system)


def t_interval(values, level: float = 0.95) -> tuple[float, float, float, float]:
    """(mean, standard deviation, low, high): Student-t interval of the mean over splits.

    NaN values (a cell without pairs) are left out; with fewer than two values the spread and
    the interval are NaN.
    """
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (np.nan,) * 4
    mean = float(v.mean())
    if v.size < 2:
        return mean, np.nan, np.nan, np.nan
    sd = float(v.std(ddof=1))
    half = float(stats.t.ppf(0.5 + level / 2, v.size - 1)) * sd / np.sqrt(v.size)
    return mean, sd, mean - half, mean + half


def summarize(rows: pd.DataFrame, level: float = 0.95) -> pd.DataFrame:
    """One row per method x fidelity x metric x system over the splits in ``rows``.

    ``rows``: the tidy per-split tables (columns split_seed, method, fidelity, metric, system,
    value, paper, n_pairs, n_not_converged).
    """
    out = []
    keys = ["method", "fidelity", "metric", "system"]
    for key, block in rows.groupby(keys, sort=False):
        mean, sd, lo, hi = t_interval(block["value"], level)
        out.append({**dict(zip(keys, key, strict=True)), "mean": mean, "std": sd,
                    "ci_low": lo, "ci_high": hi, "interval": f"t, {level_label(level)}",
                    "n_splits": int(block["value"].notna().sum()),
                    "n_not_converged": int(block["n_not_converged"].sum()),
                    "paper": float(block["paper"].iloc[0])})
    return pd.DataFrame(out)


def summary_markdown(summary: pd.DataFrame, systems: list[str], unit: str = "split",
                     level: float = 0.95) -> str:
    """The summary over the ``unit``s as a Markdown table: mean [interval at ``level``] per cell,
    the paper's in brackets (with more than 6 systems: the average and pooled columns only)."""
    from .table1 import shown_systems

    all_systems, systems = list(systems), shown_systems(systems)
    names = METHOD_NAMES
    labels = {"iterations_saved": "iterations saved", "initial_motion": "initial motion"}
    head = ["method (fidelity): metric",
            *[system_label(s) if s.isdigit() else s.capitalize() for s in systems], f"{unit}s"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (method, fidelity, metric), block in summary.groupby(["method", "fidelity", "metric"],
                                                            sort=False):
        cells = []
        for s in systems:
            row = block[block["system"] == s]
            if row.empty:
                cells.append("")
                continue
            r = row.iloc[0]
            paper = "" if np.isnan(r["paper"]) else f" ({r['paper']:.0f})"
            ci = "" if np.isnan(r["ci_low"]) else f" [{r['ci_low']:.0f}, {r['ci_high']:.0f}]"
            cells.append(f"{r['mean']:.0f}{ci}{paper}")
        fid = (f" ({FIDELITY_NAMES.get(fidelity, fidelity)})"
               if isinstance(fidelity, str) and fidelity else "")
        n = int(block["n_splits"].max())
        lines.append(f"| {names.get(method, method)}{fid}: {labels[metric]} | "
                     + " | ".join(cells) + f" | {n} |")
    paper = ", the paper's value in brackets" if summary["paper"].notna().any() else ""
    lines += ["", f"Percent: mean over {unit}s [Student-t {level_label(level)} interval of the "
              f"mean]{paper}."]
    if len(systems) < len(all_systems):
        lines.append(f"The {len(all_systems) - len(systems)} systems' own columns are in "
                     "table1_summary.csv.")
    return "\n".join(lines) + "\n"
