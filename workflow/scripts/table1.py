"""Rule table1: Table I from the benchmark and hot-started run files of the validation pairs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.table1 import (  # noqa: E402
    load_study_runs,
    markdown,
    markdown_to_html,
    markdown_to_rst,
    table1,
)

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, params.methods)
table = table1(benchmark, hot, paper=params.paper)
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
n_bench = sum(not r["converged"] for r in benchmark.values())
md = markdown(table, n_bench)
write_atomic(out.md, md)
title = "Table I: performance of the hot-starting approaches"
write_atomic(out.html, markdown_to_html(md, title))
write_atomic(out.rst, markdown_to_rst(md, title))
