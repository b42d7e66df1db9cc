"""Rule fig_difficulty: Table I along the difficulty as a figure, PNG and PDF."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.study.along import savings_figure  # noqa: E402
from hotstart.study.figures import save_figure  # noqa: E402

params, inp = snakemake.params, snakemake.input  # noqa: F821
table = pd.read_csv(inp.table, dtype={"fidelity": str}).fillna({"fidelity": ""})
save_figure(savings_figure(table, params.calibrated, float(params.level)),
            *snakemake.output)  # noqa: F821
