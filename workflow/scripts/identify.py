"""Rule identify: one machine's parameters fitted to its burner run (the ``identified`` start)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.identify import fit_burner_run, rounding_std  # noqa: E402
from hotstart.learning.repeats import averaged  # noqa: E402

inp, config = snakemake.input, snakemake.params.config  # noqa: F821
control = ControlStep(int(config["N"]), float(config["dt"]), int(config["ilc"]["model_substeps"]),
                      library=inp.control)
default = default_parameters(control, ModelParams.from_dict(config["model"]),
                             Task.from_dict(config["example_task"]))
rollouts = {Path(f).stem.removeprefix("rollout_"): f for f in inp.rollouts}
sensitivities = {Path(f).stem.removeprefix("sensitivity_"): f for f in inp.sensitivities}
# The burner run, and for identified_k{k} its repeats: averaged, the fit weighted by their spread.
files = [inp.burner] if isinstance(inp.burner, str) else list(inp.burner)
runs = [pd.read_csv(f)["x_slider"].to_numpy() for f in files]
measured, noise_std, spread = averaged(np.vstack(runs), rounding_std(config))
fit = fit_burner_run(config, measured, default, rollouts, sensitivities,
                     noise_std=noise_std if len(runs) > 1 else None)
print(f"system {snakemake.wildcards.system}: delay {fit.delay_ticks} ticks, "  # noqa: F821
      f"{fit.evaluations} runs, {fit.jacobians} Jacobians, {fit.status}", file=sys.stderr)
doc = {"system": int(snakemake.wildcards.system), **fit.to_dict()}  # noqa: F821
if len(runs) > 1:  # the error the fit weighted by, and what it is made of
    doc.update(repeats=len(runs), noise_std=noise_std, spread_std=spread,
               rounding_std=rounding_std(config))
write_atomic(snakemake.output[0], json.dumps(doc, indent=1) + "\n")  # noqa: F821
