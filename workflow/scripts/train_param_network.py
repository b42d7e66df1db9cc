"""Rule train_param_network: the network that reads a machine's parameters from its burner run,
trained on the consistent simulated set (where the parameters are known)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821


import numpy as np  # noqa: E402

from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.learning.burner_data import holdout_split, load_shards  # noqa: E402
from hotstart.learning.identify import identification_prior  # noqa: E402
from hotstart.learning.network import write_trained  # noqa: E402
from hotstart.learning.param_network import (  # noqa: E402
    holdout_errors,
    parameter_values,
    replay_machines,
    train_param_network,
)
from hotstart.learning.simulator import PERTURBED, priors  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
config, settings = params.config, {**params.network, "threads": snakemake.threads}  # noqa: F821
sim = {**config["simulator"], "fidelity": "consistent"}
nominal = ModelParams.from_dict(config["model"])
tick = float(config["dt"]) / int(config["simulation"]["ticks_per_sample"])
substeps = int(config["simulation"]["substeps_per_tick"])
prior = identification_prior(sim, nominal, tick, substeps,
                             float(config["evidence"]["reading"]["identification"]["sigmas"]))
data = load_shards(list(inp.simulated))
machines = replay_machines(sim, nominal, data["index"], tick, substeps)
stored = [*PERTURBED, "tau_c", "f_c"]
replayed = np.array([parameter_values(m, tuple(stored)) for m in machines])
if not np.allclose(replayed, data["params"], rtol=1e-12, atol=0.0):
    bad = int(np.flatnonzero(~np.isclose(replayed, data["params"], rtol=1e-12,
                                         atol=0.0).all(axis=1))[0])
    raise ValueError(f"simulated sample {int(data['index'][bad])}: its machine drawn again "
                     "differs from the stored parameters (the simulator's draws changed?)")
values = np.array([parameter_values(m, prior.names) for m in machines])
fit, held = holdout_split(len(values), float(settings["holdout_fraction"]), int(settings["seed"]))
net = train_param_network(data["burner"][fit], values[fit],
                          (data["burner"][held], values[held]), prior,
                          int(priors(sim)["delay_ticks"]), settings)
metrics = {"samples": len(values), "train": int(fit.size), "holdout": int(held.size),
           "holdout_loss": net.curves["holdout_loss"][-1],
           "train_loss": net.curves["train_loss"][-1], "architecture": net.architecture,
           "parameters": holdout_errors(net, data["burner"][held], values[held])}
write_trained(net, metrics, out.model, out.metrics, out.curves)
