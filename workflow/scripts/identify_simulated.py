"""Rule identify_simulated: every simulated machine of a shard identified from its burner run, as
``identified`` reads a real machine (at the simulator's one delay), for the informed network."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import copy  # noqa: E402
import io  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.identify import fit_burner_run  # noqa: E402
from hotstart.learning.simulator import priors  # noqa: E402

inp, config = snakemake.input, copy.deepcopy(snakemake.params.config)  # noqa: F821
delay = int(priors({**config["simulator"], "fidelity": "consistent"})["delay_ticks"])
# The consistent simulator draws one delay: the fit tries that one (on the real machines it
# tries the whole range and finds it).
config["evidence"]["reading"]["identification"]["delay_ticks"] = [delay, delay]
control = ControlStep(int(config["N"]), float(config["dt"]), int(config["ilc"]["model_substeps"]),
                      library=inp.control)
default = default_parameters(control, ModelParams.from_dict(config["model"]),
                             Task.from_dict(config["example_task"]))
rollouts = {Path(f).stem.removeprefix("rollout_"): f for f in inp.rollouts}
sensitivities = {Path(f).stem.removeprefix("sensitivity_"): f for f in inp.sensitivities}
shard = np.load(inp.shard)
values, objective, success, names = [], [], [], None
for i, run in zip(shard["index"], shard["burner"], strict=True):
    fit = fit_burner_run(config, run, default, rollouts, sensitivities)
    names = fit.names
    values.append(fit.values)
    objective.append(fit.objective[delay])
    success.append(fit.success)
    print(f"sample {int(i)}: {fit.evaluations} runs, {fit.jacobians} Jacobians, {fit.status}",
          file=sys.stderr)
buf = io.BytesIO()
np.savez(buf, index=shard["index"], values=np.array(values), names=np.array(names),
         prior_mean=fit.prior_mean, prior_std=fit.prior_std, objective=np.array(objective),
         success=np.array(success), delay_ticks=delay)
write_atomic(snakemake.output[0], buf.getvalue())  # noqa: F821
