"""Rule predict_identified: the identified start (or identified-{prior}), the consistent labels'
control step on each machine as the fit of its burner run reads it (``true_model`` on the fitted
machine)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.learning.identify import fitted_machine  # noqa: E402
from hotstart.study.predict import predict_true_model  # noqa: E402

inp, params = snakemake.input, snakemake.params  # noqa: F821
config = params.config
model = ModelParams.from_dict(config["model"])
geometry = (model.l1, model.l2)  # the slider the rig measures: the encoder through P-hat
steps = {int(d): DriveControlStep(int(config["N"]), float(config["dt"]),
                                  int(config["simulator"]["ocp_substeps"]), library=lib,
                                  delay_ticks=int(d),
                                  ticks_per_sample=int(config["simulation"]["ticks_per_sample"]))
         for d, lib in zip(params.delays, inp.drive, strict=True)}
machines = {}
for path in inp.fits:
    with open(path) as f:
        fit = json.load(f)
    machines[int(fit["system"])] = fitted_machine(config["simulator"], model, fit)
pairs = [(int(s), int(t)) for s, t in params.pairs]
doc = {**predict_true_model(steps, machines, pairs, params.tasks, geometry),
       "method": snakemake.wildcards.fit}  # noqa: F821
write_atomic(snakemake.output[0], json.dumps(doc) + "\n")  # noqa: F821
