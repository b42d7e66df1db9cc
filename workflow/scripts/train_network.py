"""Rule train_network: the two-legged network on the simulated set and the real training pairs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821


import numpy as np  # noqa: E402

from hotstart.learning.burner_data import (  # noqa: E402
    burner_gap,
    load_burner_runs,
    network_datasets,
)
from hotstart.learning.network import train_network, write_trained  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
settings = {**params.network, "threads": snakemake.threads}  # noqa: F821
real, train, holdout, counts = network_datasets(
    list(inp.simulated), list(inp.burner), params.systems, params.split, params.tasks,
    inp.dataset, inp.theta_ref, settings)
net = train_network(train, holdout, settings, n=int(params.N))

rng = np.random.default_rng(np.random.SeedSequence([int(settings["seed"]), 2]))
shuffled = rng.permutation(len(holdout["burner"]))
metrics = {
    **counts,
    "holdout_loss": net.curves["holdout_loss"][-1],
    "holdout_loss_burner_shuffled": net.loss(holdout["burner"][shuffled], holdout["task"],
                                             holdout["p"], holdout["theta"]),
    "real_train_loss": net.loss(real["burner"], real["task"], real["p"], real["theta"])
    if len(real["p"]) else None,
    "train_loss": net.curves["train_loss"][-1],
    "architecture": net.architecture,
    "burner_runs": burner_gap(load_burner_runs(dict(zip(params.systems, inp.burner, strict=True))),
                              train["burner"][: counts["simulated_train"]]),
}
write_trained(net, metrics, out.model, out.metrics, out.curves)
