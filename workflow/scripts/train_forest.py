"""Rule train_forest: the direct approach's two forests, trained on the real training pairs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import io  # noqa: E402
import json  # noqa: E402

import joblib  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.learning.forest import forest_inputs, train_direct  # noqa: E402
from hotstart.learning.training import (  # noqa: E402
    converged_flags,
    converged_targets,
    pair_records,
    usable_training_pairs,
)

params = snakemake.params  # noqa: F821
table = pd.read_csv(snakemake.input.dataset)  # noqa: F821
pairs, dropped = usable_training_pairs(
    converged_flags(table), [(d["system"], d["task"]) for d in params.split["train"]])
p, theta_ref = converged_targets(table, np.load(snakemake.input.theta_ref), pairs)  # noqa: F821
x = forest_inputs([params.tasks[t - 1] for _, t in pairs], [s for s, _ in pairs])
model = train_direct(x, p, theta_ref, params.forest)
model.info["training_pairs_not_converged"] = pair_records(dropped)
buf = io.BytesIO()
joblib.dump(model, buf)
write_atomic(snakemake.output.model, buf.getvalue())  # noqa: F821
write_atomic(snakemake.output.info, json.dumps(model.info, indent=1) + "\n")  # noqa: F821
