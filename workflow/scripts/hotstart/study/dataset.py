"""The benchmark dataset (Sec. IV-A): one row per machine-task pair, and the theta_ref signals."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.keys import theta_ref_key
from .runfile import initial_motion

COLUMNS = ("system", "task", "x_min", "k_left", "k_right", "p1", "p2", "p3", "p4",
           "iterations_to_converge", "converged", "failed", "n_iterations", "initial_motion",
           "first_max_nu", "final_J")


def dataset_row(rec: dict) -> dict:
    """The dataset row of one run record; NaN where a failed run has no iteration."""
    has = rec["n_iterations"] > 0
    p = rec["p"][-1] if has else [np.nan] * 4
    return {
        "system": rec["system"], "task": rec["task"], "x_min": rec["x_min"],
        "k_left": rec["k_left"], "k_right": rec["k_right"],
        "p1": p[0], "p2": p[1], "p3": p[2], "p4": p[3],
        "iterations_to_converge": rec["iterations_to_converge"],
        "converged": rec["converged"], "failed": rec["failed"],
        "n_iterations": rec["n_iterations"], "initial_motion": initial_motion(rec),
        "first_max_nu": max(rec["nu"][0]) if has else np.nan,
        "final_J": rec["J"][-1] if has else np.nan,
    }


def build_dataset(records: list[dict]) -> tuple[pd.DataFrame, dict[str, np.ndarray]]:
    """The dataset table (sorted by system, task) and the last theta_ref of every run."""
    rows = sorted((dataset_row(r) for r in records), key=lambda r: (r["system"], r["task"]))
    table = pd.DataFrame(rows, columns=list(COLUMNS))
    table["iterations_to_converge"] = table["iterations_to_converge"].astype("Int64")
    refs = {theta_ref_key(r["system"], r["task"]): np.asarray(r["theta_ref"][-1])
            for r in records if r["n_iterations"] > 0}
    return table, dict(sorted(refs.items()))
