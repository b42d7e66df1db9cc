"""The finding in one table: each start's iterations saved over the splits, over the fleets and
under the machines the simulator cannot be, beside what it knows and the paper's value.

The README's first screen and the report's opening page show this table. Every cell comes from a
table the evidence already makes: over the splits from Table I over the splits (the paper's two
approaches) and the gap table over the splits (the starts that read the machine), the average
over the validation systems as the paper's Table I has it; over the fleets and along the levels
from the conditions table (pooled per fleet, the mean over the fleets). Along the levels the
table gives the range of the levels' values, the hardest level (the one where the oracle, a
reference that no start is, saves least) apart, so that one level that defeats every start does
not hide the others.
"""

from __future__ import annotations

import base64
import re
from html import escape

import numpy as np
import pandas as pd

from ..learning.simulator import method_fidelity

# What each start is and knows: the fleet's training pairs, a simulator, the machine's burner
# run, the machines' structure (Coulomb friction, play, drive lag and delay).
STARTS = {
    "direct": ("direct approach (random forest)", "pairs"),
    "burner": ("burner-run network, the paper's simulator (P-hat perturbed)",
               "pairs, simulator, burner run"),
    "burner_consistent": ("burner-run network, simulator with the structure (`consistent`)",
                          "all four"),
    "burner_sim_only": ("the same, without the fleet's pairs", "simulator, burner run, structure"),
    "param_network": ("`param_network`: parameters read by a network, then the control step",
                      "simulator, burner run, structure"),
    "identified": ("`identified`: the burner run fitted, then the control step",
                   "burner run, structure"),
    "twin": ("`twin`: where the ILC on the fitted machine ended, `alpha` included",
             "burner run, structure"),
    "true_model": ("`true_model` (reference): the control step on the true machine", "the machine"),
    "oracle": ("oracle (reference): each pair's own converged `p`, `theta_ref`", "the answer"),
}
PAPER_METHODS = ("direct", "burner")  # the paper's two approaches: Table I over the splits


def start_label(method: str) -> tuple[str, str]:
    """(label, what it knows) of a start of the conditions table, e.g. ``burner_consistent``;
    ``..._n{k}``: the same network on k simulated machines. Unknown: the name, nothing."""
    if method in STARTS:
        return STARTS[method]
    sized = re.fullmatch(r"(burner\w*?)_n(\d+)", method)
    if sized and sized.group(1) in STARTS:
        return f"the same, {int(sized.group(2)):,} simulated machines", STARTS[sized.group(1)][1]
    return f"`{method}`", ""


def _cell(table: pd.DataFrame, mask: pd.Series) -> tuple[float, float, float, int]:
    rows = table[mask]
    if rows.empty:
        return (np.nan, np.nan, np.nan, 0)
    r = rows.iloc[0]
    n = r.get("n_splits", r.get("n", np.nan))
    return (float(r["mean"]), float(r["ci_low"]), float(r["ci_high"]),
            int(n) if np.isfinite(n) else 0)


def over_splits(method: str, summary: pd.DataFrame, gap: pd.DataFrame,
                default_fidelity: str) -> tuple[float, float, float, int, float]:
    """(mean, low, high, splits, paper) of ``method``'s iterations saved over the splits, the
    average over the validation systems: from Table I over the splits (``summary``) for the
    paper's approaches, else from the gap table over the splits (``gap``)."""
    if method in PAPER_METHODS:
        fidelity = method_fidelity(method, default_fidelity) if method == "burner" else ""
        mask = ((summary["method"] == method) & (summary["fidelity"].fillna("") == fidelity)
                & (summary["metric"] == "iterations_saved") & (summary["system"] == "average"))
        rows = summary[mask]
        paper = float(rows["paper"].iloc[0]) if len(rows) else np.nan
        return (*_cell(summary, mask), paper)
    label = (f"burner/{method_fidelity(method, default_fidelity)}" if method.startswith("burner")
             else method)
    mask = ((gap["kind"] == "saving") & (gap["method"] == label)
            & (gap["metric"] == "iterations_saved") & (gap["system"].astype(str) == "average"))
    return (*_cell(gap, mask), np.nan)


def hardest_level(conditions: pd.DataFrame, levels: list[str], column: str,
                  reference: str = "oracle") -> str | None:
    """The level at which ``reference`` saves least (None without it or with one level)."""
    rows = conditions[(conditions["method"] == reference)
                      & conditions["condition"].isin(levels)].dropna(subset=[column])
    if len(levels) < 2 or len(rows) < len(levels):
        return None
    return str(rows.loc[rows[column].idxmin(), "condition"])


def findings_table(summary: pd.DataFrame, gap: pd.DataFrame, conditions: pd.DataFrame,
                   methods: list[str], levels: list[str], default_fidelity: str,
                   today: str = "today") -> pd.DataFrame:
    """One row per start of ``methods``: its label and knowledge, iterations saved over the
    splits and over the fleets (mean, interval, count), along ``levels`` (the range of the
    levels' values but the hardest's, and the hardest's) and the paper's value."""
    levels = [lv for lv in levels if lv in set(conditions["condition"])]
    level_rows = conditions[conditions["condition"].isin(levels)]
    on_fleets = bool(levels) and bool(level_rows["fleets"].fillna(0).gt(0).all())
    column = "fleets_mean" if on_fleets else "machines_saved"
    hardest = hardest_level(conditions, levels, column)
    rest = [lv for lv in levels if lv != hardest]
    out = []
    for method in methods:
        label, knows = start_label(method)
        s_mean, s_low, s_high, s_n, paper = over_splits(method, summary, gap, default_fidelity)
        t = conditions[(conditions["condition"] == today) & (conditions["method"] == method)]
        fleet = t.iloc[0] if len(t) else None
        mine = level_rows[level_rows["method"] == method].set_index("condition")[column]
        spread = mine.reindex(rest).dropna()
        out.append({
            "method": method, "label": label, "knows": knows,
            "splits_mean": s_mean, "splits_low": s_low, "splits_high": s_high, "splits": s_n,
            "fleets_mean": np.nan if fleet is None else float(fleet["fleets_mean"]),
            "fleets_low": np.nan if fleet is None else float(fleet["fleets_low"]),
            "fleets_high": np.nan if fleet is None else float(fleet["fleets_high"]),
            "fleets": 0 if fleet is None else int(fleet["fleets"]),
            "levels_low": float(spread.min()) if len(spread) else np.nan,
            "levels_high": float(spread.max()) if len(spread) else np.nan,
            "levels": int(len(spread)), "levels_over": "fleets" if on_fleets else "machines",
            "hardest_level": hardest or "",
            "hardest_saved": float(mine.get(hardest, np.nan)) if hardest else np.nan,
            "paper": paper,
        })
    table = pd.DataFrame(out)
    measured = table[["splits_mean", "fleets_mean", "levels_low", "hardest_saved"]].notna()
    return table[measured.any(axis=1)].reset_index(drop=True)  # a start not configured: no row


def _whole(v: float) -> str:
    """A percentage in whole points, -0 written 0."""
    text = f"{v:.0f}"
    return "0" if text == "-0" else text


def interval_cell(mean: float, low: float, high: float) -> str:
    """'mean [low, high]' in whole points ('mean' alone without an interval, '' without a
    mean)."""
    if not np.isfinite(mean):
        return ""
    return _whole(mean) + (f" [{_whole(low)}, {_whole(high)}]" if np.isfinite(low) else "")


def _range(low: float, high: float) -> str:
    if not np.isfinite(low):
        return ""
    return _whole(low) if _whole(low) == _whole(high) else f"{_whole(low)} to {_whole(high)}"


def findings_markdown(table: pd.DataFrame, level: str, covers: str) -> str:
    """The findings table as Markdown, its columns named with their counts, and a paragraph on
    what the cells are and which variation each interval covers."""
    t0 = table.iloc[0]
    hardest = t0["hardest_level"]
    n_levels = int(table["levels"].max()) + (1 if hardest else 0)
    over = ("each level's mean over its fleets" if t0["levels_over"] == "fleets"
            else "each level's saving on the study's machines")
    levels_head = (f"{n_levels} level{'s' if n_levels != 1 else ''} the simulator lacks"
                   + (f" ({hardest})" if hardest else ""))
    head = ["start", "knows", f"over {int(table['splits'].max())} splits",
            f"over {int(table['fleets'].max())} fleets", levels_head, "paper"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        levels = _range(r["levels_low"], r["levels_high"])
        if hardest and np.isfinite(r["hardest_saved"]):
            levels += f" ({_whole(r['hardest_saved'])})"
        paper = "" if not np.isfinite(r["paper"]) else _whole(r["paper"])
        cells = [r["label"], r["knows"],
                 interval_cell(r["splits_mean"], r["splits_low"], r["splits_high"]),
                 interval_cell(r["fleets_mean"], r["fleets_low"], r["fleets_high"]),
                 levels.strip(), paper]
        lines.append("| " + " | ".join(cells) + " |")
    note = (f"ILC iterations saved against the benchmark initialization, percent, mean [Student-t "
            f"{level} interval]: over the splits the average over the validation systems (as "
            f"the paper's Table I), over the generated fleets pooled per fleet, along the levels "
            f"the lowest to the highest of {over}"
            + (f" but the hardest ({hardest}, where the oracle saves least), which is in "
               "brackets" if hardest else "")
            + f". {covers}")
    return "\n".join(lines) + "\n\n" + note + "\n"


def figure_rst(png: bytes, alt: str, caption: str) -> str:
    """A figure for the report's opening page: the PNG inline (a data URI, so the page needs no
    file of its own; its base64 in lines, which browsers join) and its caption below it."""
    data = base64.encodebytes(png).decode("ascii").split()  # lines of 76 (docutils' limit)
    caption = " ".join(caption.split())
    return (".. raw:: html\n\n"
            "   <figure><img style=\"max-width:100%\" alt=\"" + escape(alt) + "\"\n"
            "   src=\"data:image/png;base64,\n" + "".join(f"   {line}\n" for line in data)
            + "   \"></figure>\n\n" + f"{caption}\n")
