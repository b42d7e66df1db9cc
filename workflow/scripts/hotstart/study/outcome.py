"""What a start's ILC runs reach against the benchmark's: trials to converge, the first and last
J, the last constraint violation (the twin table, ``twin_table``; the machines the simulator
cannot be, ``unmodelled_table``)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .table1 import iterations, load_study_runs


def outcome_rows(scope: str, benchmark: dict, hot: dict[str, dict]) -> pd.DataFrame:
    """Per start and pair of a scope: trials to converge and what the run reaches, against the
    pair's benchmark run: its first and last J relative to the benchmark's last J (percent),
    its last max nu beside the benchmark's. ``benchmark`` and each ``hot[method]`` map
    (system, task) to run records (``table1.load_study_runs``)."""
    rows = []
    for method, runs in hot.items():
        for pair in sorted(runs):
            r, b = runs[pair], benchmark[pair]
            j_bench = b["J"][-1] if b["n_iterations"] else np.nan
            rows.append({
                "scope": scope, "method": method, "system": int(pair[0]), "task": int(pair[1]),
                "iterations": iterations(r), "benchmark_iterations": iterations(b),
                "converged": bool(r["converged"]), "failed": bool(r["failed"]),
                "first_J_change": (100 * (r["J"][0] / j_bench - 1) if r["n_iterations"]
                                   else np.nan),
                "last_J_change": (100 * (r["J"][-1] / j_bench - 1)
                                  if r["n_iterations"] == r["budget"] else np.nan),
                "last_nu": float(np.max(r["nu"][-1])) if r["n_iterations"] else np.nan,
                "benchmark_last_nu": float(np.max(b["nu"][-1])) if b["n_iterations"] else np.nan,
            })
    return pd.DataFrame(rows)


def scope_rows(scopes: list[dict], runs: dict) -> pd.DataFrame:
    """``outcome_rows`` of every scope and study: ``scopes`` as the rules' params (each with
    ``scope``, ``methods`` and ``studies``, a list of validation pairs per study), ``runs`` the
    rule's inputs by key ``{i}_{j}_benchmark`` and ``{i}_{j}_hotstart`` (scope i, study j)."""
    parts = []
    for i, scope in enumerate(scopes):
        for j, pairs in enumerate(scope["studies"]):
            pairs = [(int(s), int(t)) for s, t in pairs]
            benchmark, hot = load_study_runs(pairs, runs[f"{i}_{j}_benchmark"],
                                             runs[f"{i}_{j}_hotstart"], scope["methods"])
            parts.append(outcome_rows(scope["scope"], benchmark, hot).assign(study=j))
    return pd.concat(parts, ignore_index=True)


def pooled_saved(g: pd.DataFrame) -> float:
    """Iterations saved against the benchmark, pooled over the rows' pairs (percent)."""
    return float(100 * (1 - g["iterations"].sum() / g["benchmark_iterations"].sum()))


def outcome_summary(rows: pd.DataFrame, level: float = 0.95) -> pd.DataFrame:
    """Per scope and start: iterations saved (pooled over the rows' pairs, as Table I's; and,
    where the scope has several studies, each study's pooled saving averaged over them with a
    Student-t interval at ``level``), the runs converged at the first trial and never, the
    first J's change against the benchmark's last (median, percent), the last J's (median, least
    and most) and the largest last nu beside the benchmark's. ``rows``: ``outcome_rows`` with a
    ``study`` column."""
    from .evidence import t_interval

    out = []
    for (scope, method), g in rows.groupby(["scope", "method"], sort=False):
        per_study = [pooled_saved(s) for _, s in g.groupby("study", sort=True)]
        mean, _, lo, hi = t_interval(per_study, level)
        out.append({
            "scope": scope, "method": method, "pairs": len(g),
            "iterations_saved": pooled_saved(g),
            "studies": len(per_study), "saved_mean": mean, "saved_low": lo, "saved_high": hi,
            "first_trial": int((g["iterations"] == 1).sum()),
            "not_converged": int((~g["converged"]).sum()),
            "failed": int(g["failed"].sum()),
            "first_J_change_median": float(g["first_J_change"].median()),
            "last_J_change_median": float(g["last_J_change"].median()),
            "last_J_change_min": float(g["last_J_change"].min()),
            "last_J_change_max": float(g["last_J_change"].max()),
            "last_nu_max": float(g["last_nu"].max()),
            "benchmark_last_nu_max": float(g["benchmark_last_nu"].max()),
        })
    return pd.DataFrame(out)


def outcome_markdown(summary: pd.DataFrame, scopes: dict[str, str]) -> str:
    """The outcome table as Markdown, one block per scope (``scopes``: name to its caption)."""
    head = ("| start | pairs | iterations saved | mean over studies [t interval] | converged at "
            "trial 1 | never converged | first J, median | last J, median [least, most] | "
            "largest last nu (benchmark's) |")
    parts = []
    for scope, caption in scopes.items():
        lines = [f"**{caption}**", "", head, "|---|---|---|---|---|---|---|---|---|"]
        for _, r in summary[summary["scope"] == scope].iterrows():
            over = (f"{r['saved_mean']:.1f}% [{r['saved_low']:.1f}, {r['saved_high']:.1f}] over "
                    f"{int(r['studies'])}" if r["studies"] > 1 else "")
            lines.append(
                f"| {r['method']} | {int(r['pairs'])} | {r['iterations_saved']:.1f}% | {over} | "
                f"{int(r['first_trial'])} | {int(r['not_converged'])} | "
                f"{r['first_J_change_median']:+.2f}% | {r['last_J_change_median']:+.2f}% "
                f"[{r['last_J_change_min']:+.2f}%, {r['last_J_change_max']:+.2f}%] | "
                f"{r['last_nu_max']:.4f} ({r['benchmark_last_nu_max']:.4f}) |")
        parts.append("\n".join(lines))
    return ("\n\n".join(parts) + "\n\nIterations saved pooled over the scope's pairs (Table I's "
            "pooled value; pairs: the validation pairs of each of the scope's studies, summed), "
            "and each study's pooled saving averaged over the studies, with a Student-t interval "
            "of the mean (over splits only the validation pairs vary: these starts need no "
            "split; over fleets the machines and their split vary, and at a setting with "
            "trial-to-trial variation each fleet's own realization of the trial noise, seeded "
            "from the fleet). "
            "First and last J: the run's first and last iteration against the "
            "last iteration of the pair's benchmark run (its converged cost), percent (positive: "
            "a higher cost). Largest last nu: the largest constraint violation of any pair's "
            "last iteration.\n")
