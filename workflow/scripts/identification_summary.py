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
groups: dict[str, tuple[list, list, list]] = {"machines": ([], [], []), "virtual": ([], [], [])}
for path, entry in zip([*inp.fits, *inp.virtual], params.machines, strict=True):
    with open(path) as f:
        fit = json.load(f)
    if int(fit["system"]) != int(entry["machine"]["id"]):
        raise ValueError(f"identification_summary: the fit {path} is paired with machine "
                         f"{entry['machine']['id']} of {entry['root']}")
    fits, truths, sources = groups["virtual" if entry["root"] == params.virtual_root
                                   else "machines"]
    fits.append(fit)
    truths.append(truth(PlantParams.from_config(entry["machine"]), tuple(fit["parameters"])))
    sources.append(f"{entry['root']}/sys{fit['system']}")
rows = pd.concat([identification_rows(fits, truths, group, sources)
                  for group, (fits, truths, sources) in groups.items()], ignore_index=True)
summary = identification_summary(rows)
failed = [s for _, (fits, _, sources) in groups.items()
          for s, f in zip(sources, fits, strict=True) if not f["success"]]
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
note = (f"\nFits that stopped without meeting least_squares' tolerances: {', '.join(failed)}.\n"
        if failed else "\nEvery fit met least_squares' tolerances.\n")
write_atomic(out.md, identification_markdown(summary) + note)
