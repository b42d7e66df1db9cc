"""Rule prior_shift: how much of the consistent network's saving survives a drive prior the
engineer got wrong, beside the drive_model start built from the same prior (default split)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import interval_cell  # noqa: E402
from hotstart.study.evidence import level_label, system_label  # noqa: E402
from hotstart.study.table1 import load_study_runs, table1  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
methods = [m for s in params.settings for m in (s["network"], s["drive"])]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, methods)
t = table1(benchmark, hot, paper=False).set_index(["method", "metric", "system"])["value"]
summary = pd.read_csv(inp.summary, dtype={"system": str, "fidelity": str}).fillna(
    {"fidelity": ""}).set_index(["method", "fidelity", "metric", "system"])
scopes = ["pooled", "average", *params.untrained]
rows = []
for s in params.settings:
    prior = s["prior"]
    for start, method, key in (("network", s["network"], ("burner", "consistent")),
                               ("drive_model", s["drive"], ("drive_model", ""))):
        for metric in ("iterations_saved", "initial_motion"):
            row = {"setting": s["name"], "default": s["name"] == "default", "start": start,
                   "method": method, "metric": metric, "T_lag": prior["T_lag"][0],
                   "T_lag_std": prior["T_lag"][1], "delay_ticks": prior["delay_ticks"],
                   "tau_c": prior["friction_mean"]["tau_c"], "f_c": prior["friction_mean"]["f_c"]}
            for scope in scopes:
                row[f"value_{scope}"] = float(t[(method, metric, str(scope))])
                split = summary.loc[(*key, metric, str(scope))]
                row[f"splits_mean_{scope}"] = float(split["mean"])
                row[f"splits_ci_low_{scope}"] = float(split["ci_low"])
                row[f"splits_ci_high_{scope}"] = float(split["ci_high"])
            rows.append(row)
table = pd.DataFrame(rows)
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))

head = ["setting", "prior", "start", *[f"{m.replace('_', ' ')}: {system_label(sc)}"
                                        for m in ("iterations_saved", "initial_motion")
                                        for sc in scopes]]
lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
for (setting, start), block in table.groupby(["setting", "start"], sort=False):
    r0 = block.iloc[0]
    prior = (f"lag {1e3 * r0.T_lag:g} ms (sd {1e3 * r0.T_lag_std:g}), delay {r0.delay_ticks}, "
             f"friction {r0.tau_c:g} N m / {r0.f_c:g} N")
    cells = []
    for metric in ("iterations_saved", "initial_motion"):
        r = block[block.metric == metric].iloc[0]
        for sc in scopes:
            cell = f"{r[f'value_{sc}']:.0f}"
            if r["default"]:
                cell += (" (splits: " + interval_cell(r[f"splits_mean_{sc}"],
                                                      r[f"splits_ci_low_{sc}"],
                                                      r[f"splits_ci_high_{sc}"]) + ")")
            cells.append(cell)
    name = f"**{setting}**" if r0["default"] else setting
    lines.append(f"| {name} | {prior} | {start} | " + " | ".join(cells) + " |")
note = ("Percent, the default split's validation pairs (system "
        f"{', '.join(str(s) for s in params.untrained)} never trained on). 'network': the "
        "burner-run network trained on the consistent simulator with that prior; 'drive_model': "
        "the control step on P-hat with the prior's means, no learning. The default row (bold) "
        "is the config's simulator/consistent, and beside it the mean over the evidence's splits "
        f"[Student-t {level_label(float(params.level))} interval]: a shift that moves a value "
        "less than that interval is within the luck of the split.")
write_atomic(out.md, "\n".join(lines) + "\n\n" + note + "\n")
