"""Rule predict: one method's hot-start (p, theta_ref) for every validation pair."""

from hotstart.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart import predict  # noqa: E402
from hotstart.runtime import write_atomic  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
method = snakemake.wildcards.method  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["validation"]]
if method == "direct":
    import joblib

    doc = predict.predict_direct(joblib.load(inp.model), pairs, params.tasks)
elif method == "burner":
    import torch

    from hotstart.burner_data import load_burner_runs
    from hotstart.network import TrainedNetwork

    torch.set_num_threads(snakemake.threads)  # noqa: F821
    net = TrainedNetwork.from_state(torch.load(inp.model, weights_only=True))
    burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
    doc = predict.predict_burner(net, burners, pairs, params.tasks)
elif method == "mean":
    from hotstart.training import converged_targets

    train = [(d["system"], d["task"]) for d in params.split["train"]]
    p, theta = converged_targets(pd.read_csv(inp.dataset), np.load(inp.theta_ref), train)
    doc = predict.predict_mean(p, theta, pairs)
else:
    raise ValueError(f"unknown hot-start method {method!r}")
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
