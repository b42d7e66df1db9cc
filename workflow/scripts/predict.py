"""Rule predict: one method's hot-start (p, theta_ref) for every pair it covers."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.study import predict  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
method = snakemake.wildcards.method  # noqa: F821
pairs = [(int(s), int(t)) for s, t in params.pairs]
train = [(d["system"], d["task"]) for d in params.split["train"]]
if method == "direct":
    import joblib

    doc = predict.predict_direct(joblib.load(inp.model), pairs, params.tasks)
elif method.startswith("burner"):
    import torch

    from hotstart.learning.burner_data import load_burner_runs
    from hotstart.learning.network import TrainedNetwork

    torch.set_num_threads(snakemake.threads)  # noqa: F821
    net = TrainedNetwork.from_state(torch.load(inp.model, weights_only=True))
    burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
    doc = {**predict.predict_burner(net, burners, pairs, params.tasks), "method": method}
elif method.startswith("segment"):
    from hotstart.study.runfile import load

    runs = [load(path) for path in inp.benchmark]
    first = (np.array([r["p"][0] for r in runs]), np.array([r["theta_ref"][0] for r in runs]))
    last = (np.array([r["p"][-1] for r in runs]), np.array([r["theta_ref"][-1] for r in runs]))
    if [(r["system"], r["task"]) for r in runs] != pairs:
        raise ValueError("segment predictions: the benchmark runs are not the validation pairs")
    doc = predict.predict_segment(method, first, last, pairs, float(method.removeprefix("segment")))
elif method in ("mean", "copy", "oracle"):
    from hotstart.learning.training import converged_targets

    table, refs = pd.read_csv(inp.dataset), np.load(inp.theta_ref)
    if method == "oracle":
        doc = predict.predict_oracle(*converged_targets(table, refs, pairs, False), pairs)
    elif method == "copy":
        doc = predict.predict_copy(*converged_targets(table, refs, train), train, pairs,
                                   params.tasks)
    else:
        doc = predict.predict_mean(*converged_targets(table, refs, train), pairs)
else:
    raise ValueError(f"unknown hot-start method {method!r}")
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
