"""Rule learning_curve: held-out loss of the network against the number of simulated samples."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import sys  # noqa: E402

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.learning.burner_data import network_datasets, subsample  # noqa: E402
from hotstart.learning.network import train_network  # noqa: E402

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
settings = {**params.network, "threads": snakemake.threads}  # noqa: F821
real, train, holdout, counts = network_datasets(
    list(inp.simulated), list(inp.burner), params.systems, params.split, params.tasks,
    inp.dataset, inp.theta_ref, settings)
rows = []
n_sim, n_real = counts["simulated_train"], counts["real_train"]
for fraction in params.fractions:
    keep = max(1, int(round(fraction * n_sim)))
    # The same number of optimizer steps for every size, so only the data differ.
    epochs = int(round(int(settings["epochs"]) * (n_sim + n_real) / (keep + n_real)))
    net = train_network(subsample(train, n_real, keep, int(settings["seed"])), holdout,
                        {**settings, "epochs": epochs}, n=int(params.N))
    rows.append({"simulated_train": keep, "epochs": epochs,
                 "holdout_loss": net.curves["holdout_loss"][-1],
                 "best_holdout_loss": min(net.curves["holdout_loss"]),
                 "real_train_loss": net.loss(real["burner"], real["task"], real["p"],
                                             real["theta"])})
    print(rows[-1], file=sys.stderr, flush=True)
table = pd.DataFrame(rows)
write_atomic(out.csv, table.to_csv(index=False))
