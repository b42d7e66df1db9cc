"""Rule credit_summary: who earns the consistent network's saved iterations? Paired
differences over the splits (and, when given, over the fleets) between the consistent network
and the starts that know the same drive without learning or the same data without the real
pairs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import interval_cell, paired_differences  # noqa: E402
from hotstart.study.evidence import level_label, system_label  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821


unit = params.unit  # "split" or "fleet"
rows = pd.read_csv(inp.rows, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})
rows["method"] = [m if not f else f"{m}/{f}" for m, f in zip(rows["method"], rows["fidelity"],
                                                            strict=True)]
rows = rows.rename(columns={params.unit_column: unit})
table = paired_differences(rows, unit, [tuple(p) for p in params.pairs], float(params.level))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
lines = ["| a minus b | metric | " + " | ".join(system_label(s) for s in params.scopes)
         + f" | {unit}s |",
         "|" + "---|" * (3 + len(params.scopes))]
for (a, b, metric), block in table.groupby(["a", "b", "metric"], sort=False):
    cells = []
    for scope in params.scopes:
        r = block[block["system"] == scope]
        cells.append(interval_cell(*r[["mean", "ci_low", "ci_high"]].iloc[0]) if len(r) else "")
    lines.append(f"| {a} - {b} | {metric.replace('_', ' ')} | " + " | ".join(cells)
                 + f" | {int(block['n'].max())} |")
a, b = params.share
share = []
for scope in params.scopes:
    cell = rows[(rows.metric == "iterations_saved") & (rows.system == scope)]
    mean = cell.groupby("method")["value"].mean()
    if a not in mean or b not in mean:
        continue
    line = (f"{system_label(scope)}: {b} saves {mean[b]:.0f}% of the iterations on average over "
            f"the {unit}s, {a} {mean[a]:.0f}%")
    share.append(line + (f": a share of {mean[a] / mean[b]:.0%}" if mean[b] > 0 else
                         " (no share: the network saves no iterations here)"))
write_atomic(out.md, "\n".join(lines) + f"\n\nPercentage points: mean of the paired difference "
             f"a - b over the {unit}s [Student-t {level_label(float(params.level))} interval]. "
             f"{params.covers}\n\n"
             "The share of the consistent network's saving that the drive_model start gives "
             "without learning (ratio of the mean savings):\n\n"
             + "\n".join(f"- {s}" for s in share) + "\n")
