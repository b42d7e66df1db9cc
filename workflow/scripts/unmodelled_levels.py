"""Rule unmodelled_levels: the levels of each kind of unmodelled dynamics, picked by the
config's rule (evidence/unmodelled) from the candidates' benchmark runs alone; a config whose
`chosen` differs from the pick is refused."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.difficulty import (  # noqa: E402
    benchmark_difficulty,
    check_levels,
    structure_levels,
    structure_markdown,
)

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
names = [n for kind in params.candidates.values() for n in kind]
tables = {name: pd.read_csv(path) for name, path in zip(names, inp.datasets, strict=True)}
summary = benchmark_difficulty(tables, int(params.budget), int(params.example_system),
                               int(params.example_task))
table = structure_levels(summary, dict(params.candidates))
chosen = list(params.chosen) or None
check_levels(chosen, list(table.loc[table["pick"], "setting"]))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, structure_markdown(table, chosen))
