"""Rule train_network_informed: the two-legged network given the identified parameters as extra
inputs, on the consistent simulated set (each machine's own fit) and the real training pairs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.learning.burner_data import holdout_split, load_shards, network_datasets  # noqa: E402
from hotstart.learning.informed import fit_inputs, train_informed  # noqa: E402
from hotstart.learning.network import write_trained  # noqa: E402
from hotstart.learning.training import converged_flags, usable_training_pairs  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
settings = {**params.network, "threads": snakemake.threads}  # noqa: F821
real, train, holdout, counts = network_datasets(
    list(inp.simulated), list(inp.burner), params.systems, params.split, params.tasks,
    inp.dataset, inp.theta_ref, settings)
sim = load_shards(list(inp.simulated))
parts = [dict(np.load(p)) for p in inp.fits]
fits = {k: np.concatenate([p[k] for p in parts]) for k in ("index", "values")}
order = np.argsort(fits["index"])
if not np.array_equal(fits["index"][order], sim["index"]):
    raise ValueError("the simulated set's fits do not cover its samples: rerun identify_simulated")
names = tuple(str(n) for n in parts[0]["names"])
z_sim = (fits["values"][order] - parts[0]["prior_mean"]) / parts[0]["prior_std"]
# The simulated rows of train and holdout, as training_sets takes them (successful label solves,
# the same seeded held-out tenth); checked against the burner runs.
ok = np.flatnonzero(sim["success"])
fit, held = holdout_split(ok.size, float(settings["holdout_fraction"]), int(settings["seed"]))
fit, held = ok[fit], ok[held]
if not (np.array_equal(train["burner"][: fit.size], sim["burner"][fit])
        and np.array_equal(holdout["burner"], sim["burner"][held])):
    raise ValueError("the simulated training rows are not the ones training_sets took")
machine_fits = {}
for path in inp.machine_fits:
    with open(path) as f:
        doc = json.load(f)
    machine_fits[int(doc["system"])] = doc
pairs, _ = usable_training_pairs(
    converged_flags(pd.read_csv(inp.dataset)),
    [(int(d["system"]), int(d["task"])) for d in params.split["train"]])
z_real = fit_inputs([machine_fits[s] for s, _ in pairs], names).reshape(len(pairs), len(names))
train["task"] = np.hstack([train["task"], np.vstack([z_sim[fit], z_real])])
holdout["task"] = np.hstack([holdout["task"], z_sim[held]])
net = train_informed(train, holdout, settings, n=int(params.N))
metrics = {**counts, "fit_inputs": list(names), "holdout_loss": net.curves["holdout_loss"][-1],
           "train_loss": net.curves["train_loss"][-1], "architecture": net.architecture}
write_trained(net, metrics, out.model, out.metrics, out.curves)
