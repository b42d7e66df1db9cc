"""Half the way to the true model: how well a start reads a machine from its burner run.

- The identification table: each fitted parameter of ``identified`` against the machine's truth,
  on the study's and the fleets' machines (truth from the config) and on held-out virtual
  machines (truth by construction), in prior standard deviations beside the prior mean's own
  error, with the fit's posterior standard deviation over the prior's (near 1: the burner run
  does not determine the parameter).
- The gap table: Table I of the starts that read the machine, over splits or fleets, with the
  paired differences to ``true_model`` (reading it perfectly) and to the consistent network.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .credit import interval_cell, over_units, paired_differences
from .evidence import level_label, system_label

DETERMINED = 0.5  # posterior over prior standard deviation below which the run determines it


def identification_rows(fits: list[dict], truths: list[dict], group: str,
                        sources: list[str]) -> pd.DataFrame:
    """One row per machine and parameter (and its delay): fitted, true, prior mean, the errors
    of both in prior standard deviations, and the posterior over the prior standard deviation.
    ``fits``: the fit documents (``Identified.to_dict``); ``truths``: by parameter name and
    ``delay_ticks``; ``group``: 'machines' or 'virtual'; ``sources``: each machine's name."""
    rows = []
    for fit, true, source in zip(fits, truths, sources, strict=True):
        for name, value in fit["parameters"].items():
            mean, std = fit["prior_mean"][name], fit["prior_std"][name]
            rows.append({"group": group, "machine": source, "parameter": name,
                         "fitted": value, "truth": true[name], "prior_mean": mean,
                         "prior_std": std, "fit_error": (value - true[name]) / std,
                         "prior_error": (mean - true[name]) / std,
                         "posterior_ratio": fit["posterior_std"][name] / std})
        rows.append({"group": group, "machine": source, "parameter": "delay_ticks",
                     "fitted": float(fit["delay_ticks"]), "truth": float(true["delay_ticks"]),
                     "prior_mean": np.nan, "prior_std": np.nan, "fit_error": np.nan,
                     "prior_error": np.nan, "posterior_ratio": np.nan})
    return pd.DataFrame(rows)


def identification_summary(rows: pd.DataFrame) -> pd.DataFrame:
    """Per group and parameter: the rms error of the fit and of the prior mean (prior
    standard deviations), the share of the prior's error the fit removes, the mean posterior
    ratio and whether the run determines the parameter; for the delay, the share found."""
    out = []
    for (group, name), block in rows.groupby(["group", "parameter"], sort=False):
        if name == "delay_ticks":
            found = float((block["fitted"] == block["truth"]).mean())
            out.append({"group": group, "parameter": name, "machines": len(block),
                        "fit_rms": np.nan, "prior_rms": np.nan, "removed": np.nan,
                        "posterior_ratio": np.nan, "determined": found == 1.0,
                        "delay_found": found})
            continue
        fit_rms = float(np.sqrt(np.mean(block["fit_error"] ** 2)))
        prior_rms = float(np.sqrt(np.mean(block["prior_error"] ** 2)))
        ratio = float(block["posterior_ratio"].mean())
        out.append({"group": group, "parameter": name, "machines": len(block),
                    "fit_rms": fit_rms, "prior_rms": prior_rms,
                    "removed": 1 - fit_rms / prior_rms if prior_rms > 0 else np.nan,
                    "posterior_ratio": ratio, "determined": bool(ratio < DETERMINED),
                    "delay_found": np.nan})
    return pd.DataFrame(out)


def identification_markdown(summary: pd.DataFrame) -> str:
    """The summary as a Markdown table, a row per parameter, a column block per group."""
    groups = list(summary["group"].unique())
    head = ["parameter", *[f"{g}: {c}" for g in groups
                           for c in ("fit rms", "prior rms", "posterior/prior")], "determined"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, block in summary.groupby("parameter", sort=False):
        cells = []
        for g in groups:
            r = block[block["group"] == g]
            if r.empty:
                cells += ["", "", ""]
            elif name == "delay_ticks":
                found = round(r["delay_found"].iloc[0] * r["machines"].iloc[0])
                cells += [f"found on {found} of {r['machines'].iloc[0]}", "", ""]
            else:
                r = r.iloc[0]
                cells += [f"{r['fit_rms']:.2f}", f"{r['prior_rms']:.2f}",
                          f"{r['posterior_ratio']:.2f}"]
        det = "yes" if block["determined"].all() else "no"
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {det} |")
    n = {g: int(summary[summary["group"] == g]["machines"].max()) for g in groups}
    return ("\n".join(lines) + "\n\n"
            + "Errors in prior standard deviations, rms over the machines ("
            + ", ".join(f"{g}: {k}" for g, k in n.items()) + "): of the fitted value and of the "
            "prior mean, both against the truth. posterior/prior: the fit's posterior standard "
            "deviation (Gauss-Newton curvature at the fit) over the prior's, mean over the "
            f"machines; determined: below {DETERMINED} in every group (the delay: found on every "
            "machine of both).\n")


def gap_table(rows: pd.DataFrame, unit: str, methods: list[str], reference: str,
              network: str, level: float) -> pd.DataFrame:
    """Each start's saving over the units with the paired differences to ``reference`` and to
    ``network``: one row per method, metric and system (columns kind = 'saving', 'minus
    reference' or 'minus network'). ``rows``: tidy Table I rows with a ``unit`` column and
    methods labelled as ``methods`` (e.g. 'burner/consistent')."""
    rows = rows[rows["method"].isin(methods)]
    saving = over_units(rows.assign(fidelity=""), unit, level)
    saving = saving.rename(columns={f"n_{unit}s": "n"}).assign(kind="saving")
    out = [saving[["kind", "method", "metric", "system", "mean", "ci_low", "ci_high", "n"]]]
    for kind, other in (("minus reference", reference), ("minus network", network)):
        diffs = paired_differences(rows, unit, [(m, other) for m in methods if m != other], level)
        diffs = diffs.rename(columns={"a": "method"}).assign(kind=kind)
        out.append(diffs[["kind", "method", "metric", "system", "mean", "ci_low", "ci_high", "n"]])
    table = pd.concat(out, ignore_index=True)
    table["over"] = unit
    table["interval"] = f"t, {level_label(level)}"
    order = {m: i for i, m in enumerate(methods)}
    return table.sort_values(["metric", "method"], key=lambda c: c.map(order) if c.name ==
                             "method" else c, kind="stable").reset_index(drop=True)


def gap_markdown(table: pd.DataFrame, scopes: list[str], reference: str, network: str,
                 covers: str) -> str:
    """The gap table's iterations saved as Markdown: per method and scope, the saving, its
    difference to the reference and to the network, each mean [interval]."""
    unit = table["over"].iloc[0]
    level = table["interval"].iloc[0].split(", ")[1]
    block = table[table["metric"] == "iterations_saved"]
    head = ["start", *[f"{system_label(s)}: {k}" for s in scopes
                       for k in ("saved", f"- {reference}", f"- {network}")], f"{unit}s"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for method in block["method"].unique():
        cells = []
        for s in scopes:
            for kind in ("saving", "minus reference", "minus network"):
                r = block[(block["method"] == method) & (block["system"] == s)
                          & (block["kind"] == kind)]
                cells.append(interval_cell(*r[["mean", "ci_low", "ci_high"]].iloc[0])
                             if len(r) else "")
        n = int(block[(block["method"] == method) & (block["kind"] == "saving")]["n"].max())
        lines.append(f"| {method} | " + " | ".join(cells) + f" | {n} |")
    return ("\n".join(lines) + f"\n\nIterations saved, percent: mean over {unit}s [Student-t "
            f"{level} interval of the mean]; the differences are paired by {unit}, in "
            f"percentage points. {covers}\n")
