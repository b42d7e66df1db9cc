"""Rule predict_informed: the informed network's start, from each machine's burner run, the task
and the machine's identified parameters."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import numpy as np  # noqa: E402
import torch  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.learning.burner_data import load_burner_runs  # noqa: E402
from hotstart.learning.informed import InformedNetwork, fit_inputs  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
torch.set_num_threads(int(snakemake.threads))  # noqa: F821
state = torch.load(inp.model, weights_only=True)
net = InformedNetwork.from_state(state)
with open(inp.metrics) as f:
    names = tuple(json.load(f)["fit_inputs"])
burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
fits = {}
for path in inp.fits:
    with open(path) as f:
        doc = json.load(f)
    fits[int(doc["system"])] = doc
pairs = [(int(s), int(t)) for s, t in params.pairs]
task = np.array([[params.tasks[t - 1][k] for k in ("x_min", "k_left", "k_right")]
                 for _, t in pairs], dtype=float)
z = fit_inputs([fits[s] for s, _ in pairs], names)
p, theta = net.predict(np.array([burners[s] for s, _ in pairs]), np.hstack([task, z]))
doc = {"method": snakemake.wildcards.method, "pairs": [  # noqa: F821
    {"system": s, "task": t, "p": [float(v) for v in p[i]],
     "theta_ref": [float(v) for v in theta[i]]} for i, (s, t) in enumerate(pairs)]}
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
