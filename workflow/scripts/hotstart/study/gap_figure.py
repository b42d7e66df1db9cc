"""The gap figure: each start's iterations saved over the splits and over the fleets, with its
interval, against true_model's (reading the machine perfectly) and the benchmark's zero."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pandas as pd

from .evidence import system_label

# How a start reads the machine, for the figure's colours.
KINDS = {"true_model": "reference", "oracle": "reference", "identified": "identification",
         "drive_model": "no reading"}
COLOURS = {"reference": "0.35", "identification": "C2", "network": "C0", "no reading": "C3"}


def start_kind(method: str) -> str:
    """reference, identification, network (a learned reading) or no reading."""
    if method.startswith("identified"):
        return "identification"
    return KINDS.get(method, "network")


def gap_figure(tables: dict[str, pd.DataFrame], methods: list[str], reference: str,
               scope: str) -> plt.Figure:
    """One panel per table (title: its key): each of ``methods``' saving on ``scope`` with its
    interval, a dashed line at ``reference``'s."""
    size = (4.6 * len(tables), 0.34 * len(methods) + 1.4)
    fig, axes = plt.subplots(1, len(tables), figsize=size, sharey=True, sharex=True)
    axes = [axes] if len(tables) == 1 else list(axes)
    for ax, (title, table) in zip(axes, tables.items(), strict=True):
        block = table[(table["kind"] == "saving") & (table["metric"] == "iterations_saved")
                      & (table["system"].astype(str) == scope)].set_index("method")
        for y, method in enumerate(methods):
            if method not in block.index:
                continue
            r = block.loc[method]
            colour = COLOURS[start_kind(method)]
            ax.errorbar(r["mean"], y, xerr=[[r["mean"] - r["ci_low"]], [r["ci_high"] - r["mean"]]],
                        fmt="o", color=colour, ms=5, capsize=3)
        if reference in block.index:
            ax.axvline(block.loc[reference, "mean"], color="0.35", ls="--", lw=0.9)
        ax.axvline(0, color="0.6", lw=0.8)
        ax.set_title(f"{title} ({system_label(scope)})", fontsize=9)
        ax.set_xlabel("iterations saved [%]")
        ax.grid(axis="x", color="0.9")
    axes[0].set_yticks(range(len(methods)), methods)
    axes[0].invert_yaxis()
    handles = [plt.Line2D([], [], color=c, marker="o", ls="", label=k) for k, c in COLOURS.items()]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return fig
