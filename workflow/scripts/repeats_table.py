"""Rule repeats_table: the identified start from k averaged burner runs against one run, the
twin, the oracle and true_model (trials to converge, the last J and nu), and the fits' errors."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.plant import PlantParams  # noqa: E402
from hotstart.learning.identify import truth  # noqa: E402
from hotstart.study.outcome import outcome_markdown, outcome_summary, scope_rows  # noqa: E402
from hotstart.study.repeats import fit_markdown, fit_rows, fit_summary  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
rows = scope_rows(list(params.scopes), inp)
summary = outcome_summary(rows, float(params.level))
fits, truths = [], []
for path, (_, root, _, machine) in zip(inp.fits, params.fits, strict=True):
    with open(path) as f:
        fits.append(json.load(f))
    if int(fits[-1]["system"]) != int(machine["id"]):
        raise ValueError(f"repeats_table: the fit {path} is paired with machine {machine['id']} "
                         f"of {root}")
    truths.append(truth(PlantParams.from_config(machine), tuple(fits[-1]["parameters"])))
table = fit_rows(fits, truths, [e[0] for e in params.fits], [e[2] for e in params.fits],
                 [f"{e[1]}/sys{e[3]['id']}" for e in params.fits], float(params.rounding_std))
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.csv, summary.to_csv(index=False, float_format="%.6g"))
write_atomic(out.fits, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, outcome_markdown(summary, dict(params.captions)) + "\n"
             + fit_markdown(fit_summary(table)))
