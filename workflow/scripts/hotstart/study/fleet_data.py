"""The fleet's data, given a fair chance: what the real training pairs add to the consistent
network under the default prior and under priors the engineer got wrong, beside the starts that
use no fleet data (identified, drive_model) under the same prior.

One table on one split: per prior and start, the pooled iterations saved over the validation
pairs, with paired bootstrap intervals over those pairs for the difference to the same prior's
network of the simulated set alone (what the fleet's pairs add) and to the same start under the
default prior (what the wrong prior costs it).
"""

from __future__ import annotations

import pandas as pd

from .paired import PairedSavings, interval_cell, prior_label


def _starts(setting: dict, weights: list[float], epochs: int | None) -> list[tuple[str, str]]:
    """(method, label) of a setting's starts in table order: the network at each weight, then
    fine-tuned, identified, drive_model."""
    *weighted, tuned = setting["network"]
    rows = [(m, f"network, real weight {w:g}") for m, w in zip(weighted, weights, strict=True)]
    epochs_note = f" ({epochs} epochs)" if epochs is not None else ""
    return [*rows, (tuned, f"network, fine-tuned{epochs_note}"),
            (setting["identified"], "identified"), (setting["drive"], "drive_model")]


def fleet_data_table(benchmark: dict, hot: dict[str, dict], settings: list[dict],
                     weights: list[float], epochs: dict[str, int], samples: int, seed: int,
                     level: float) -> pd.DataFrame:
    """One row per setting (prior) and start: pooled iterations saved on the pairs of
    ``benchmark``, its paired differences to the setting's network of the simulated set alone
    and to the same start under the first setting (the default prior), each with a bootstrap
    interval over the pairs (``samples`` draws seeded by ``seed``, at ``level``); the initial
    motion and the runs that never converged. ``settings``: name, network (the methods at each
    of ``weights``, then the fine-tuned one), identified, drive, sim_only, prior; ``epochs``: the
    fine-tuned network's epochs by setting name."""
    paired = PairedSavings(benchmark, hot, samples, seed, level)
    default = _starts(settings[0], weights, epochs.get(settings[0]["name"]))
    rows = []
    for s in settings:
        for (method, label), (ref, _) in zip(_starts(s, weights, epochs.get(s["name"])), default,
                                             strict=True):
            rows.append(paired.row(s, method, label, {"minus_sim_only": s["sim_only"],
                                                      "minus_default_prior": ref}))
    return pd.DataFrame(rows)


def fleet_data_markdown(table: pd.DataFrame) -> str:
    """The fleet-data table as Markdown, a block of rows per prior."""
    head = ["prior", "start", "iterations saved", "minus the simulated set alone",
            "minus the same start at the default prior", "initial motion", "not converged"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        same = r["setting"] == table["setting"].iloc[0]
        lines.append(f"| {prior_label(r)} | {r['label']} | {interval_cell(r, 'saved')} | "
                     f"{interval_cell(r, 'minus_sim_only', True)} | "
                     f"{'' if same else interval_cell(r, 'minus_default_prior', True)} | "
                     f"{r['initial_motion']:.0f} | {int(r['not_converged'])} |")
    r0 = table.iloc[0]
    note = (f"Percent (pooled) on the default split's {int(r0['pairs'])} validation pairs. "
            "'minus the simulated set alone': the start's saving minus that of the same prior's "
            "network trained without any real pair (what the fleet's pairs add); 'minus the "
            "same start at the default prior': what the wrong prior costs it. Intervals: "
            f"{r0['interval']}, paired (each draw resamples the pairs of both starts alike); "
            "they cover which pairs are validation pairs, not the machines, the split, the "
            "network seed or the simulator seed.")
    return "\n".join(lines) + "\n\n" + note + "\n"


def fraction_curve(rows: pd.DataFrame, network: str, sim_only: str, level: float
                   ) -> pd.DataFrame:
    """The consistent network's saving against the training tasks per training system, beside
    the network of the simulated set alone, with their paired difference (what the real pairs
    add), each a Student-t interval over the splits at each number of tasks. ``rows``: tidy
    Table I rows of the studies (columns tasks_per_system, split, method labelled as
    ``network`` and ``sim_only``, metric, system, value)."""
    from .reading import gap_table

    parts = []
    for k, block in rows.groupby("tasks_per_system", sort=True):
        table = gap_table(block, "split", [network, sim_only], sim_only, network, level)
        parts.append(table.assign(tasks_per_system=int(k),
                                  n_pairs=int(block["n_pairs"][block["system"] == "pooled"]
                                              .iloc[0])))
    return pd.concat(parts, ignore_index=True)


def fraction_markdown(curve: pd.DataFrame, network: str, sim_only: str, scope: str,
                      total_pairs: int, covers: str) -> str:
    """The curve's iterations saved on one scope as Markdown, a row per number of tasks."""
    from .credit import interval_cell
    from .evidence import system_label

    block = curve[(curve["metric"] == "iterations_saved") & (curve["system"] == scope)]
    head = ["training tasks per system", "validation pairs", network, sim_only,
            f"{network} - {sim_only}", "splits"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k, b in block.groupby("tasks_per_system", sort=True):
        def cell(kind: str, method: str, b=b) -> str:
            r = b[(b["kind"] == kind) & (b["method"] == method)]
            return interval_cell(*r[["mean", "ci_low", "ci_high"]].iloc[0]) if len(r) else ""

        n = int(b["n_pairs"].iloc[0])
        lines.append(f"| {k} ({100 * (1 - n / total_pairs):.0f}% of the pairs) | {n} | "
                     f"{cell('saving', network)} | {cell('saving', sim_only)} | "
                     f"{cell('minus reference', network)} | "
                     f"{int(b[b['kind'] == 'saving']['n'].max())} |")
    level = curve["interval"].iloc[0].split(", ")[1]
    return ("\n".join(lines) + f"\n\nIterations saved, percent, {system_label(scope)}: mean "
            f"over splits [Student-t {level} interval of the mean]; the difference is paired by "
            f"split, in percentage points. {covers}\n")
