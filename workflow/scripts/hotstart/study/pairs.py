"""Glue between the config and the library: one machine-task pair from config to run record.

A *pair config* holds exactly the config parts one ILC run depends on (so that Snakemake reruns a
pair when, and only when, one of them changes): seed, N, dt, model, ilc, simulation, the machine
entry, the task and its number.
"""

from __future__ import annotations

import numpy as np

from ..base.runtime import config_hash
from ..control.ilc import ILCRun, ILCSettings, iterations_to_converge, run_ilc
from ..control.model import ModelParams
from ..control.ocp import ControlStep, CorrectionStep
from ..control.plant import Plant, PlantParams, Structure
from ..control.tasks import Task, tasks_from_config
from .runfile import run_record


def system_ids(config: dict) -> list[int]:
    """System identifiers in config order."""
    return [int(s["id"]) for s in config["systems"]]


def task_numbers(config: dict) -> list[int]:
    """1-based task numbers in config order."""
    return list(range(1, len(config["tasks"]) + 1))


def system_config(config: dict, system: int) -> dict:
    """The config entry of system ``system``; KeyError naming it if there is none."""
    for entry in config["systems"]:
        if int(entry["id"]) == int(system):
            return entry
    raise KeyError(f"systems: no system with id {system}")


def example_task_number(config: dict) -> int:
    """1-based number of the config's ``example_task`` in its task list."""
    return tasks_from_config(config).index(Task.from_dict(config["example_task"])) + 1


def pair_config(config: dict, system: int, task_number: int) -> dict:
    """The config parts that the ILC run of (system, task_number) depends on."""
    if not 1 <= task_number <= len(config["tasks"]):
        raise KeyError(f"tasks: no task number {task_number} (there are {len(config['tasks'])})")
    keys = ("seed", "N", "dt", "model", "ilc", "simulation")
    return {**{k: config[k] for k in keys}, "system": int(system),
            "machine": system_config(config, system), "task_number": int(task_number),
            "task": dict(config["tasks"][task_number - 1])}


def pair_seed(pc: dict) -> list[int]:
    """The seed of a pair's runs, [seed, system, task]: iteration i is the trial
    [seed, system, task, i] (``control.ilc.run_ilc``)."""
    return [int(pc["seed"]), int(pc["system"]), int(pc["task_number"])]


def plant_structure(pc: dict) -> Structure:
    """The rollout structure of a pair config's machine."""
    return Structure.of(PlantParams.from_config(pc["machine"]),
                        int(pc["simulation"]["substeps_per_tick"]))


def make_plant(pc: dict, library: str | None = None) -> Plant:
    """The simulated machine of a pair config; ``library``: its compiled rollout."""
    sim = pc["simulation"]
    return Plant(PlantParams.from_config(pc["machine"]), int(pc["N"]), float(pc["dt"]),
                 int(sim["ticks_per_sample"]), int(sim["substeps_per_tick"]), sim["reference_hold"],
                 (float(pc["model"]["l1"]), float(pc["model"]["l2"])), library)


def make_steps(pc: dict, control_library: str | None = None,
               correction_library: str | None = None) -> tuple[ControlStep, CorrectionStep]:
    """Control and correction steps, loaded from compiled libraries when given."""
    ilc = pc["ilc"]
    args = (int(pc["N"]), float(pc["dt"]), int(ilc["model_substeps"]),
            int(ilc["ipopt_max_iter"]), float(ilc["ipopt_tol"]))
    dual = ilc["warm_start"] == "primal_dual"
    return (ControlStep(*args, library=control_library, dual_warm_start=dual),
            CorrectionStep(*args, library=correction_library, dual_warm_start=dual))


def run_pair(pc: dict, control: ControlStep, correction: CorrectionStep,
             init: tuple[np.ndarray, np.ndarray] | None = None,
             plant: Plant | None = None, alpha0: np.ndarray | None = None) -> ILCRun:
    """The ILC run of one pair: the benchmark, or hot-started from ``init`` = (p, theta_ref)
    (and ``alpha0``, the model correction that start was planned with).

    ``plant``: the pair's machine (e.g. with a compiled rollout); built from ``pc`` if omitted.
    """
    plant = plant or make_plant(pc)
    return run_ilc(Task.from_dict(pc["task"]), ModelParams.from_dict(pc["model"]),
                   plant, control, correction,
                   ILCSettings.from_config(pc["ilc"]), init, pair_seed(pc), alpha0)


def converged_at(run: ILCRun, settings: ILCSettings) -> int | None:
    """Iterations to converge of a run; None when a solve failed or the rule never held."""
    if run.failed or len(run.iterations) < settings.iterations:
        return None
    return iterations_to_converge(run.J(), run.nu(), settings.cost_tolerance,
                                  settings.nu_tolerance)


def pair_record(pc: dict, run: ILCRun, method: str = "benchmark",
                installed: tuple[str, ...] = ()) -> dict:
    """The run file content of a pair's ILC run (``installed``: as ``runfile.run_record``)."""
    settings = ILCSettings.from_config(pc["ilc"])
    return run_record(run, system=pc["system"], task_number=pc["task_number"],
                      task=Task.from_dict(pc["task"]), method=method, n=int(pc["N"]),
                      dt=float(pc["dt"]), budget=settings.iterations,
                      iterations_to_converge=converged_at(run, settings), seed=pair_seed(pc),
                      config_sha256=config_hash(pc), installed=installed)
