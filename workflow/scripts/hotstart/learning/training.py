"""Training data of the hot-start models: the benchmark's converged p and theta_ref per pair.

A training pair whose benchmark run failed or never converged within the ILC's budget has no
tuned parameters to learn from: every method that learns from the training pairs leaves it out
alike (:func:`usable_training_pairs`) and records it, rather than learn from a last iterate
that the ILC's own rule did not accept.
"""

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


def usable_training_pairs(converged: dict[tuple[int, int], bool], pairs: list[tuple[int, int]]
                          ) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """(kept, dropped): the training ``pairs`` whose benchmark converged, in order, and the others.

    ``converged`` maps each (system, task) to whether its benchmark run converged. Raises
    ValueError when no training pair is left to learn from.
    """
    missing = [pair for pair in pairs if pair not in converged]
    if missing:
        s, t = missing[0]
        raise ValueError(f"training pair system {s} task {t:02d}: no benchmark run")
    kept = [pair for pair in pairs if converged[pair]]
    dropped = [pair for pair in pairs if not converged[pair]]
    if pairs and not kept:
        raise ValueError(f"none of the {len(pairs)} training pairs' benchmark runs converged: "
                         "there is nothing to learn from")
    return kept, dropped


def converged_flags(table: pd.DataFrame) -> dict[tuple[int, int], bool]:
    """Whether each (system, task) of the benchmark dataset converged."""
    return {(int(s), int(t)): bool(c)
            for s, t, c in zip(table["system"], table["task"], table["converged"], strict=True)}


def pair_records(pairs: list[tuple[int, int]]) -> list[dict]:
    """``pairs`` as json records (system, task)."""
    return [{"system": int(s), "task": int(t)} for s, t in pairs]
