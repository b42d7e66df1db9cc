"""The fit's misfit as a warning: does the burner run's residual beyond the measurement noise
flag a machine that the model class cannot fit, and what does that machine's `identified` start
lose? (``unmodelled_misfit``; the command's ``misfit`` warning uses the same threshold.)"""

from __future__ import annotations

import pandas as pd

from .outcome import pooled_saved

# A fit's rms misfit at its delay, in measurement standard deviations, beyond which it warns.
MISFIT_WARNING = 2.0


def misfit_sigmas(fit: dict, sigma: float) -> float:
    """A fit's rms misfit at its fitted delay in units of ``sigma``, the measurement's standard
    deviation (``control.identification.measurement_std``)."""
    return float(fit["rms"][str(int(fit["delay_ticks"]))]) / float(sigma)


def misfit_rows(rows: pd.DataFrame, fits: list[dict], keys: list[tuple[str, int, int]],
                sigma: float, start: str = "identified",
                reference: str | None = "oracle") -> pd.DataFrame:
    """One row per machine: its fit's delay and misfit in ``sigma``, whether it warns, and what
    ``start`` (and ``reference``, if the rows have it) saves on the machine's validation pairs.
    ``rows``: an outcome table's rows (``outcome.scope_rows``: scope, study, method, system,
    iterations, benchmark_iterations, converged); ``fits[i]`` is the fit of machine ``keys[i]``
    = (scope, study, system)."""
    if reference is not None and reference not in set(rows["method"]):
        reference = None
    out = []
    for (scope, study, system), fit in zip(keys, fits, strict=True):
        mine = rows[(rows["scope"] == scope) & (rows["study"] == study)
                    & (rows["system"] == system)]
        runs = mine[mine["method"] == start]
        if runs.empty:
            raise ValueError(f"{scope}, study {study}, system {system}: no {start} runs")
        misfit = misfit_sigmas(fit, sigma)
        row = {"scope": scope, "study": int(study), "system": int(system),
               "delay_ticks": int(fit["delay_ticks"]), "misfit_sigmas": misfit,
               "warned": bool(misfit > MISFIT_WARNING), "pairs": len(runs),
               "iterations": int(runs["iterations"].sum()),
               "benchmark_iterations": int(runs["benchmark_iterations"].sum()),
               "saved": pooled_saved(runs), "not_converged": int((~runs["converged"]).sum())}
        if reference is not None:
            ref = mine[mine["method"] == reference]
            row["reference_iterations"] = int(ref["iterations"].sum())
            row["reference_saved"] = pooled_saved(ref)
            row["lost_per_pair"] = (row["iterations"] - row["reference_iterations"]) / len(runs)
        out.append(row)
    return pd.DataFrame(out)


def misfit_markdown(table: pd.DataFrame, start: str = "identified",
                    reference: str = "oracle") -> str:
    """Per scope: machines warned, their misfit, and what the start loses on warned machines
    and on the others; then the same over every machine."""
    has_ref = "lost_per_pair" in table
    head = ["scope", "machines warned", "misfit [sd]", f"{start} saves, warned",
            f"{start} saves, not warned"]
    if has_ref:
        head += [f"lost to {reference} per pair, warned", "not warned"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]

    def cells(g: pd.DataFrame) -> list[str]:
        warned, calm = g[g["warned"]], g[~g["warned"]]
        out = [f"{len(warned)} of {len(g)}",
               f"{g['misfit_sigmas'].min():.2f}-{g['misfit_sigmas'].max():.2f}"]
        for part in (warned, calm):  # pooled over the part's pairs
            out.append("" if part.empty else f"{pooled_saved(part):.1f}%")
        if has_ref:
            for part in (warned, calm):
                lost = part["iterations"].sum() - part["reference_iterations"].sum()
                out.append("" if part.empty else f"{lost / part['pairs'].sum():+.2f}")
        return out

    for scope, g in table.groupby("scope", sort=False):
        lines.append(f"| {scope} | " + " | ".join(cells(g)) + " |")
    lines.append("| all | " + " | ".join(cells(table)) + " |")
    return ("\n".join(lines) + f"\n\nA machine is warned when its fit's rms misfit at the fitted "
            f"delay exceeds {MISFIT_WARNING} measurement standard deviations (the encoder's "
            "rounding through the crank; the command's `misfit` warning). Savings: iterations "
            "saved against the benchmark, pooled over the machines' validation pairs"
            + (f"; lost: {start}'s iterations minus {reference}'s, per pair" if has_ref else "")
            + ". One row per machine: the CSV.\n")
