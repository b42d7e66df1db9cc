"""Rule identify_virtual: a held-out virtual machine's burner run, its fit and its truth."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import json  # noqa: E402
from pathlib import Path  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.identify import (  # noqa: E402
    fit_burner_run,
    truth,
    virtual_burner_run,
    virtual_machine,
)

inp, config = snakemake.input, snakemake.params.config  # noqa: F821
index = int(snakemake.wildcards.index)  # noqa: F821
control = ControlStep(int(config["N"]), float(config["dt"]), int(config["ilc"]["model_substeps"]),
                      library=inp.control)
default = default_parameters(control, ModelParams.from_dict(config["model"]),
                             Task.from_dict(config["example_task"]))
rollouts = {Path(f).stem.removeprefix("rollout_"): f for f in inp.rollouts}
machine = virtual_machine(config, index)
fit = fit_burner_run(config, virtual_burner_run(config, machine, default, rollouts), default,
                     rollouts)
doc = {"machine": index, **fit.to_dict(), "truth": truth(machine, fit.names)}
write_atomic(snakemake.output[0], json.dumps(doc, indent=1) + "\n")  # noqa: F821
