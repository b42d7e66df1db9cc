"""Rule fig_gap: the gap figure, every start over the splits and over the fleets."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.study.figures import save_figure  # noqa: E402
from hotstart.study.gap_figure import gap_figure  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
tables = {"over splits": pd.read_csv(inp.splits, dtype={"system": str}),
          "over fleets": pd.read_csv(inp.fleets, dtype={"system": str})}
fig = gap_figure(tables, list(params.methods), params.reference, str(params.scope))
save_figure(fig, *snakemake.output)  # noqa: F821
