"""The burner run (Sec. IV-C): a machine's response to fixed default control parameters.

The default parameters are the same for every machine: the benchmark initialization (control step
on P-hat, alpha = 0) of one fixed reference task. Applied in closed loop with the machine's PID,
as every ILC experiment is, the measured x_slider (N samples) is the burner run B_m.
"""

from __future__ import annotations

import numpy as np

from ..control.model import ModelParams
from ..control.ocp import ControlStep
from ..control.plant import Plant
from ..control.tasks import Task, tau_from_p


def default_parameters(control: ControlStep, model: ModelParams,
                       reference_task: Task) -> tuple[np.ndarray, np.ndarray]:
    """(p, theta_ref) of the benchmark initialization of ``reference_task``; raises if it fails."""
    sol = control.solve(reference_task, model)
    if not sol.info.success:
        raise RuntimeError(f"burner-run default parameters: control step failed ({sol.info})")
    return sol.p, sol.theta_ref


def burner_run(plant: Plant, p: np.ndarray, theta_ref: np.ndarray, reference_task: Task,
               seed: list[int] | None = None) -> np.ndarray:
    """B_m: the measured x_slider of ``plant`` under the default parameters (p, theta_ref);
    ``seed``: the trial's seed (``Plant.run``)."""
    tau_ff = tau_from_p(p, reference_task, plant.n)
    return plant.run(tau_ff, theta_ref, seed).x_slider
