"""Do a simulator's labels agree with its own machines? The label check of the three fidelities.

For virtual machines drawn as the simulated set draws them (fidelity ``plant``: the drive lag and
delay, play and encoder of the real machines), from streams of their own (``[seed, i, 1]``, which
no simulated sample uses), each label kind is applied once in its machine's
closed loop (first-iteration max nu, Eq. 8) and used as the hot start of an ILC run on that
machine, next to an ILC run from the benchmark initialization:

- ``approximate``: the control-step label on the machine's model, on the machine without lag,
  delay, play or encoder (the approximate simulator's own machine);
- ``plant``: the same label on the machine with them (the plant-fidelity simulator);
- ``consistent``: the label of a control step on the machine's model with its drive lag and
  delay, on the machine with them; ``consistent_no_play`` applies it without the play and the
  encoder, which its model leaves out, to show what leaving them out costs.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from ..control.drive_ocp import DriveControlStep
from ..control.ilc import ILCSettings, constraint_violation, run_ilc
from ..control.model import ModelParams
from ..control.ocp import ControlStep, CorrectionStep
from ..control.plant import Plant
from ..control.tasks import Task
from ..learning.simulator import draw_machine, draw_task, virtual_plant
from ..learning.virtual import config_plant
from .pairs import converged_at


def check_labels(config: dict, machines: int, label: ControlStep, drive: DriveControlStep,
                 control: ControlStep, correction: CorrectionStep,
                 rollouts: dict[str, str] | None = None) -> pd.DataFrame:
    """One row per virtual machine and label kind: the label's first-iteration max nu, and the
    iterations to converge of ILC runs from the label and from the benchmark initialization
    (budget + 1 when a run does not converge)."""
    rollouts = rollouts or {}
    sim = {**config["simulator"], "fidelity": "plant"}
    nominal = ModelParams.from_dict(config["model"])
    geometry = (nominal.l1, nominal.l2)
    settings = ILCSettings.from_config(config["ilc"])
    tps = int(config["simulation"]["ticks_per_sample"])
    tick = float(config["dt"]) / tps
    substeps = int(config["simulation"]["substeps_per_tick"])

    def iterations(task: Task, plant: Plant, init) -> int:
        it = converged_at(run_ilc(task, nominal, plant, control, correction, settings, init),
                          settings)
        return settings.iterations + 1 if it is None else int(it)

    rows = []
    for i in range(machines):
        # Streams no simulated set draws from (sample i uses [seed, i]), so that the checked
        # machines are not training samples of the networks.
        rng = np.random.default_rng(np.random.SeedSequence([int(sim["seed"]), i, 1]))
        model = draw_machine(sim, nominal, rng)
        task = draw_task(sim, rng)
        machine = virtual_plant(sim, model, rng, tick, substeps)
        approximate = virtual_plant({**sim, "fidelity": "approximate"}, model, None, tick, 1)
        no_play = dataclasses.replace(machine, play=0.0, cpr=0)
        plain = label.solve(task, model)
        own = drive.solve(task, machine, geometry=geometry)
        plants = {name: config_plant(config, m, rollouts) for name, m in
                  (("approximate", approximate), ("plant", machine), ("no_play", no_play))}
        benchmark = {name: iterations(task, plants[name], None)
                     for name in ("approximate", "plant")}
        for kind, sol, where, ilc in (("approximate", plain, "approximate", True),
                                      ("plant", plain, "plant", True),
                                      ("consistent", own, "plant", True),
                                      ("consistent_no_play", own, "no_play", False)):
            exp = plants[where].run(sol.tau_ff, sol.theta_ref)
            rows.append({
                "machine": i, "label": kind, "label_solved": bool(sol.info.success),
                "T_lag": machine.T_lag, "play": machine.play, "x_min": task.x_min,
                "k_left": task.k_left, "k_right": task.k_right,
                "first_max_nu": float(constraint_violation(exp.theta, exp.x_slider, task).max()),
                "iterations_from_label": iterations(task, plants[where], (sol.p, sol.theta_ref))
                if ilc else np.nan,
                "iterations_from_benchmark": benchmark[where] if ilc else np.nan,
            })
    return pd.DataFrame(rows)


def summary(rows: pd.DataFrame, tolerance: float) -> pd.DataFrame:
    """Per label kind: the distribution of first-iteration max nu and the ILC iterations."""
    out = []
    for kind, block in rows.groupby("label", sort=False):
        nu = block["first_max_nu"]
        out.append({"label": kind, "machines": len(block), "median_first_max_nu": nu.median(),
                    "max_first_max_nu": nu.max(), "below_tolerance": float((nu < tolerance).mean()),
                    "mean_iterations_from_label": block["iterations_from_label"].mean(),
                    "mean_iterations_from_benchmark": block["iterations_from_benchmark"].mean()})
    return pd.DataFrame(out)
