"""Rule virtual_validation: every start on the held-out virtual machines."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.reading import virtual_markdown, virtual_summary  # noqa: E402
from hotstart.study.table1 import load_study_runs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(int(s), int(t)) for s, t in params.pairs]
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, params.methods)
predictions = {}
for method, path in zip(params.methods, inp.predictions, strict=True):
    with open(path) as f:
        predictions[method] = json.load(f)
boot = params.bootstrap
summary = virtual_summary(benchmark, hot, predictions, params.reference, params.network,
                          int(boot["samples"]), int(boot["seed"]), float(boot["level"]))
write_atomic(out.csv, summary.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, virtual_markdown(summary, params.network))
