"""Why a hot start wins or loses: prediction errors next to first-iteration and ILC outcomes."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .runfile import initial_motion
from .table1 import iterations


def prediction_rows(predictions: dict, hot: dict[tuple[int, int], dict],
                    benchmark: dict[tuple[int, int], dict]) -> list[dict]:
    """One row per validation pair of one method (``predictions`` is its predict document).

    Errors are against the benchmark's last iteration (its converged p and theta_ref).
    """
    rows = []
    for entry in predictions["pairs"]:
        pair = (entry["system"], entry["task"])
        bench, run = benchmark[pair], hot[pair]
        p_true = np.asarray(bench["p"][-1])
        theta_true = np.asarray(bench["theta_ref"][-1])
        p_err = np.asarray(entry["p"]) - p_true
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
            "initial_motion": initial_motion(run),
            "benchmark_initial_motion": initial_motion(bench),
        })
    return rows


def diagnostics_table(rows: list[dict]) -> pd.DataFrame:
    return pd.DataFrame(rows).sort_values(["method", "system", "task"], kind="stable")
