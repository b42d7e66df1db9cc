"""Rule train_network: the two-legged network on the simulated set and the real training pairs."""

from hotstart.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import io  # noqa: E402
import json  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import torch  # noqa: E402

from hotstart import figures  # noqa: E402
from hotstart.burner_data import load_burner_runs, load_shards, training_sets  # noqa: E402
from hotstart.network import train_network  # noqa: E402
from hotstart.runtime import write_atomic  # noqa: E402
from hotstart.training import converged_targets  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
settings = {**params.network, "threads": snakemake.threads}  # noqa: F821
pairs = [(d["system"], d["task"]) for d in params.split["train"]]
burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
p, theta = converged_targets(pd.read_csv(inp.dataset), np.load(inp.theta_ref), pairs)
real = {"burner": np.array([burners[s] for s, _ in pairs]),
        "task": np.array([[params.tasks[t - 1][k] for k in ("x_min", "k_left", "k_right")]
                          for _, t in pairs], dtype=float),
        "p": p, "theta": theta}
sim = load_shards(list(inp.simulated))
train, holdout, counts = training_sets(sim, real, settings)
net = train_network(train, holdout, settings, n=int(params.N))

rng = np.random.default_rng(np.random.SeedSequence([int(settings["seed"]), 2]))
shuffled = rng.permutation(len(holdout["burner"]))
metrics = {
    **counts,
    "holdout_loss": net.curves["holdout_loss"][-1],
    "holdout_loss_burner_shuffled": net.loss(holdout["burner"][shuffled], holdout["task"],
                                             holdout["p"], holdout["theta"]),
    "real_train_loss": net.loss(real["burner"], real["task"], real["p"], real["theta"]),
    "train_loss": net.curves["train_loss"][-1],
    "architecture": net.architecture,
}
buf = io.BytesIO()
torch.save(net.state(), buf)
write_atomic(out.model, buf.getvalue())
curves = pd.DataFrame({"epoch": np.arange(1, len(net.curves["train_loss"]) + 1), **net.curves})
write_atomic(out.curves, curves.to_csv(index=False))
write_atomic(out.metrics, json.dumps(metrics, indent=1) + "\n")
figures.save_figure(figures.loss_curves(curves, metrics), out.png, out.pdf)
