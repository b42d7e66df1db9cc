"""Rule rule_sensitivity: Table I of every split recomputed from its stored runs on a grid of
tolerances of the convergence rule (no reruns)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import rule_table, table_markdown  # noqa: E402
from hotstart.study.evidence import level_label, t_interval  # noqa: E402
from hotstart.study.table1 import load_study_runs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
grid = params.grid
parts = []
for seed, pairs in params.studies.items():
    benchmark, runs = load_study_runs([tuple(p) for p in pairs], inp[f"benchmark_{seed}"],
                                      inp[f"hotstart_{seed}"], params.methods)
    t = rule_table(benchmark, runs, grid["nu_tolerance"], grid["cost_tolerance"])
    t.insert(0, "split_seed", int(seed))
    parts.append(t)
rows = pd.concat(parts, ignore_index=True)
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
cells = []
keys = ["nu_tolerance", "cost_tolerance", "method", "metric", "system"]
for key, block in rows.groupby(keys, sort=False):
    mean, sd, lo, hi = t_interval(block["value"], float(params.level))
    cells.append({**dict(zip(keys, key, strict=True)), "mean": mean, "ci_low": lo,
                  "ci_high": hi, "n_splits": len(block),
                  "n_not_converged": int(block["n_not_converged"].sum()),
                  "benchmark_not_converged": int(block["benchmark_not_converged"].sum())})
summary = pd.DataFrame(cells)
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
text, level = [], level_label(float(params.level))
for metric in ("iterations_saved",):
    for scope in ("average", "pooled"):
        block = summary[(summary.metric == metric) & (summary.system == scope)].copy()
        block["col"] = [f"nu {n:g}, J {c:.0%}" for n, c in zip(block.nu_tolerance,
                                                              block.cost_tolerance, strict=True)]
        block["cell"] = [f"{m:.0f} [{lo:.0f}, {hi:.0f}]" for m, lo, hi in
                         zip(block["mean"], block.ci_low, block.ci_high, strict=True)]
        wide = block.pivot(index="method", columns="col", values="cell")
        wide = wide.reindex(index=params.methods, columns=list(dict.fromkeys(block["col"])))
        text.append(f"Iterations saved ({scope}), percent: mean over {len(params.studies)} "
                    f"splits [Student-t {level} interval]; columns: the nu tolerance and the "
                    "cost tolerance of the rule (the study's: nu 0.02, J 5%).\n")
        text.append(table_markdown(wide.reset_index(), {"method": "method",
                                                        **{c: c for c in wide.columns}}))
write_atomic(out.md, "\n".join(text))
