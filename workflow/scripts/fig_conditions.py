"""Rule fig_conditions: the finding in one figure, each start's saving under each condition."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.study.conditions import conditions_figure  # noqa: E402
from hotstart.study.figures import save_figure  # noqa: E402

params = snakemake.params  # noqa: F821
summary = pd.read_csv(snakemake.input.csv)  # noqa: F821
fig = conditions_figure(summary, list(params.conditions), dict(params.labels))
save_figure(fig, *snakemake.output)  # noqa: F821
