"""Rule gap_table: how far each start is from true_model and from the consistent network."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.reading import gap_markdown, gap_table  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
unit = "split" if snakemake.wildcards.unit == "splits" else "fleet"  # noqa: F821
rows = pd.concat([pd.read_csv(p, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})
                  for p in inp.tables], ignore_index=True)
rows["method"] = [m if not f else f"{m}/{f}" for m, f in zip(rows["method"], rows["fidelity"],
                                                            strict=True)]
if unit == "fleet":  # a fleet's own split seed is its fleet seed
    rows = rows.rename(columns={"split_seed": "fleet"})
else:
    rows = rows.rename(columns={"split_seed": "split"})
table = gap_table(rows, unit, list(params.methods), params.reference, params.network,
                  float(params.level))
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, gap_markdown(table, list(params.scopes), params.reference, params.network,
                                  params.covers))
