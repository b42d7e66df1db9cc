"""Rule identification_summary: the identified start's fits against the machines' truth."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.plant import PlantParams  # noqa: E402
from hotstart.learning.identify import truth  # noqa: E402
from hotstart.study.reading import (  # noqa: E402
    identification_markdown,
    identification_rows,
    identification_summary,
)

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821


def load(path: str) -> dict:
    with open(path) as f:
        return json.load(f)


fits = [load(p) for p in inp.fits]
truths, sources = [], []
for fit, entry in zip(fits, params.machines, strict=True):
    if int(fit["system"]) != int(entry["machine"]["id"]):
        raise ValueError(f"identification_summary: the fit of system {fit['system']} is paired "
                         f"with machine {entry['machine']['id']} of {entry['root']}")
    truths.append(truth(PlantParams.from_config(entry["machine"]), tuple(fit["parameters"])))
    sources.append(f"{entry['root']}/sys{fit['system']}")
virtual = [load(p) for p in inp.virtual]
rows = pd.concat([
    identification_rows(fits, truths, "machines", sources),
    identification_rows(virtual, [v["truth"] for v in virtual], "virtual",
                        [f"virtual/vm{v['machine']:03d}" for v in virtual]),
], ignore_index=True)
summary = identification_summary(rows)
failed = [s for s, f in zip(sources, fits, strict=True) if not f["success"]] + [
    f"virtual/vm{v['machine']:03d}" for v in virtual if not v["success"]]
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
note = (f"\nFits that stopped without meeting least_squares' tolerances: {', '.join(failed)}.\n"
        if failed else "\nEvery fit met least_squares' tolerances.\n")
write_atomic(out.md, identification_markdown(summary) + note)
