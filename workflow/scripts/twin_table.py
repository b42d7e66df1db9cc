"""Rule twin_table: the twin start and the starts beside it against the benchmark, per scope."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.outcome import outcome_markdown, outcome_rows, outcome_summary  # noqa: E402
from hotstart.study.table1 import load_study_runs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
parts = []
for i, scope in enumerate(params.scopes):
    for j, pairs in enumerate(scope["studies"]):
        pairs = [(int(s), int(t)) for s, t in pairs]
        benchmark, hot = load_study_runs(pairs, inp[f"{i}_{j}_benchmark"],
                                         inp[f"{i}_{j}_hotstart"], scope["methods"])
        parts.append(outcome_rows(scope["scope"], benchmark, hot).assign(study=j))
rows = pd.concat(parts, ignore_index=True)
summary = outcome_summary(rows, float(params.level))
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.csv, summary.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, outcome_markdown(summary, dict(params.captions)))
