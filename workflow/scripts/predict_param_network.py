"""Rule predict_param_network: the physics head's start, the consistent labels' control step on
each machine as the parameter network reads its burner run."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

import torch  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.learning.burner_data import load_burner_runs  # noqa: E402
from hotstart.learning.identify import identification_template  # noqa: E402
from hotstart.learning.param_network import TrainedParamNet, parameter_values  # noqa: E402
from hotstart.study.predict import predict_true_model  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
torch.set_num_threads(int(snakemake.threads))  # noqa: F821
config = params.config
model = ModelParams.from_dict(config["model"])
sim = {**config["simulator"], "fidelity": "consistent"}
net = TrainedParamNet.from_state(torch.load(inp.model, weights_only=True))
burners = load_burner_runs(dict(zip(params.systems, inp.burner, strict=True)))
template = identification_template(sim, model)
machines = {s: net.machine(run, template) for s, run in burners.items()}
steps = {net.delay_ticks: DriveControlStep(
    int(config["N"]), float(config["dt"]), int(config["simulator"]["ocp_substeps"]),
    library=inp.drive, delay_ticks=net.delay_ticks,
    ticks_per_sample=int(config["simulation"]["ticks_per_sample"]))}
pairs = [(int(s), int(t)) for s, t in params.pairs]
geometry = (model.l1, model.l2)  # the slider the rig measures: the encoder through P-hat
doc = {**predict_true_model(steps, machines, pairs, params.tasks, geometry),
       "method": "param_network" + snakemake.wildcards.prior,  # noqa: F821
       "read": {str(s): dict(zip(net.prior.names, parameter_values(m, net.prior.names).tolist(),
                                 strict=True)) for s, m in sorted(machines.items())}}
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
