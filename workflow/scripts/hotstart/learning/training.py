"""Training data of the hot-start models: the benchmark's converged p and theta_ref per pair."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.keys import P_COLUMNS, theta_ref_key


def converged_targets(table: pd.DataFrame, refs, pairs: list[tuple[int, int]],
                      require_converged: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Last-iteration p (n x 4) and theta_ref (n x N) of ``pairs`` from the benchmark dataset.

    Raises ValueError naming a pair whose benchmark run failed or did not converge (its last
    iteration is no good control parameter to learn from), unless ``require_converged`` is off.
    """
    rows = table.set_index(["system", "task"])
    p, theta = [], []
    for system, task in pairs:
        row = rows.loc[(system, task)]
        if require_converged and not bool(row["converged"]):
            raise ValueError(f"training pair system {system} task {task:02d}: its benchmark run "
                             "did not converge")
        p.append(row[P_COLUMNS].to_numpy(dtype=float))
        theta.append(np.asarray(refs[theta_ref_key(system, task)], dtype=float))
    return np.array(p), np.array(theta)
