"""How hard the benchmark is: the study's machines at settings of their mismatch and variation,
and what the benchmark ILC needs on them.

A setting (config ``evidence/difficulty/settings/<name>``) gives ``mismatch``, ``variation`` and
``unmodelled`` keys; a key it does not set is neutral (a scale of 1, no extra delay, no
variation, no unmodelled dynamics), not the config's own value, so a setting means the same
whatever the config's fleet is. The simulator's priors follow the setting's product spread, their
centre and width scaled with it; no prior follows the unmodelled dynamics, which the simulator
cannot have.
"""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd

from .fleet import NO_MISMATCH, NO_UNMODELLED, NO_VARIATION

MECHANICS = ("l1", "l2", "m1", "J1", "m2", "J2", "m3", "Jm", "b_m", "b_s", "g")


def _scaled(pair: list, ratio: float) -> list[float]:
    """A [mean, standard deviation] prior of a quantity P-hat lacks, ``ratio`` times as far
    from zero."""
    return [float(pair[0]) * ratio, float(pair[1]) * ratio]


def simulator_following(sim: dict, written: dict, mismatch: dict) -> dict:
    """The simulator section of a config whose fleet moves from mismatch ``written`` to
    ``mismatch``: its priors follow the product's spread, their centre and width scaled by the
    ratio of the two scales (relative_std for mechanics and k_t, the drive, play and friction
    priors of plant_extras and consistent, the friction priors), the delays shifted by the
    difference of the extra ticks. The rigs' PID, the task ranges and the seed stay."""
    w, m = {**NO_MISMATCH, **written}, {**NO_MISMATCH, **mismatch}
    ratio = {k: float(m[k]) / float(w[k]) for k in ("mechanics", "k_t", "friction", "play",
                                                      "T_lag")}
    shift = int(m["extra_delay_ticks"]) - int(w["extra_delay_ticks"])
    out = copy.deepcopy(sim)
    out["relative_std"] = {k: float(v) * ratio["k_t" if k == "k_t" else "mechanics"]
                           if k in MECHANICS or k == "k_t" else v
                           for k, v in sim["relative_std"].items()}
    for friction in (out, out["consistent"]):  # the approximate simulator's and its own
        for part in ("friction_mean", "friction_std"):
            friction[part] = {k: float(v) * ratio["friction"] for k, v in friction[part].items()}
    for prior in (out["plant_extras"], out["consistent"]):
        prior["T_lag"] = _scaled(prior["T_lag"], ratio["T_lag"])
        prior["play"] = _scaled(prior["play"], ratio["play"])
        prior["delay_ticks"] = int(prior["delay_ticks"]) + shift
    return out


def setting_config(config: dict, setting: dict) -> dict:
    """``config`` (as written: its machines not yet resolved) at a difficulty setting, its
    simulator's priors following the setting's mismatch (``simulator_following``)."""
    out = copy.deepcopy(config)
    out["fleet"]["mismatch"] = {**NO_MISMATCH, **setting.get("mismatch", {})}
    out["fleet"]["variation"] = {**NO_VARIATION, **setting.get("variation", {})}
    if "unmodelled" in setting or "unmodelled" in config["fleet"]:  # the key is optional
        # the simulator's priors stay: it cannot be such a machine
        out["fleet"]["unmodelled"] = {**NO_UNMODELLED, **setting.get("unmodelled", {})}
    out["simulator"] = simulator_following(config["simulator"], config["fleet"]["mismatch"],
                                           out["fleet"]["mismatch"])
    return out


def charged_iterations(table: pd.DataFrame, budget: int) -> pd.Series:
    """Iterations to converge per run of a benchmark dataset, ``budget + 1`` for a run that
    never met the rule or failed (its iterations_to_converge is empty), as Table I counts."""
    return table["iterations_to_converge"].astype("Float64").fillna(budget + 1).astype(float)


def benchmark_difficulty(tables: dict[str, pd.DataFrame], budget: int, example_system: int,
                         example_task: int) -> pd.DataFrame:
    """Per setting and system (and over all systems): the benchmark's mean iterations (a run
    that does not converge counts as budget + 1), its range, the runs that do not converge or
    fail, the mean and median first-iteration max nu, and the example pair's iterations."""
    rows = []
    for name, table in tables.items():
        its = charged_iterations(table, budget)
        groups = [(str(s), table["system"] == s) for s in sorted(table["system"].unique())]
        for system, mask in [*groups, ("all", pd.Series(True, index=table.index))]:
            block, it = table[mask], its[mask]
            example = it[(block["system"] == example_system) & (block["task"] == example_task)]
            rows.append({
                "setting": name, "system": system, "pairs": int(mask.sum()),
                "mean_iterations": float(it.mean()), "min_iterations": int(it.min()),
                "max_iterations": int(it.max()),
                "not_converged": int((~block["converged"].astype(bool)).sum()),
                "failed": int(block["failed"].astype(bool).sum()),
                "first_max_nu_mean": float(block["first_max_nu"].mean()),
                "first_max_nu_median": float(block["first_max_nu"].median()),
                "example_iterations": float(example.iloc[0]) if len(example) else np.nan,
            })
    return pd.DataFrame(rows)


def difficulty_markdown(table: pd.DataFrame, budget: int, example: str) -> str:
    """The benchmark per setting as a Markdown table: a row per setting, a column group per
    system."""
    systems = [s for s in table["system"].unique() if s != "all"]
    head = ["setting", *[f"sys {s}: mean (range)" for s in systems], "all: mean",
            "not converged", "first max nu (mean)", f"example ({example})"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for name, block in table.groupby("setting", sort=False):
        by = block.set_index("system")
        cells = [name]
        cells += [f"{by.loc[s, 'mean_iterations']:.2f} ({by.loc[s, 'min_iterations']}-"
                  f"{by.loc[s, 'max_iterations']})" for s in systems]
        total = by.loc["all"]
        example_it = next((v for v in block["example_iterations"] if np.isfinite(v)), np.nan)
        cells += [f"{total['mean_iterations']:.2f}",
                  f"{total['not_converged']} of {total['pairs']}"
                  + (f" ({total['failed']} failed)" if total["failed"] else ""),
                  f"{total['first_max_nu_mean']:.3f}",
                  "-" if not np.isfinite(example_it) else f"{example_it:g}"]
        lines.append("| " + " | ".join(cells) + " |")
    return ("\n".join(lines) + f"\n\nIterations to converge of the benchmark ILC on every "
            f"machine-task pair; a run that never meets the rule within the {budget}-iteration "
            f"budget (or fails) counts as {budget + 1}.\n")


def calibration_table(summary: pd.DataFrame, candidates: list[str],
                      example_system: int) -> pd.DataFrame:
    """Per calibration candidate (in the config's order) from a ``benchmark_difficulty`` table:
    the example pair's iterations, the mean over the example's system and over the fleet, and
    the runs that do not converge."""
    rows = []
    for name in candidates:
        block = summary[summary["setting"] == name].set_index("system")
        rows.append({
            "setting": name,
            "example_iterations": float(block.loc[str(example_system), "example_iterations"]),
            "system_mean_iterations": float(block.loc[str(example_system), "mean_iterations"]),
            "mean_iterations": float(block.loc["all", "mean_iterations"]),
            "not_converged": int(block.loc["all", "not_converged"]),
            "pairs": int(block.loc["all", "pairs"]),
        })
    return pd.DataFrame(rows)


def calibrated_setting(table: pd.DataFrame, target: int, budget: int) -> tuple[str, str]:
    """The calibration's pick from a ``calibration_table`` and why: the first candidate on which
    the example pair needs exactly ``target`` iterations, else the first on which it needs at
    least ``target`` and still converges within ``budget``. Raises ValueError when no candidate
    is that hard."""
    its = table["example_iterations"]
    for mask, why in [(its == target, f"the first candidate on which the example needs exactly "
                                      f"{target} iterations"),
                      ((its >= target) & (its <= budget),
                       f"no candidate needs exactly {target}; the first on which the example "
                       f"needs at least {target} and converges")]:
        if mask.any():
            return str(table.loc[mask.idxmax(), "setting"]), why
    raise ValueError(f"no calibration candidate makes the example need {target} iterations and "
                     f"converge within the budget of {budget} (the example needs "
                     f"{', '.join(f'{v:g}' for v in its)}): add candidates between")


def check_chosen(chosen: str | None, pick: str, why: str) -> None:
    """Refuse a config whose ``evidence/calibration/chosen`` is set and is not the pick."""
    if chosen is not None and chosen != pick:
        raise ValueError(f"config key 'evidence/calibration/chosen': {chosen!r} is not the "
                         f"calibration's pick {pick!r} ({why}); the candidates' benchmark runs "
                         "decide")


def calibration_markdown(table: pd.DataFrame, target: int, pick: str, why: str,
                         chosen: str | None, example: str, system: int) -> str:
    """The calibration's candidates, its pick and the config's choice as Markdown."""
    lines = ["| candidate | example iterations | system " + f"{system} mean | fleet mean | "
             "not converged |", "| --- | --- | --- | --- | --- |"]
    for row in table.itertuples():
        mark = " (pick)" if row.setting == pick else ""
        lines.append(f"| {row.setting}{mark} | {row.example_iterations:g} | "
                     f"{row.system_mean_iterations:.2f} | {row.mean_iterations:.2f} | "
                     f"{row.not_converged} of {row.pairs} |")
    state = (f"The config's `evidence/calibration/chosen` is `{chosen}`, the rule's pick."
             if chosen == pick else
             "The config's `evidence/calibration/chosen` is not set yet: write the pick there "
             "before any hot start on the calibrated fleet.")
    return ("\n".join(lines) + f"\n\nTarget: the benchmark needs the paper's {target} iterations "
            f"on the example pair ({example}). Pick: `{pick}`, {why}. {state}\n")



def structure_levels(summary: pd.DataFrame, candidates: dict[str, list[str]]) -> pd.DataFrame:
    """Per kind of unmodelled dynamics and candidate (weakest first) from a
    ``benchmark_difficulty`` table: the benchmark's mean iterations, the runs that do not
    converge, and whether the rule of ``structure_pick`` picks it."""
    rows = []
    for kind, names in candidates.items():
        block = summary[summary["system"] == "all"].set_index("setting")
        converged = [int(block.loc[n, "not_converged"]) == 0 for n in names]
        picked = structure_pick(converged)
        rows += [{"kind": kind, "setting": n, "mean_iterations": float(block.loc[n,
                  "mean_iterations"]), "not_converged": int(block.loc[n, "not_converged"]),
                  "pairs": int(block.loc[n, "pairs"]), "pick": i in picked}
                 for i, n in enumerate(names)]
    return pd.DataFrame(rows)


def structure_pick(converged: list[bool]) -> tuple[int, int]:
    """The two levels of a kind (indices into its candidates, weakest first) by the config's
    rule: the strongest candidate on which the benchmark converges on every pair and the one
    below it; the two weakest when that is the weakest or when no candidate converges on all."""
    if len(converged) < 2:
        raise ValueError(f"a kind needs at least two candidates, not {len(converged)}")
    strongest = max((i for i, ok in enumerate(converged) if ok), default=0)
    return (strongest - 1, strongest) if strongest >= 1 else (0, 1)


def check_levels(chosen: list[str] | None, pick: list[str]) -> None:
    """Refuse a config whose ``evidence/unmodelled/chosen`` is set and is not the pick."""
    if chosen is not None and list(chosen) != list(pick):
        raise ValueError(f"config key 'evidence/unmodelled/chosen': {list(chosen)} is not the "
                         f"rule's pick {list(pick)}; the candidates' benchmark runs decide")


def structure_markdown(table: pd.DataFrame, chosen: list[str] | None) -> str:
    """The unmodelled dynamics' candidates, the rule's pick and the config's choice as
    Markdown."""
    lines = ["| kind | candidate | mean iterations | not converged |", "| --- | --- | --- | --- |"]
    for row in table.itertuples():
        mark = " (pick)" if row.pick else ""
        lines.append(f"| {row.kind} | {row.setting}{mark} | {row.mean_iterations:.2f} | "
                     f"{row.not_converged} of {row.pairs} |")
    pick = list(table.loc[table["pick"], "setting"])
    state = ("The config's `evidence/unmodelled/chosen` is the rule's pick." if chosen is not None
             else "The config's `evidence/unmodelled/chosen` is not set yet: write the pick "
                  "there before any hot start on these machines.")
    return ("\n".join(lines) + "\n\nRule: per kind, the strongest candidate on which the "
            "benchmark ILC converges on every pair and the one below it (the two weakest when "
            f"that is the weakest or none converges on all). Pick: {', '.join(pick)}. "
            f"{state}\n")
