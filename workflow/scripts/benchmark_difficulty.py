"""Rule benchmark_difficulty: the benchmark ILC's iterations and first-iteration violation on
the study's machines at each difficulty setting (evidence/difficulty/settings)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.difficulty import benchmark_difficulty, difficulty_markdown  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
tables = {name: pd.read_csv(path)
          for name, path in zip(params.settings, inp.datasets, strict=True)}
table = benchmark_difficulty(tables, int(params.budget), int(params.example_system),
                             int(params.example_task))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
example = f"system {params.example_system}, task {params.example_task:02d}"
write_atomic(out.md, difficulty_markdown(table, int(params.budget), example))
