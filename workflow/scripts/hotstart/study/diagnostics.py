"""Why a hot start wins or loses: prediction errors next to first-iteration and ILC outcomes."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .table1 import iterations, motion


def benchmark_predictions(benchmark: dict[tuple[int, int], dict]) -> dict:
    """The benchmark initialization (iteration 1's p and theta_ref) as a predictions document."""
    return {"method": "benchmark", "pairs": [
        {"system": s, "task": t, "p": rec["p"][0], "theta_ref": rec["theta_ref"][0]}
        for (s, t), rec in sorted(benchmark.items())]}


def _relative_spread(p: np.ndarray, others: list[np.ndarray]) -> float:
    """Largest ||p_other - p|| / ||p|| over ``others`` (NaN if there are none)."""
    if not others:
        return float("nan")
    return float(max(np.linalg.norm(o - p) for o in others) / np.linalg.norm(p))


def prediction_rows(predictions: dict, hot: dict[tuple[int, int], dict],
                    benchmark: dict[tuple[int, int], dict],
                    converged_p: dict[tuple[int, int], np.ndarray] | None = None) -> list[dict]:
    """One row per pair of ``hot`` of one method (``predictions`` is its predict document).

    Errors are against the benchmark's last iteration (its converged p and theta_ref). For the
    burner-run method, ``p_change_other_burner`` is the largest relative change of the predicted
    p when another machine's burner run replaces the pair's own, next to ``p_spread_other_systems``,
    how much the converged p of the same task really differs between the machines
    (``converged_p``: the benchmark's last p of every pair).
    """
    rows = []
    for entry in predictions["pairs"]:
        pair = (entry["system"], entry["task"])
        if pair not in hot:  # a document may cover more pairs (the oracle's covers all)
            continue
        bench, run = benchmark[pair], hot[pair]
        p_true = np.asarray(bench["p"][-1])
        theta_true = np.asarray(bench["theta_ref"][-1])
        p_hat = np.asarray(entry["p"])
        p_err = p_hat - p_true
        swapped = [np.asarray(v) for s, v in entry.get("p_with_burner_of", {}).items()
                   if int(s) != pair[0]]
        spread = [np.asarray(p) for (s, t), p in (converged_p or {}).items()
                  if t == pair[1] and s != pair[0]]
        rows.append({
            "method": predictions["method"], "system": pair[0], "task": pair[1],
            "p_error": float(np.linalg.norm(p_err)),
            "p_relative_error": float(np.linalg.norm(p_err) / np.linalg.norm(p_true)),
            "theta_ref_rmse": float(np.sqrt(np.mean((np.asarray(entry["theta_ref"])
                                                     - theta_true) ** 2))),
            "first_max_nu": float(max(run["nu"][0])) if run["n_iterations"] else np.nan,
            "benchmark_first_max_nu": float(max(bench["nu"][0])),
            "iterations": iterations(run), "benchmark_iterations": iterations(bench),
            "converged": bool(run["converged"]),
            "initial_motion": motion(run, bench),
            "benchmark_initial_motion": motion(bench, bench),
            "p_change_other_burner": _relative_spread(p_hat, swapped),
            "p_spread_other_systems": _relative_spread(p_true, spread),
        })
    return rows


def diagnostics_table(rows: list[dict]) -> pd.DataFrame:
    return pd.DataFrame(rows).sort_values(["method", "system", "task"], kind="stable")
