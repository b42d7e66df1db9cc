"""The finding in one table (rule ``conditions_table``): each start's iterations saved under
each condition (today's machines, a difficulty setting, a machine the simulator cannot be), on
the study's machines and over generated fleets, with its paired differences to reference
starts, and the figure of it (rule ``fig_conditions``)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .evidence import t_interval  # noqa: E402
from .outcome import pooled_saved  # noqa: E402


def machines_scope(condition: str) -> str:
    """The outcome scope of a condition's study's machines."""
    return f"{condition}: machines"


def fleets_scope(condition: str) -> str:
    """The outcome scope of a condition's generated fleets."""
    return f"{condition}: fleets"


def _per_study(rows: pd.DataFrame, scope: str, method: str) -> pd.Series:
    """Each study's pooled saving of ``method`` in ``scope`` (percent), by study index."""
    g = rows[(rows["scope"] == scope) & (rows["method"] == method)]
    return pd.Series({int(k): pooled_saved(s) for k, s in g.groupby("study", sort=True)},
                     dtype=float)


def condition_summary(rows: pd.DataFrame, conditions: list[str], references: list[str],
                      level: float = 0.95) -> pd.DataFrame:
    """Per condition and start of ``rows`` (``outcome.scope_rows`` with the scopes
    ``machines_scope`` and ``fleets_scope`` of each condition): iterations saved pooled over
    the study's machines; each fleet's pooled saving averaged over the fleets with a Student-t
    interval at ``level``, and pooled over them; the runs that never converged; and, per start
    of ``references``, the paired difference (the start's saving minus the reference's, fleet by
    fleet, averaged with its interval; on the study's machines, the one difference)."""
    out = []
    for condition in conditions:
        mine, fleets = machines_scope(condition), fleets_scope(condition)
        methods = list(dict.fromkeys(rows.loc[rows["scope"].isin([mine, fleets]), "method"]))
        for method in methods:
            m = rows[(rows["scope"] == mine) & (rows["method"] == method)]
            f = rows[(rows["scope"] == fleets) & (rows["method"] == method)]
            per_fleet = _per_study(rows, fleets, method)
            mean, _, lo, hi = t_interval(per_fleet.to_numpy(), level)
            row = {"condition": condition, "method": method,
                   "machines_pairs": len(m),
                   "machines_saved": pooled_saved(m) if len(m) else np.nan,
                   "machines_not_converged": int((~m["converged"]).sum()),
                   "fleets": int(per_fleet.size), "fleets_pairs": len(f),
                   "fleets_pooled": pooled_saved(f) if len(f) else np.nan,
                   "fleets_mean": mean, "fleets_low": lo, "fleets_high": hi,
                   "fleets_not_converged": int((~f["converged"]).sum()),
                   "failed": int(m["failed"].sum() + f["failed"].sum())}
            for ref in references:
                ref_m = rows[(rows["scope"] == mine) & (rows["method"] == ref)]
                ref_fleet = _per_study(rows, fleets, ref)
                d = (per_fleet - ref_fleet).dropna()
                d_mean, _, d_lo, d_hi = t_interval(d.to_numpy(), level)
                row.update({
                    f"minus_{ref}_machines": (row["machines_saved"] - pooled_saved(ref_m)
                                              if len(m) and len(ref_m) else np.nan),
                    f"minus_{ref}_mean": d_mean, f"minus_{ref}_low": d_lo,
                    f"minus_{ref}_high": d_hi})
            out.append(row)
    return pd.DataFrame(out)


def _cell(mean: float, lo: float, hi: float, machines: float, signed: bool = False) -> str:
    """A table cell: the mean over fleets [its interval] (the study's machines' value)."""
    fmt = "{:+.0f}" if signed else "{:.0f}"
    parts = []
    if np.isfinite(mean):
        parts.append(fmt.format(mean))
        if np.isfinite(lo):
            parts.append(f"[{lo:.0f}, {hi:.0f}]")
    if np.isfinite(machines):
        parts.append(f"({fmt.format(machines)})")
    return " ".join(parts) or "-"


def _never(r: pd.Series) -> str:
    """A never-converged cell: of the fleets' pairs (of the study's machines'), if any."""
    own = f"({int(r['machines_not_converged'])} of {int(r['machines_pairs'])})"
    if not r["fleets_pairs"]:
        return own
    return f"{int(r['fleets_not_converged'])} of {int(r['fleets_pairs'])} {own}"


def conditions_markdown(summary: pd.DataFrame, conditions: list[str], references: list[str],
                        labels: dict[str, str], level: float = 0.95) -> str:
    """The summary as Markdown: a start x condition table of the savings, one of each
    reference's paired differences and one of the runs that never converged (``labels``: a
    condition's column heading)."""
    methods = list(dict.fromkeys(summary["method"]))
    by = summary.set_index(["method", "condition"])
    head = "| start | " + " | ".join(labels.get(c, c) for c in conditions) + " |"
    rule = "| --- |" + " --- |" * len(conditions)

    def table(cell) -> list[str]:
        lines = [head, rule]
        for method in methods:
            cells = [cell(by.loc[(method, c)]) if (method, c) in by.index else "-"
                     for c in conditions]
            lines.append(f"| {method} | " + " | ".join(cells) + " |")
        return lines

    pct = f"{100 * level:.0f}%"
    parts = [f"**Iterations saved, percent: the mean over the fleets [Student-t {pct} interval "
             "over the fleets] (pooled over the study's machines, the default split)**", "",
             *table(lambda r: _cell(r["fleets_mean"], r["fleets_low"], r["fleets_high"],
                                    r["machines_saved"]))]
    for ref in references:
        parts += ["", f"**Paired difference to `{ref}`, percentage points: fleet by fleet, the "
                  f"mean [{pct} interval] (on the study's machines)**", "",
                  *table(lambda r, ref=ref: _cell(r[f"minus_{ref}_mean"], r[f"minus_{ref}_low"],
                                                  r[f"minus_{ref}_high"],
                                                  r[f"minus_{ref}_machines"], signed=True))]
    parts += ["", "**Runs that never converged: of the fleets' pairs (of the study's "
              "machines')**", "",
              *table(_never)]
    return "\n".join(parts) + (
        "\n\nA run that never converges counts as the budget plus one. Over the fleets the "
        "machines, their split, the network seeds and the simulator seed vary together, and at "
        "a setting with trial-to-trial variation each fleet's own realization of the trial "
        "noise; the study's machines' value is one split and one realization.\n")


# How a start reads the machine, for the figure's markers and colours.
_STYLE = {"true_model": ("0.2", "s"), "oracle": ("0.55", "s")}
_LEARNED = ["C0", "C1", "C3", "C4", "C5", "C6", "C9", "C8", "#393b79", "#e7969c"]


def _style(method: str, k: int) -> tuple[str, str]:
    if method in _STYLE:
        return _STYLE[method]
    if method.startswith(("identified", "twin")):  # read by the fit: greens, diamonds
        return ("#006d2c" if method.startswith("twin") else "C2", "D")
    return (_LEARNED[k % len(_LEARNED)], "o")


def conditions_figure(summary: pd.DataFrame, conditions: list[str],
                      labels: dict[str, str]) -> plt.Figure:
    """Each start's saving over the fleets (its interval as a bar) under each condition, the
    starts side by side; the study's machines' value as an open marker."""
    methods = list(dict.fromkeys(summary["method"]))
    by = summary.set_index(["method", "condition"])
    fig, ax = plt.subplots(figsize=(max(6.0, 0.75 * len(conditions) + 3.0), 4.6))
    x = np.arange(len(conditions), dtype=float)
    width = 0.7 / max(len(methods), 1)
    for k, method in enumerate(methods):
        colour, marker = _style(method, k)
        xs = x - 0.35 + (k + 0.5) * width
        got = [(method, c) in by.index for c in conditions]
        r = [by.loc[(method, c)] if g else None for c, g in zip(conditions, got, strict=True)]
        mean = np.array([v["fleets_mean"] if v is not None else np.nan for v in r], dtype=float)
        lo = np.array([v["fleets_low"] if v is not None else np.nan for v in r], dtype=float)
        hi = np.array([v["fleets_high"] if v is not None else np.nan for v in r], dtype=float)
        own = np.array([v["machines_saved"] if v is not None else np.nan for v in r], dtype=float)
        ax.errorbar(xs, mean, yerr=[np.nan_to_num(mean - lo), np.nan_to_num(hi - mean)],
                    color=colour, ls="none", marker=marker, ms=4, lw=0.8, capsize=2, label=method)
        ax.plot(xs, own, marker=marker, ls="none", mfc="none", color=colour, ms=4)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xticks(x, [labels.get(c, c) for c in conditions], rotation=35, ha="right")
    ax.set_ylabel("iterations saved, % (mean over fleets; open: study's machines)")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=7, frameon=False)
    fig.tight_layout()
    return fig
