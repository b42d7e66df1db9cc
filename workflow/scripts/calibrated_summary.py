"""Rule calibrated_summary: Table I at the calibrated difficulty, on the study's machines
beside the paper's values, then over the generated fleets drawn from the calibrated spread."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.credit import over_units  # noqa: E402
from hotstart.study.evidence import summarize, summary_markdown  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821


def read(path: str) -> pd.DataFrame:
    return pd.read_csv(path, dtype={"system": str, "fidelity": str}).fillna({"fidelity": ""})


study = read(inp.study)
parts = [read(path).assign(fleet_seed=int(seed))
         for seed, path in zip(params.seeds, inp.fleets, strict=True)]
rows = pd.concat(parts, ignore_index=True)
write_atomic(out.rows, rows.to_csv(index=False, float_format="%.6g"))
summary = over_units(rows, "fleet", float(params.level))
write_atomic(out.summary, summary.to_csv(index=False, float_format="%.6g"))
own = summarize(study, float(params.level))  # one split: the value, no interval
fleets = summary.rename(columns={"n_fleets": "n_splits"}).assign(paper=float("nan"))
level = float(params.level)
own_md = summary_markdown(own, list(study["system"].unique()), "split", level)
own_md = (own_md.split("\n\nPercent:")[0] + "\n\nPercent, on the config's split (one study, no "
          "interval); the paper's value in brackets.\n")
text = [
    f"## The study's machines at `{params.setting}`\n",
    own_md,
    f"\n## {len(params.seeds)} generated fleets of {params.machines} machines at "
    f"`{params.setting}` (seeds {', '.join(str(s) for s in params.seeds)})\n",
    summary_markdown(fleets, list(rows["system"].unique()), "fleet", level),
    "\nOver fleets the machines (drawn from the calibrated spread), the split, the network seed "
    "and the simulator seed vary together; the simulator's priors are the calibrated setting's "
    "in every fleet.\n",
]
write_atomic(out.md, "\n".join(text))
