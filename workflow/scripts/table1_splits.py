"""Rule table1_splits: Table I over the evidence splits, with Student-t intervals."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.evidence import summarize, summary_markdown  # noqa: E402
from hotstart.study.table1 import markdown_to_html, markdown_to_rst  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
rows = pd.concat([pd.read_csv(p, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})
                  for p in inp.tables], ignore_index=True)
summary = summarize(rows, float(params.level))
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
md = summary_markdown(summary, list(rows["system"].unique()), "split", float(params.level))
write_atomic(out.md, md)
write_atomic(out.html, markdown_to_html(md, "Table I over the evidence splits"))
write_atomic(out.rst, markdown_to_rst(md, "Table I over the evidence splits"))
