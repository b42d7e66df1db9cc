"""Rule identify: one machine's parameters fitted to its burner run (the ``identified`` start)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.identify import fit_burner_run  # noqa: E402

inp, config = snakemake.input, snakemake.params.config  # noqa: F821
control = ControlStep(int(config["N"]), float(config["dt"]), int(config["ilc"]["model_substeps"]),
                      library=inp.control)
default = default_parameters(control, ModelParams.from_dict(config["model"]),
                             Task.from_dict(config["example_task"]))
rollouts = {Path(f).stem.removeprefix("rollout_"): f for f in inp.rollouts}
sensitivities = {Path(f).stem.removeprefix("sensitivity_"): f for f in inp.sensitivities}
measured = pd.read_csv(inp.burner)["x_slider"].to_numpy()
fit = fit_burner_run(config, measured, default, rollouts, sensitivities)
print(f"system {snakemake.wildcards.system}: delay {fit.delay_ticks} ticks, "  # noqa: F821
      f"{fit.evaluations} runs, {fit.jacobians} Jacobians, {fit.status}", file=sys.stderr)
doc = {"system": int(snakemake.wildcards.system), **fit.to_dict()}  # noqa: F821
write_atomic(snakemake.output[0], json.dumps(doc, indent=1) + "\n")  # noqa: F821
