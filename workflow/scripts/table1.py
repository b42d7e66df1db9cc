"""Rule table1: Table I from the benchmark and hot-started run files of the validation pairs."""

from hotstart.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.runtime import write_atomic  # noqa: E402
from hotstart.table1 import load_study_runs, markdown, markdown_to_html, table1  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, params.methods)
table = table1(benchmark, hot, paper=params.paper)
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
n_bench = sum(not r["converged"] for r in benchmark.values())
md = markdown(table, n_bench)
write_atomic(out.md, md)
write_atomic(out.html, markdown_to_html(md, "Table I: performance of the hot-starting approaches"))
