"""Pooled iterations saved on one split's validation pairs, with paired bootstrap intervals:
every start is resampled with the same draws of the pairs, so a difference of two starts is
paired. The tables of starts under priors (the fleet-data table, the wrong-prior table) use it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .evidence import level_label
from .table1 import iterations, table1


class PairedSavings:
    """Pooled iterations saved on the pairs of ``benchmark`` by each start of ``hot``, with
    ``samples`` bootstrap draws of the pairs (seeded by ``seed``) shared by every start, and
    the table rows that hold them."""

    def __init__(self, benchmark: dict, hot: dict[str, dict], samples: int, seed: int,
                 level: float) -> None:
        self.pairs = sorted(benchmark)
        self.hot, self.level = hot, float(level)
        rng = np.random.default_rng(int(seed))
        self.draws = rng.integers(0, len(self.pairs), size=(int(samples), len(self.pairs)))
        self.it_b = np.array([iterations(benchmark[p]) for p in self.pairs], dtype=float)
        self.motion = table1(benchmark, hot, paper=False).set_index(
            ["method", "metric", "system"])["value"]

    def saving(self, method: str) -> tuple[float, np.ndarray]:
        """The start's pooled saving (percent) and its value in each draw."""
        it_h = np.array([iterations(self.hot[method][p]) for p in self.pairs], dtype=float)
        whole = 100 * (1 - it_h.sum() / self.it_b.sum())
        draws = 100 * (1 - it_h[self.draws].sum(axis=1) / self.it_b[self.draws].sum(axis=1))
        return whole, draws

    def interval(self, key: str, value: float, boot: np.ndarray) -> dict[str, float]:
        """``key``, ``key_low`` and ``key_high``: the value and its percentile interval."""
        return {key: value, f"{key}_low": float(np.percentile(boot, 50 * (1 - self.level))),
                f"{key}_high": float(np.percentile(boot, 50 * (1 + self.level)))}

    def difference(self, key: str, method: str, reference: str) -> dict[str, float]:
        """The paired difference of two starts' savings, with its interval."""
        value, boot = self.saving(method)
        ref_value, ref_boot = self.saving(reference)
        return self.interval(key, value - ref_value, boot - ref_boot)

    def row(self, setting: dict, method: str, label: str, differences: dict[str, str]) -> dict:
        """A start's table row under a setting (name, prior: T_lag, delay_ticks): its saving
        and, per key of ``differences``, its paired difference to that start, each with its
        interval; its initial motion and the runs that never converged."""
        value, boot = self.saving(method)
        row = {"setting": setting["name"], "label": label, "method": method,
               "T_lag": setting["prior"]["T_lag"][0],
               "delay_ticks": setting["prior"]["delay_ticks"], "pairs": len(self.pairs),
               **self.interval("saved", value, boot)}
        for key, reference in differences.items():
            row.update(self.difference(key, method, reference))
        return {**row,
                "initial_motion": float(self.motion[(method, "initial_motion", "pooled")]),
                "not_converged": sum(not self.hot[method][p]["converged"] for p in self.pairs),
                "interval": f"bootstrap over the {len(self.pairs)} validation pairs, "
                            f"{level_label(self.level)}"}


def interval_cell(row: pd.Series, key: str, sign: bool = False) -> str:
    """A table cell: ``key`` with its interval, rounded to whole points."""
    fmt = "+.0f" if sign else ".0f"
    return f"{row[key]:{fmt}} [{row[f'{key}_low']:{fmt}}, {row[f'{key}_high']:{fmt}}]"


def prior_label(row: pd.Series) -> str:
    """A prior as the tables name it: its setting, drive lag and delay."""
    return f"{row['setting']} (lag {1e3 * row['T_lag']:g} ms, delay {int(row['delay_ticks'])})"
