"""Rule hybrid_table: Table I of methods, their hybrid starts and the oracle (default split)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.table1 import load_study_runs, table1  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, params.methods)
table = table1(benchmark, hot, paper=params.paper)
write_atomic(snakemake.output[0], table.to_csv(index=False, float_format="%.6g"))  # noqa: F821
