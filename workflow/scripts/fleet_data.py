"""Rule fleet_data: what the fleet's real pairs add to the consistent network under the default
prior and under wrong priors, beside identified and drive_model (default split)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study.fleet_data import fleet_data_markdown, fleet_data_table  # noqa: E402
from hotstart.study.table1 import load_study_runs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
pairs = [(int(s), int(t)) for s, t in params.pairs]
methods = list(dict.fromkeys(m for s in params.settings
                             for m in (*s["network"], s["sim_only"], s["identified"], s["drive"])))
benchmark, hot = load_study_runs(pairs, inp.benchmark, inp.hotstart, methods)
epochs = {}
for setting, path in zip(params.settings, inp.fine_tuned, strict=True):
    with open(path) as f:
        epochs[setting["name"]] = int(json.load(f)["epochs"])
boot = params.bootstrap
table = fleet_data_table(benchmark, hot, params.settings, [float(w) for w in params.weights],
                         epochs, int(boot["samples"]), int(boot["seed"]), float(boot["level"]))
write_atomic(out.csv, table.to_csv(index=False, float_format="%.6g"))
write_atomic(out.md, fleet_data_markdown(table))
