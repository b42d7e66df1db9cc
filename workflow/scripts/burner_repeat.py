"""Rule burner_repeat: repeat r of one real machine's burner run (``learning.repeats``)."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import burner_run, default_parameters  # noqa: E402
from hotstart.learning.repeats import repeat_seed  # noqa: E402
from hotstart.study.pairs import make_plant  # noqa: E402

pc, wildcards = snakemake.params.pair, snakemake.wildcards  # noqa: F821
reference = Task.from_dict(snakemake.params.reference_task)  # noqa: F821
control = ControlStep(int(pc["N"]), float(pc["dt"]), int(pc["ilc"]["model_substeps"]),
                      library=snakemake.input.control)  # noqa: F821
p, theta_ref = default_parameters(control, ModelParams.from_dict(pc["model"]), reference)
x = burner_run(make_plant(pc), p, theta_ref, reference,
               repeat_seed(int(pc["seed"]), int(pc["system"]), int(wildcards.repeat)))
table = pd.DataFrame({"k": np.arange(1, x.size + 1), "x_slider": x})
write_atomic(snakemake.output[0], table.to_csv(index=False))  # noqa: F821
