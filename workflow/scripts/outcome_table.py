"""Rules twin_table and unmodelled_table: what each start's runs reach against the benchmark
(trials to converge, the last J and nu), per scope of the rule's params."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.outcome import outcome_markdown, outcome_summary, scope_rows  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
rows = scope_rows(list(params.scopes), inp)
summary = outcome_summary(rows, float(params.level))
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.csv, summary.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, outcome_markdown(summary, dict(params.captions)))
