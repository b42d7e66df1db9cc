"""Rule fine_tune_network: the network of the simulated set alone, fine-tuned on the real pairs."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import sys  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import torch  # noqa: E402

from hotstart.learning.burner_data import load_burner_runs, real_training_pairs  # noqa: E402
from hotstart.learning.fine_tune import fine_tune  # noqa: E402
from hotstart.learning.network import TrainedNetwork, write_trained  # noqa: E402
from hotstart.learning.training import (  # noqa: E402
    converged_flags,
    pair_records,
    usable_training_pairs,
)

inp, out, params = snakemake.input, snakemake.output, snakemake.params  # noqa: F821
torch.set_num_threads(int(snakemake.threads))  # noqa: F821
table = pd.read_csv(inp.dataset)
pairs, dropped = usable_training_pairs(
    converged_flags(table), [(int(d["system"]), int(d["task"])) for d in params.split["train"]])
burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
real = real_training_pairs(pairs, burners, params.tasks, table, np.load(inp.theta_ref))
base = TrainedNetwork.from_state(torch.load(inp.model, weights_only=True))
net, record = fine_tune(base, real, np.array([s for s, _ in pairs]), params.fine_tune)
print(f"fine-tuned {record['epochs']} of at most {record['max_epochs']} epochs on "
      f"{record['real_pairs']} real pairs", file=sys.stderr)
record["real_not_converged"] = pair_records(dropped)
write_trained(net, record, out.model, out.metrics)
