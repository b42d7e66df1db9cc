"""Hot starts without learning, the references a learned method is measured against.

- The copy baseline: a validation pair starts from the converged (p, theta_ref) of its most
  similar training pair.
- The oracle: a pair starts from its own benchmark's converged (p, theta_ref): the ILC's own
  answer, a reference that uses knowledge no practitioner has.
- The precision segment: starts (1 - lam) converged + lam benchmark initialization, consistent
  by construction (a real OCP solution moved toward the right one).
- ``drive_model``: the control step on P-hat extended with the consistent simulator's prior
  means (drive lag, delay, Coulomb friction), ``drive_ocp.DriveControlStep``: the start that
  knows what that simulator knows about the drive, without learning. One start per task.
- ``true_model``: the same control step on each machine's true mechanics, friction and drive
  (play and encoder left out, as in the consistent labels): a reference, since no practitioner
  knows the machine that well.
- ``transfer``: a reconstruction of the transformation-based family the paper compares against
  ([Janssens et al., 2012], [Willems et al., 2019]; their formulas are not available): the
  control step on P-hat for the new task with the converged alpha of the copy donor, so the
  start carries what the ILC learned about a similar machine rather than another task's
  trajectory; the ILC then goes on from that alpha.
"""

from __future__ import annotations

import numpy as np

from ..control.drive_ocp import DriveControlStep
from ..control.model import ModelParams
from ..control.ocp import ControlSolution, ControlStep
from ..control.plant import PlantParams
from ..control.tasks import Task

TASK_KEYS = ("x_min", "k_left", "k_right")
Pair = tuple[int, int]


def task_scale(tasks: list[dict]) -> np.ndarray:
    """Range of each task parameter over the task list (1 where it does not vary)."""
    x = np.array([[t[k] for k in TASK_KEYS] for t in tasks], dtype=float)
    span = x.max(axis=0) - x.min(axis=0)
    return np.where(span > 0, span, 1.0)


def copy_donor(pair: Pair, train: list[Pair], tasks: list[dict]) -> Pair:
    """The training pair a validation pair copies its (p, theta_ref) from.

    The same task on a training machine if there is one; otherwise the task nearest in
    (x_min, k_left, k_right), each scaled by its range over the task list. Ties go to the pair's
    own machine, then to the lowest system id, then to the lowest task number.
    """
    if not train:
        raise ValueError("the copy baseline needs at least one training pair")
    system, task = pair
    scale = task_scale(tasks)
    here = np.array([tasks[task - 1][k] for k in TASK_KEYS], dtype=float) / scale

    def rank(donor: Pair) -> tuple:
        there = np.array([tasks[donor[1] - 1][k] for k in TASK_KEYS], dtype=float) / scale
        distance = 0.0 if donor[1] == task else float(np.linalg.norm(there - here))
        return (donor[1] != task, round(distance, 12), donor[0] != system, donor[0], donor[1])

    return min(train, key=rank)


def segment_start(first: tuple[np.ndarray, np.ndarray], last: tuple[np.ndarray, np.ndarray],
                  lam: float) -> tuple[np.ndarray, np.ndarray]:
    """(p, theta_ref) = (1 - lam) * last + lam * first, for both (lam = 0: the oracle)."""
    return tuple((1 - lam) * np.asarray(b, dtype=float) + lam * np.asarray(a, dtype=float)
                 for a, b in zip(first, last, strict=True))


def prior_machine(model: ModelParams, prior: dict) -> PlantParams:
    """P-hat with the prior means of a drive prior (``simulator/consistent``): its Coulomb
    friction, drive lag and delay; no play, PID or encoder (the drive OCP uses none of them)."""
    values = model.to_dict()
    values["tau_c"] = float(prior["friction_mean"]["tau_c"])
    values["f_c"] = float(prior["friction_mean"]["f_c"])
    return PlantParams(model=ModelParams(**values), play=0.0, k_play=1.0, c_play=0.0,
                       T_lag=float(prior["T_lag"][0]), delay_ticks=int(prior["delay_ticks"]),
                       Kp=0.0, Ki=0.0, Kd=0.0, cpr=0)


def drive_start(step: DriveControlStep, task: Task, machine: PlantParams,
                geometry: tuple[float, float]) -> ControlSolution:
    """The drive-aware control step of ``task`` on ``machine``, constrained on the slider position
    the rig measures (the encoder angle through ``geometry``, the nominal one). Raises ValueError
    when the solve fails: a start that was not found is no start to report on."""
    sol = step.solve(task, machine, geometry=geometry)
    if not sol.info.success:
        raise ValueError(f"drive control step failed for task {task} on {machine}: "
                         f"{sol.info.status}")
    return sol


def transfer_start(step: ControlStep, task: Task, model: ModelParams,
                   alpha: np.ndarray) -> ControlSolution:
    """The control step on P-hat for ``task`` with the donor's converged model correction
    ``alpha``; ValueError when it fails."""
    sol = step.solve(task, model, np.asarray(alpha, dtype=float))
    if not sol.info.success:
        raise ValueError(f"transfer control step failed for task {task}: {sol.info.status}")
    return sol
