"""Rule unmodelled_misfit: each machine's fit misfit beside what its identified start saves, on
the machines the simulator cannot be."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.identification import measurement_std  # noqa: E402
from hotstart.study.misfit import misfit_markdown, misfit_rows  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
fits = []
for path in inp.fits:
    with open(path) as f:
        fits.append(json.load(f))
keys = [(str(scope), int(j), int(s)) for scope, j, s in params.machines]
sigma = measurement_std(int(params.cpr), float(params.l1))
table = misfit_rows(pd.read_csv(inp.rows), fits, keys, sigma)
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, misfit_markdown(table))
