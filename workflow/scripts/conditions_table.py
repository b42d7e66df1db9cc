"""Rule conditions_table: the finding in one table, each start's iterations saved under each
condition, on the study's machines and over fleets, with its paired differences."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.conditions import condition_summary, conditions_markdown  # noqa: E402
from hotstart.study.outcome import scope_rows  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
rows = scope_rows(list(params.scopes), inp)
conditions, references = list(params.conditions), list(params.references)
summary = condition_summary(rows, conditions, references, float(params.level))
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.csv, summary.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, conditions_markdown(summary, conditions, references, dict(params.labels),
                                         float(params.level)))
