"""Rule fleets_summary: Table I over generated fleets never seen: every fleet's rows, then the
mean, standard deviation and Student-t interval over the fleets per method and system."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import over_units  # noqa: E402
from hotstart.study.evidence import summary_markdown  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
parts = []
for seed, path in zip(params.seeds, inp.tables, strict=True):
    rows = pd.read_csv(path, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})
    rows.insert(0, "fleet_seed", int(seed))
    parts.append(rows)
rows = pd.concat(parts, ignore_index=True)
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
summary = over_units(rows, "fleet", float(params.level)).rename(columns={"n_fleets": "n_splits"})
summary["paper"] = np.nan
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
md = summary_markdown(summary, list(rows["system"].unique()), "fleet", float(params.level))
write_atomic(out.md, md + f"\nFleets: {len(params.seeds)} generated fleets of "
             f"{params.machines} machines (seeds {', '.join(str(s) for s in params.seeds)}); "
             "each with its own split, network seed and simulator seed.\n")
