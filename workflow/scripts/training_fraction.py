"""Rule training_fraction: Table I of the direct and burner-run approaches against the number of
training tasks per training system, on each study's validation pairs and on the systems never
trained on."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import sys  # noqa: E402

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.evidence import t_interval  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
rows = pd.concat([pd.read_csv(p, dtype={"system": str, "fidelity": str}) for p in inp.tables],
                 ignore_index=True)
# The paper's two approaches, the burner-run one at the default fidelity only.
rows = rows[(rows["method"] == "direct")
            | ((rows["method"] == "burner") & (rows["fidelity"] == params.fidelity))]
scopes = {"average": "validation pairs (average)"}
untrained = [str(s) for s in params.untrained]
if len(untrained) == 1:
    scopes[untrained[0]] = f"system {untrained[0]} alone (never trained on)"
else:  # per-system rows cannot be pooled over several held-out systems here
    print(f"{len(untrained)} systems are never trained on: no held-out scope", file=sys.stderr)
validation_pairs = rows[rows["system"] == "average"].groupby("tasks_per_system")["n_pairs"].first()
out = []
for (k, method, metric, system), block in rows.groupby(
        ["tasks_per_system", "method", "metric", "system"], sort=True):
    if system not in scopes:
        continue
    mean, sd, lo, hi = t_interval(block["value"], float(params.level))
    out.append({"tasks_per_system": int(k),
                "fraction": 1 - validation_pairs[k] / int(params.n_pairs),
                "method": method, "metric": metric, "scope": scopes[system], "mean": mean,
                "std": sd, "ci_low": lo, "ci_high": hi,
                "n_splits": int(block["value"].notna().sum()),
                "n_validation_pairs": int(block["n_pairs"].iloc[0]),
                "n_not_converged": int(block["n_not_converged"].sum())})
write_atomic(snakemake.output[0], pd.DataFrame(out).to_csv(index=False, float_format="%.6g"))  # noqa: F821
