"""Rule simulate: one shard of the randomized simulated set of the burner-run approach."""

from hotstart.base.runtime import limit_threads, redirect_log

redirect_log(snakemake.log[0])  # noqa: F821
limit_threads(snakemake.threads)  # noqa: F821

import io  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from hotstart.base.runtime import write_atomic  # noqa: E402
from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.simulator import priors, shard_indices, simulate_samples  # noqa: E402

config = snakemake.params.config  # noqa: F821
n, dt = int(config["N"]), float(config["dt"])
sim = config["simulator"]
default_step = ControlStep(n, dt, int(config["ilc"]["model_substeps"]),
                           library=snakemake.input.control)  # noqa: F821
if sim["fidelity"] == "consistent":  # labels on each machine's model with its drive
    label_step = DriveControlStep(
        n, dt, int(sim["ocp_substeps"]), library=snakemake.input.label,  # noqa: F821
        delay_ticks=int(priors(sim)["delay_ticks"]),
        ticks_per_sample=int(config["simulation"]["ticks_per_sample"]))
else:
    label_step = ControlStep(n, dt, int(sim["ocp_substeps"]), library=snakemake.input.label)  # noqa: F821
default = default_parameters(default_step, ModelParams.from_dict(config["model"]),
                             Task.from_dict(config["example_task"]))
indices = shard_indices(int(sim["samples"]), int(sim["shards"]),
                        int(snakemake.wildcards.shard))  # noqa: F821
rollouts = {Path(f).stem.removeprefix("rollout_"): f for f in snakemake.input.rollouts}  # noqa: F821
arrays = simulate_samples(config, indices, label_step, default, rollouts)
failed = int((~arrays["success"]).sum())
print(f"shard {snakemake.wildcards.shard}: {len(indices)} samples, {failed} failed label solves",  # noqa: F821
      file=sys.stderr)
buf = io.BytesIO()
np.savez(buf, **arrays)
write_atomic(snakemake.output[0], buf.getvalue())  # noqa: F821
