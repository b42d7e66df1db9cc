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


def label_errors(document: dict, reference: dict) -> pd.DataFrame:
    """Per pair: the rms distance of a start's p and theta_ref from the reference's (the
    true_model start: the label of the machine itself)."""
    ref = {(e["system"], e["task"]): e for e in reference["pairs"]}
    rows = []
    for e in document["pairs"]:
        r = ref[(e["system"], e["task"])]
        rows.append({"system": int(e["system"]), "task": int(e["task"]),
                     "p_error": float(np.sqrt(np.mean((np.subtract(e["p"], r["p"])) ** 2))),
                     "theta_error": float(np.sqrt(np.mean(
                         (np.subtract(e["theta_ref"], r["theta_ref"])) ** 2)))})
    return pd.DataFrame(rows)


def virtual_summary(benchmark: dict, hot: dict[str, dict], predictions: dict[str, dict],
                    reference: str, network: str, samples: int, seed: int,
                    level: float) -> pd.DataFrame:
    """One row per method on the virtual validation set: pooled iterations saved with a
    bootstrap interval over the virtual machines, its paired difference to ``network`` with
    one, runs that never converged, and the rms label errors against ``reference``'s start."""
    from .table1 import iterations

    pairs = sorted(benchmark)
    machines = sorted({s for s, _ in pairs})
    rng = np.random.default_rng(int(seed))
    draws = [rng.choice(machines, size=len(machines)) for _ in range(int(samples))]

    def saving(method: str, chosen) -> float:
        mine = [p for s in chosen for p in pairs if p[0] == s]
        it_h = sum(iterations(hot[method][p]) for p in mine)
        it_b = sum(iterations(benchmark[p]) for p in mine)
        return 100 * (1 - it_h / it_b)

    lo, hi = 50 * (1 - level), 50 * (1 + level)
    rows = []
    for method in hot:
        errors = label_errors(predictions[method], predictions[reference])
        boot = np.array([saving(method, d) for d in draws])
        diff = np.array([saving(method, d) - saving(network, d) for d in draws])
        rows.append({"method": method, "pairs": len(pairs), "machines": len(machines),
                     "saved": saving(method, machines),
                     "saved_low": float(np.percentile(boot, lo)),
                     "saved_high": float(np.percentile(boot, hi)),
                     "minus_network": saving(method, machines) - saving(network, machines),
                     "minus_network_low": float(np.percentile(diff, lo)),
                     "minus_network_high": float(np.percentile(diff, hi)),
                     "not_converged": sum(not hot[method][p]["converged"] for p in pairs),
                     "p_error": float(errors["p_error"].mean()),
                     "theta_error": float(errors["theta_error"].mean()),
                     "interval": f"bootstrap over the {len(machines)} virtual machines, "
                                 f"{level_label(level)}"})
    return pd.DataFrame(rows)


def virtual_markdown(summary: pd.DataFrame, network: str) -> str:
    """The virtual validation table as Markdown."""
    lines = ["| start | iterations saved | minus " + network + " | never converged | "
             "p error [N m] | theta_ref error [rad] |", "|---|---|---|---|---|---|"]
    for _, r in summary.iterrows():
        diff = ("" if r["method"] == network else
                interval_cell(r["minus_network"], r["minus_network_low"], r["minus_network_high"]))
        lines.append(f"| {r['method']} | "
                     + interval_cell(r["saved"], r["saved_low"], r["saved_high"])
                     + f" | {diff} | {int(r['not_converged'])} of {int(r['pairs'])} | "
                     f"{r['p_error']:.3g} | {r['theta_error']:.3g} |")
    r = summary.iloc[0]
    return ("\n".join(lines) + f"\n\nPooled over {int(r['pairs'])} pairs ({int(r['machines'])} "
            "held-out virtual machines of the consistent simulator, a few tasks each), percent "
            f"[{r['interval']}]; the difference to {network} is paired by machine. Label "
            "errors: rms distance of the start's p and theta_ref from true_model's (the "
            "consistent label of the machine itself), mean over the pairs.\n")


def ensemble_document(members: list[dict], method: str) -> dict:
    """The ensemble's predictions: per pair the mean p and theta_ref of its members' documents
    (``predict.predict_burner``'s, the same pairs in the same order)."""
    first = members[0]["pairs"]
    for doc in members[1:]:
        if [(e["system"], e["task"]) for e in doc["pairs"]] != [(e["system"], e["task"])
                                                               for e in first]:
            raise ValueError("ensemble: the members' predictions are not of the same pairs")
    pairs = []
    for i, entry in enumerate(first):
        p = np.mean([doc["pairs"][i]["p"] for doc in members], axis=0)
        theta = np.mean([doc["pairs"][i]["theta_ref"] for doc in members], axis=0)
        pairs.append({"system": int(entry["system"]), "task": int(entry["task"]),
                      "p": [float(v) for v in p], "theta_ref": [float(v) for v in theta]})
    return {"method": method, "members": len(members), "pairs": pairs}


def variant_pick(summary: pd.DataFrame, candidates: list[str], network: str) -> pd.DataFrame:
    """The written choice rule on the virtual validation table: a candidate variant enters the
    evidence when the lower end of the interval of its paired difference to ``network``
    (iterations saved, pooled) is above 0; of several, all. One row per candidate, in the
    candidates' order, with ``pick``."""
    rows = summary.set_index("method")
    missing = [c for c in candidates if c not in rows.index]
    if missing:
        raise ValueError(f"the virtual validation table has no row for the candidates {missing}")
    table = rows.loc[list(candidates), ["minus_network", "minus_network_low",
                                        "minus_network_high", "interval"]].reset_index()
    table["pick"] = table["minus_network_low"] > 0
    table.insert(1, "network", network)
    return table


def check_variants(chosen: list[str], pick: list[str]) -> None:
    """Refuse a config whose ``evidence/reading/chosen`` is not the rule's pick."""
    if list(chosen) != list(pick):
        raise ValueError(f"config key 'evidence/reading/chosen': {list(chosen)} is not the "
                         f"rule's pick {list(pick)} on virtual_validation.csv; the virtual "
                         "validation decides")


def variant_markdown(table: pd.DataFrame) -> str:
    """The candidates, their paired differences and the rule's pick as Markdown."""
    network = table["network"].iloc[0] if len(table) else "today's network"
    lines = [f"| candidate | minus {network} | pick |", "| --- | --- | --- |"]
    for row in table.itertuples():
        lines.append(f"| {row.method} | {row.minus_network:.1f} [{row.minus_network_low:.1f}, "
                     f"{row.minus_network_high:.1f}] | {'yes' if row.pick else 'no'} |")
    cover = f" [{table['interval'].iloc[0]}]" if len(table) else ""
    return ("\n".join(lines) + "\n\nRule (written before any variant's result): a variant "
            "enters the evidence when the lower end of the interval of its paired difference "
            f"to {network} on the virtual validation set (iterations saved, pooled, percentage "
            f"points{cover}) is above 0; of several, all. The config's "
            "`evidence/reading/chosen` is the pick.\n")
