"""Rule diagnostics: prediction errors and hot-start outcomes per method and validation pair."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.diagnostics import (  # noqa: E402
    benchmark_predictions,
    diagnostics_table,
    prediction_rows,
)
from hotstart.study.runfile import load  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
benchmark = {pair: load(path) for pair, path in zip(pairs, inp.benchmark, strict=True)}
table = pd.read_csv(inp.dataset)
converged_p = {(int(r.system), int(r.task)): r[["p1", "p2", "p3", "p4"]].to_numpy(dtype=float)
               for _, r in table.iterrows()}
rows = prediction_rows(benchmark_predictions(benchmark), benchmark, benchmark, converged_p)
for method, pred_path in zip(params.methods, inp.predictions, strict=True):
    paths = [p for p in inp.hotstart if f"/hotstart/{method}/" in p]
    hot = {pair: load(path) for pair, path in zip(pairs, paths, strict=True)}
    rows += prediction_rows(load(pred_path), hot, benchmark, converged_p)
write_atomic(snakemake.output[0], diagnostics_table(rows).to_csv(index=False, float_format="%.6g"))  # noqa: F821
