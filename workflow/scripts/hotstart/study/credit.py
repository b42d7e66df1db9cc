"""Who earns the saved iterations? The credit evidence around Table I.

- ``pid_share``: how much of the first iteration's commanded torque the PID adds,
  sum((tau - tau_ff)^2) / sum(tau^2), a direct measure of whether a start's p and theta_ref
  belong together (the PID fights a feedforward whose reference it does not fit).
- ``rank_correlations``: Spearman's rank correlation, over the pairs of a method, between the
  iterations a run needs and each property of its start, with a seeded bootstrap interval.
- ``rule_table``: Table I recomputed from stored runs with other tolerances of the rule.
- ``paired_differences``: a method minus another, per split (or fleet), with a Student-t
  interval of the mean difference.
- ``transient``: how a run's iterations approach convergence (max nu per iteration, whether the
  cost alternates, how far it swings), to say where a start's extra iterations go.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..control.ilc import iterations_to_converge
from .evidence import level_label, t_interval
from .table1 import table1

SCOPES = ("pooled", "average")


def pid_share(record: dict) -> float:
    """The PID's share of the first iteration's commanded torque (NaN without an iteration)."""
    if not record["n_iterations"]:
        return float("nan")
    tau = np.asarray(record["tau"][0], dtype=float)
    tau_ff = np.asarray(record["tau_ff"][0], dtype=float)
    return float(np.sum((tau - tau_ff) ** 2) / np.sum(tau**2))


def _ranks(x: np.ndarray) -> np.ndarray:
    """Average ranks (ties share the mean of their ranks)."""
    order = np.argsort(x, kind="stable")
    ranks = np.empty(len(x))
    ranks[order] = np.arange(len(x), dtype=float)
    for value in np.unique(x):
        tie = x == value
        if tie.sum() > 1:
            ranks[tie] = ranks[tie].mean()
    return ranks


def spearman(x, y) -> float:
    """Spearman's rank correlation of x and y (NaN when either is constant)."""
    rx, ry = _ranks(np.asarray(x, dtype=float)), _ranks(np.asarray(y, dtype=float))
    if rx.std() == 0 or ry.std() == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


def rank_correlations(rows: pd.DataFrame, target: str, columns: list[str], samples: int,
                      seed: int, level: float) -> pd.DataFrame:
    """Per method and column: Spearman's rho of ``target`` with the column over the method's
    rows, and a percentile bootstrap interval (pairs resampled with replacement, ``samples``
    times, from the stream SeedSequence([seed, method index]))."""
    out = []
    for m_index, (method, block) in enumerate(rows.groupby("method", sort=False)):
        y = block[target].to_numpy(dtype=float)
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), m_index]))
        draws = rng.integers(0, len(block), size=(int(samples), len(block)))
        for column in columns:
            x = block[column].to_numpy(dtype=float)
            ok = np.isfinite(x) & np.isfinite(y)
            rho = spearman(x[ok], y[ok]) if ok.sum() > 2 else float("nan")
            boot = np.array([spearman(x[d][ok[d]], y[d][ok[d]]) for d in draws])
            boot = boot[np.isfinite(boot)]
            lo, hi = (np.quantile(boot, [(1 - level) / 2, (1 + level) / 2]) if boot.size
                      else (np.nan, np.nan))
            out.append({"method": method, "with": column, "rho": rho, "ci_low": float(lo),
                        "ci_high": float(hi), "n_pairs": int(ok.sum()),
                        "interval": f"bootstrap, {level:.0%}, {int(samples)} resamples"})
    return pd.DataFrame(out)


def with_rule(record: dict, cost_tolerance: float, nu_tolerance: float) -> dict:
    """A run record whose verdict is recomputed with other tolerances of the convergence rule
    (a failed or short run keeps no verdict)."""
    full = not record["failed"] and record["n_iterations"] >= record["budget"]
    it = (iterations_to_converge(record["J"], [np.asarray(n) for n in record["nu"]],
                                 cost_tolerance, nu_tolerance) if full else None)
    return {**record, "iterations_to_converge": it, "converged": it is not None}


def rule_table(benchmark: dict, hot: dict[str, dict], nu_tolerances: list[float],
               cost_tolerances: list[float]) -> pd.DataFrame:
    """Table I (average and pooled) of ``hot`` against ``benchmark`` for every pair of
    tolerances: both the benchmark's and the methods' verdicts recomputed from the stored runs."""
    out = []
    for nu_tol in nu_tolerances:
        for cost_tol in cost_tolerances:
            bench = {p: with_rule(r, cost_tol, nu_tol) for p, r in benchmark.items()}
            runs = {m: {p: with_rule(r, cost_tol, nu_tol) for p, r in rs.items()}
                    for m, rs in hot.items()}
            t = table1(bench, runs, paper=False)
            t = t[t["system"].isin(SCOPES)].drop(columns=["paper"])
            t.insert(0, "cost_tolerance", float(cost_tol))
            t.insert(0, "nu_tolerance", float(nu_tol))
            t["benchmark_not_converged"] = sum(not r["converged"] for r in bench.values())
            out.append(t)
    return pd.concat(out, ignore_index=True)


def paired_differences(rows: pd.DataFrame, unit: str, pairs: list[tuple[str, str]],
                       level: float) -> pd.DataFrame:
    """Mean of (a - b) over the units (splits or fleets) in ``rows``, per metric and system,
    with a Student-t interval: ``rows`` has columns unit, method, metric, system, value, and
    ``pairs`` lists the (a, b) method labels to difference."""
    out = []
    keyed = rows.set_index([unit, "method", "metric", "system"])["value"]
    for a, b in pairs:
        for (metric, system), _ in rows.groupby(["metric", "system"], sort=False):
            diffs = []
            for u in rows[unit].unique():
                ka, kb = (u, a, metric, system), (u, b, metric, system)
                if ka in keyed.index and kb in keyed.index:
                    diffs.append(float(keyed[ka]) - float(keyed[kb]))
            mean, sd, lo, hi = t_interval(diffs, level)
            out.append({"a": a, "b": b, "metric": metric, "system": system, "mean": mean,
                        "std": sd, "ci_low": lo, "ci_high": hi, "n": len(diffs),
                        "over": unit, "interval": f"t, {level_label(level)}"})
    return pd.DataFrame(out)


def consistency_rows(method: str, predictions: dict, hot: dict, benchmark: dict,
                     converged_p: dict) -> pd.DataFrame:
    """One row per run of a method: its first iteration's PID share beside the properties of its
    start (error of p, RMSE of theta_ref, first-iteration max nu, initial motion) and the
    iterations it needs (``diagnostics.prediction_rows``)."""
    from .diagnostics import prediction_rows

    rows = pd.DataFrame(prediction_rows(predictions, hot, benchmark, converged_p))
    rows["method"] = method
    rows["pid_share"] = [pid_share(hot[(s, t)]) for s, t in zip(rows["system"], rows["task"],
                                                               strict=True)]
    return rows


def transient(record: dict, nu_tolerance: float, first: int = 4) -> dict:
    """How one run approaches convergence.

    ``max_nu_<i>`` and ``meets_nu_<i>`` (every nu entry below ``nu_tolerance``) for iterations
    1..``first``; ``cost_alternates``: the cost change J_(i+1) - J_i flips sign at every
    iteration i = 2..7 (an iterate that swings back and forth; NaN with fewer than 8
    iterations); ``cost_swing``: the mean |J_(i+1) - J_i| / |J_final| over i = 2..5 (NaN with
    fewer than 6 iterations).
    """
    nu = [np.asarray(v, dtype=float) for v in record["nu"]]
    J = np.asarray(record["J"], dtype=float)
    out = {}
    for i in range(1, first + 1):
        m = float(nu[i - 1].max()) if i <= len(nu) else float("nan")
        out[f"max_nu_{i}"] = m
        out[f"meets_nu_{i}"] = bool(m < nu_tolerance) if np.isfinite(m) else float("nan")
    d = np.diff(J)  # d[k] = J_(k+2) - J_(k+1): d[1] is J_3 - J_2
    out["cost_alternates"] = (bool(np.all(np.sign(d[1:6]) * np.sign(d[2:7]) < 0))
                              if len(J) >= 8 else float("nan"))
    out["cost_swing"] = (float(np.mean(np.abs(d[1:5])) / abs(J[-1])) if len(J) >= 6
                         else float("nan"))
    return out


def transient_summary(rows: pd.DataFrame, first: int = 4) -> pd.DataFrame:
    """Per method (rows of ``transient`` with method and iterations): runs, mean iterations,
    median max nu and share of runs meeting the nu test per iteration, runs whose cost
    alternates, median cost swing."""
    out = []
    for method, block in rows.groupby("method", sort=False):
        row = {"method": method, "runs": len(block),
               "iterations": float(block["iterations"].mean())}
        for i in range(1, first + 1):
            row[f"median_max_nu_{i}"] = float(block[f"max_nu_{i}"].median())
        for i in range(1, first + 1):
            row[f"share_meets_nu_{i}"] = float(block[f"meets_nu_{i}"].astype(float).mean())
        alternates = block["cost_alternates"].dropna()
        row["cost_alternates"] = int(alternates.astype(bool).sum())
        row["cost_alternates_of"] = len(alternates)
        row["median_cost_swing"] = float(block["cost_swing"].median())
        out.append(row)
    return pd.DataFrame(out)


def table_markdown(table: pd.DataFrame, columns: dict[str, str], note: str = "") -> str:
    """A Markdown table of ``columns`` (key -> header) of ``table``; floats with 3 significant
    digits, and a note below."""
    head = list(columns.values())
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, row in table.iterrows():
        cells = []
        for key in columns:
            v = row[key]
            cells.append(f"{v:.3g}" if isinstance(v, float) and np.isfinite(v)
                         else ("" if isinstance(v, float) else str(v)))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + ("\n\n" + note if note else "") + "\n"


def interval_cell(mean: float, lo: float, hi: float) -> str:
    """'mean [lo, hi]' in whole percent (the interval left out when it is undefined)."""
    if not np.isfinite(mean):
        return ""
    return f"{mean:.0f}" + (f" [{lo:.0f}, {hi:.0f}]" if np.isfinite(lo) else "")


def over_units(rows: pd.DataFrame, unit: str, level: float) -> pd.DataFrame:
    """Mean, standard deviation and Student-t interval over the units (fleets, splits) per
    method, fidelity, metric and system of tidy Table I rows."""
    out = []
    keys = ["method", "fidelity", "metric", "system"]
    for key, block in rows.groupby(keys, sort=False):
        mean, sd, lo, hi = t_interval(block["value"], level)
        out.append({**dict(zip(keys, key, strict=True)), "mean": mean, "std": sd,
                    "ci_low": lo, "ci_high": hi, f"n_{unit}s": int(block["value"].notna().sum()),
                    "n_not_converged": int(block["n_not_converged"].sum()),
                    "interval": f"t, {level_label(level)}, over {unit}s"})
    return pd.DataFrame(out)
