"""Rule transient: how the runs of every method of the default split approach convergence
(max nu per iteration, alternating cost, cost swing): where a start's extra iterations go."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import table_markdown, transient, transient_summary  # noqa: E402
from hotstart.study.table1 import iterations, load_study_runs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, params.methods)
nu_tolerance = float(params.nu_tolerance)
rows = []
for method, runs in (("benchmark", benchmark), *((m, hot[m]) for m in params.methods)):
    for (system, task), record in runs.items():
        rows.append({"method": method, "system": system, "task": task,
                     "iterations": iterations(record),
                     "converged": record["iterations_to_converge"] is not None,
                     **transient(record, nu_tolerance)})
rows = pd.DataFrame(rows)
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
summary = transient_summary(rows)
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
summary["alternating"] = [f"{a} of {n}" for a, n in zip(summary["cost_alternates"],
                                                          summary["cost_alternates_of"],
                                                          strict=True)]
columns = {"method": "method (default split)", "runs": "runs", "iterations": "iterations",
           **{f"median_max_nu_{i}": f"max nu, it. {i}" for i in (1, 2, 3)},
           **{f"share_meets_nu_{i}": f"nu met, it. {i}" for i in (1, 2, 3, 4)},
           "alternating": "cost alternates (it. 2-7)", "median_cost_swing": "cost swing"}
write_atomic(out.md, table_markdown(
    summary, columns,
    "Median over the validation pairs of the largest nu entry per iteration; 'nu met': share "
    f"of runs whose every nu entry is below {nu_tolerance:g} (the rule's nu test); 'cost "
    "alternates': runs whose cost change J(i+1) - J(i) flips sign at every iteration i = 2-7; "
    "'cost swing': median of mean |J(i+1) - J(i)| / |J final| over i = 2-5. Iterations: mean, "
    "a run that does not converge counted as the budget plus one."))
