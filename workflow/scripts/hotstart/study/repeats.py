"""The repeats table's fits: what averaging k burner runs does to the reading of the machine.

Per scope and fit (``identified``: one burner run, its error the encoder's rounding, assumed;
``identified_k{k}``: the average of k runs, weighted by their spread, ``learning.repeats``): the
error the fit weighted by, the runs' spread, each fitted parameter's rms error against the
machine's truth in prior standard deviations (as the identification table counts it) and the
share of machines whose delay it found.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .reading import identification_rows


def fit_rows(fits: list[dict], truths: list[dict], scopes: list[str], fit_names: list[str],
             sources: list[str], rounding_std: float) -> pd.DataFrame:
    """One row per fit document: its scope, fit name, machine, the burner runs it averaged, the
    error it weighted by and the runs' spread [m], its parameters' rms error against the truth
    (prior standard deviations) and whether it found the delay. A fit of one run (no
    ``repeats`` key) weighted by ``rounding_std``."""
    rows = []
    for fit, true, scope, name, source in zip(fits, truths, scopes, fit_names, sources,
                                              strict=True):
        errors = identification_rows([fit], [true], scope, [source])
        params = errors[errors["parameter"] != "delay_ticks"]
        rows.append({"scope": scope, "fit": name, "machine": source,
                     "repeats": int(fit.get("repeats", 1)),
                     "noise_std": float(fit.get("noise_std", rounding_std)),
                     "spread_std": float(fit.get("spread_std", 0.0)),
                     "fit_rms": float(np.sqrt(np.mean(params["fit_error"] ** 2))),
                     "delay_found": int(fit["delay_ticks"]) == int(true["delay_ticks"]),
                     "success": bool(fit["success"])})
    return pd.DataFrame(rows)


def fit_summary(rows: pd.DataFrame) -> pd.DataFrame:
    """Per scope and fit, in the rows' order: machines, burner runs, the median error weighted
    by and spread [m], the rms of the machines' parameter errors (prior standard deviations),
    the share of delays found and the fits that stopped short of their tolerances."""
    out = []
    for (scope, name), block in rows.groupby(["scope", "fit"], sort=False):
        out.append({"scope": scope, "fit": name, "machines": len(block),
                    "repeats": int(block["repeats"].iloc[0]),
                    "noise_std": float(block["noise_std"].median()),
                    "spread_std": float(block["spread_std"].median()),
                    "fit_rms": float(np.sqrt(np.mean(block["fit_rms"] ** 2))),
                    "delay_found": float(block["delay_found"].mean()),
                    "not_converged": int((~block["success"]).sum())})
    return pd.DataFrame(out)


def fit_markdown(summary: pd.DataFrame) -> str:
    """The fits' summary as a Markdown table, a row per scope and fit."""
    lines = ["| scope | fit | machines | burner runs | error weighted by [um] | spread [um] | "
             "parameter error, rms [prior std] | delay found | fits short of tolerance |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in summary.itertuples():
        lines.append(f"| {r.scope} | `{r.fit}` | {r.machines} | {r.repeats} | "
                     f"{r.noise_std * 1e6:.2f} | {r.spread_std * 1e6:.2f} | {r.fit_rms:.3f} | "
                     f"{r.delay_found:.0%} | {r.not_converged} |")
    return "\n".join(lines) + "\n"
