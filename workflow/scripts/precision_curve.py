"""Rule precision_curve: Table I of starts on the segment from converged to benchmark, and of
every method, as points (initial motion, iterations saved)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.runfile import load  # noqa: E402
from hotstart.study.table1 import table1  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark = {pair: load(path) for pair, path in zip(pairs, inp.benchmark, strict=True)}
rows = []
for lam in params.lams:
    method = "oracle" if lam == 0 else f"segment{lam:g}"
    paths = [p for p in inp.segments if f"/hotstart/{method}/" in p]
    t = table1(benchmark, {method: {pair: load(p) for pair, p in zip(pairs, paths, strict=True)}})
    cells = t.set_index(["metric", "system"])["value"]
    rows.append({"kind": "segment", "lam": float(lam), "method": method, "fidelity": "",
                 **{f"{m}{suffix}": cells[(m, scope)] for m in ("iterations_saved",
                                                                 "initial_motion")
                    for scope, suffix in (("pooled", ""), ("average", "_average"))}})
methods = pd.concat([pd.read_csv(inp.table, dtype={"system": str, "fidelity": str}),
                     pd.read_csv(inp.mean, dtype={"system": str}).query("method == 'mean'")])
methods["fidelity"] = methods["fidelity"].fillna("")
for (method, fidelity), block in methods.groupby(["method", "fidelity"], sort=False):
    cells = block.set_index(["metric", "system"])["value"]
    rows.append({"kind": "method", "lam": float("nan"), "method": method, "fidelity": fidelity,
                 **{f"{m}{suffix}": cells[(m, scope)] for m in ("iterations_saved",
                                                                 "initial_motion")
                    for scope, suffix in (("pooled", ""), ("average", "_average"))}})
table = pd.DataFrame(rows)
write_atomic(snakemake.output[0], table.to_csv(index=False, float_format="%.6g"))  # noqa: F821
