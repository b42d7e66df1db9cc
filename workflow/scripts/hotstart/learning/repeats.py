"""Repeated burner runs: a machine's burner run played k times, averaged, and the error of that
average estimated from the runs themselves, not assumed.

Repeat r of machine s's burner run is trial ``[seed, system, 0, r]`` (task 0, as the burner run,
which is repeat 0): apart from every ILC trial, whose task is at least 1. A machine that does not
vary from trial to trial repeats its burner run exactly.

The average of k runs carries two errors: the encoder's rounding, common to every run of the
same motion (it does not average out), and the trial-to-trial variation, which does. Its standard
deviation is therefore ``sqrt(rounding**2 + s**2 / k)``, ``s**2`` the runs' spread about their
mean pooled over the samples (``k - 1`` degrees of freedom per sample). One run has no spread to
estimate: its error is the rounding alone, as ``identify`` assumes for a single burner run.
"""

from __future__ import annotations

import numpy as np


def repeat_seed(seed: int, system: int, repeat: int) -> list[int]:
    """The trial seed of repeat ``repeat`` of machine ``system``'s burner run (0: the burner
    run itself)."""
    return [int(seed), int(system), 0, int(repeat)]


def averaged(runs: np.ndarray, rounding_std: float) -> tuple[np.ndarray, float, float]:
    """The mean of ``runs`` (k x N x_slider), the standard deviation of its error, and the
    runs' spread (pooled standard deviation about their mean; 0 for one run)."""
    runs = np.atleast_2d(np.asarray(runs, dtype=float))
    k, n = runs.shape
    if k == 0 or n == 0:
        raise ValueError("averaged: no burner run to average")
    if not np.all(np.isfinite(runs)):
        raise ValueError("averaged: a burner run has NaN or infinite samples")
    mean = runs.mean(axis=0)
    if k == 1:
        return mean, float(rounding_std), 0.0
    spread = float(np.sqrt(np.sum((runs - mean) ** 2) / (n * (k - 1))))
    return mean, float(np.sqrt(rounding_std**2 + spread**2 / k)), spread
