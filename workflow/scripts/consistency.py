"""Rule consistency: the first iteration's PID share of every run of the default split, and its
rank correlation (and the other start properties') with the iterations each run needs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import (  # noqa: E402
    consistency_rows,
    rank_correlations,
    table_markdown,
)
from hotstart.study.diagnostics import benchmark_predictions  # noqa: E402
from hotstart.study.evidence import level_label  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402
from hotstart.study.table1 import load_study_runs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, params.methods)
table = pd.read_csv(inp.dataset)
converged_p = {(int(r.system), int(r.task)): r[["p1", "p2", "p3", "p4"]].to_numpy(dtype=float)
               for _, r in table.iterrows()}
parts = [consistency_rows("benchmark", benchmark_predictions(benchmark), benchmark, benchmark,
                          converged_p)]
for method, path in zip(params.methods, inp.predictions, strict=True):
    parts.append(consistency_rows(method, load(path), hot[method], benchmark, converged_p))
rows = pd.concat(parts, ignore_index=True)
columns = ["pid_share", "p_error", "theta_ref_rmse", "first_max_nu", "initial_motion"]
rows = rows[["method", "system", "task", "iterations", "converged", *columns]]
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
boot = params.bootstrap
summary = rank_correlations(pd.concat([rows, rows.assign(method="all")], ignore_index=True),
                            "iterations", columns, int(boot["samples"]), int(boot["seed"]),
                            float(boot["level"]))
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
wide = summary.assign(cell=[f"{r:.2f} [{lo:.2f}, {hi:.2f}]" for r, lo, hi in
                            zip(summary["rho"], summary["ci_low"], summary["ci_high"],
                                strict=True)])
wide = wide.pivot(index="method", columns="with", values="cell").reindex(
    columns=columns).reindex(["benchmark", *params.methods, "all"]).reset_index()
write_atomic(out.md, table_markdown(
    wide, {"method": "method (default split)", **{c: c for c in columns}},
    "Spearman's rank correlation over the validation pairs between the iterations a run needs "
    f"and each property of its start [{level_label(float(boot['level']))} bootstrap interval, "
    f"{int(boot['samples'])} resamples of the pairs]; 'all' pools every method's runs."))
