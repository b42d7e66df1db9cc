"""Starts under priors the engineer got wrong, on one split: the pooled iterations each start
saves, with paired bootstrap intervals over the validation pairs, its difference to the fit
(``identified``) under the same prior and to the same start under the default prior."""

from __future__ import annotations

import pandas as pd

from .paired import PairedSavings, interval_cell, prior_label


def wrong_prior_table(benchmark: dict, hot: dict[str, dict], settings: list[dict],
                      samples: int, seed: int, level: float) -> pd.DataFrame:
    """One row per setting (prior) and start: the pooled saving on the pairs of ``benchmark``,
    its paired differences to the setting's ``identified`` and to the same start of the first
    setting (the default prior), each with a bootstrap interval over the pairs; the initial
    motion and the runs that never converged. ``settings``: name, prior (T_lag, delay_ticks),
    identified (a method), starts ([method, label], the same labels in every setting)."""
    paired = PairedSavings(benchmark, hot, samples, seed, level)
    default = {label: method for method, label in settings[0]["starts"]}
    rows = [{**paired.row(s, method, label, {"minus_identified": s["identified"],
                                             "minus_default_prior": default[label]}),
             "identified": s["identified"]}
            for s in settings for method, label in s["starts"]]
    return pd.DataFrame(rows)


def wrong_prior_markdown(table: pd.DataFrame) -> str:
    """The table as Markdown, a block of rows per prior."""
    head = ["prior", "start", "iterations saved", "minus identified (same prior)",
            "minus the same start at the default prior", "initial motion", "not converged"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    first = table["setting"].iloc[0]
    for _, r in table.iterrows():
        own, default = r["method"] == r["identified"], r["setting"] == first
        lines.append(f"| {prior_label(r)} | {r['label']} | {interval_cell(r, 'saved')} | "
                     f"{'' if own else interval_cell(r, 'minus_identified', True)} | "
                     f"{'' if default else interval_cell(r, 'minus_default_prior', True)} | "
                     f"{r['initial_motion']:.0f} | {int(r['not_converged'])} |")
    r0 = table.iloc[0]
    note = (f"Percent (pooled) on the default split's {int(r0['pairs'])} validation pairs; each "
            "prior's networks learned on the simulated sets drawn from that prior, its fit "
            "searched about it. 'minus identified': the start's saving minus the fit's under "
            "the same prior; 'minus the same start at the default prior': what the wrong prior "
            f"costs it. Intervals: {r0['interval']}, paired (each draw resamples the pairs of "
            "both starts alike); they cover which pairs are validation pairs, not the machines, "
            "the split, the network seed or the simulator seed.")
    return "\n".join(lines) + "\n\n" + note + "\n"
