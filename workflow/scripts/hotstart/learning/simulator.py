"""The randomized simulator of the burner-run approach (Sec. IV-C).

Each sample is a different virtual machine: P-hat's parameters perturbed with normal noise
(relative standard deviations from the config) plus smooth Coulomb friction, closed by the
rigs' known PID. Its input is its own burner run; its label is one control step (alpha = 0) on
its own model, for a task drawn from the task ranges. The default (``approximate``) simulator has
the approximate model's structure only, no drive lag or delay, no play, no quantization: the
sim-to-real gap of the paper. ``plant`` fidelity adds those to the burner runs, drawn around
configured means (``plant_extras``), but keeps the labels of the model without them;
``consistent`` draws its machines from priors of its own (``simulator/consistent``: drive lag,
delay, play, friction) and labels them with a control step on each machine's own model with its
drive lag and delay (``drive_ocp``), constrained on the slider position the rig measures. A
fidelity ``consistent-<name>`` is the consistent simulator with the priors of
``evidence/priors/<name>`` (the prior-shift sweep).

Sample i uses the stream SeedSequence([simulator.seed, i]), so the set does not depend on how
it is sharded.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..control.drive_ocp import DriveControlStep
from ..control.model import ModelParams
from ..control.ocp import ControlStep
from ..control.plant import Plant, PlantParams, Structure
from ..control.tasks import Task
from .burner import burner_run

PERTURBED = ("l1", "l2", "m1", "J1", "m2", "J2", "m3", "Jm", "b_m", "b_s", "g", "k_t")


def shard_indices(samples: int, shards: int, shard: int) -> np.ndarray:
    """Sample indices of shard ``shard`` (0-based) of ``shards``."""
    return np.array_split(np.arange(samples), shards)[shard]


def priors(sim: dict) -> dict:
    """The drive, play and friction priors of the simulator's fidelity: the consistent
    simulator's own (``consistent``), else ``plant_extras`` and the shared friction priors."""
    if sim["fidelity"] == "consistent":
        return sim["consistent"]
    ex = sim["plant_extras"]
    return {"T_lag": ex["T_lag"], "delay_ticks": ex["delay_ticks"], "play": ex["play"],
            "friction_mean": sim["friction_mean"], "friction_std": sim["friction_std"]}


def with_prior(sim: dict, fidelity: str, shifts: dict) -> dict:
    """The simulator section of ``fidelity``: ``approximate``, ``plant``, ``consistent`` or
    ``consistent-<name>``, the consistent simulator with the priors ``shifts[name]``."""
    base, _, name = fidelity.partition("-")
    out = {**sim, "fidelity": base}
    if name:
        if base != "consistent" or name not in shifts:
            raise ValueError(f"unknown simulator fidelity {fidelity!r}")
        out["consistent"] = {**sim["consistent"], **shifts[name]}
    return out


def draw_machine(sim: dict, nominal: ModelParams, rng: np.random.Generator) -> ModelParams:
    """A virtual machine's model: P-hat perturbed with normal noise, plus Coulomb friction."""
    values = nominal.to_dict()
    for key in PERTURBED:
        std = float(sim["relative_std"].get(key, 0.0))
        values[key] = nominal.to_dict()[key] * max(0.05, 1.0 + std * rng.standard_normal())
    prior = priors(sim)
    for key in ("tau_c", "f_c"):
        values[key] = max(0.0, prior["friction_mean"][key]
                          + prior["friction_std"][key] * rng.standard_normal())
    return ModelParams(**values)


def draw_task(sim: dict, rng: np.random.Generator) -> Task:
    """A task from the ranges: x_min uniform, k_left and k_right uniform integers (inclusive)."""
    r = sim["task_ranges"]
    x_min = float(rng.uniform(*r["x_min"]))
    k_left = int(rng.integers(r["k_left"][0], r["k_left"][1] + 1))
    return Task(x_min, k_left, int(rng.integers(r["k_right"][0], r["k_right"][1] + 1)))


def virtual_plant(sim: dict, model: ModelParams, rng: np.random.Generator, tick: float,
                  substeps: int) -> PlantParams:
    """The closed-loop machine the burner run is simulated on, at the configured fidelity."""
    pid = sim["pid"]
    base = PlantParams(model=model, play=0.0, k_play=1.0, c_play=0.0, T_lag=0.0, delay_ticks=0,
                       Kp=float(pid["Kp"]), Ki=float(pid["Ki"]), Kd=float(pid["Kd"]), cpr=0)
    if sim["fidelity"] == "approximate":
        return base
    ex, prior = sim["plant_extras"], priors(sim)
    h = tick / substeps
    return dataclasses.replace(
        base,
        T_lag=max(3 * h, prior["T_lag"][0] + prior["T_lag"][1] * rng.standard_normal()),
        delay_ticks=int(prior["delay_ticks"]),
        play=max(0.0, prior["play"][0] + prior["play"][1] * rng.standard_normal()),
        k_play=float(ex["stiffness"]), c_play=float(ex["damping"]), cpr=int(ex["cpr"]),
    )


def plant_substeps(machine: PlantParams, substeps_per_tick: int) -> int:
    """RK4 steps per tick of a virtual machine: the play contact is stiff, a rigid body is not."""
    return int(substeps_per_tick) if machine.play > 0 else 1


def rollout_structures(config: dict) -> list[Structure]:
    """The rollout structures of the virtual machines at the configured fidelity.

    A drawn machine of another structure (a play clipped to zero) runs in CasADi's virtual
    machine instead of a compiled rollout: same signals, slower.
    """
    sim = config["simulator"]
    substeps = int(config["simulation"]["substeps_per_tick"])
    if sim["fidelity"] == "approximate":
        return [Structure(0, 1, False, False, False)]
    return [Structure(int(priors(sim)["delay_ticks"]), substeps, True, True,
                      int(sim["plant_extras"]["cpr"]) > 0)]


def simulate_samples(config: dict, indices: np.ndarray, label_step: ControlStep | DriveControlStep,
                     default: tuple[np.ndarray, np.ndarray],
                     rollouts: dict[str, str] | None = None) -> dict[str, np.ndarray]:
    """Burner runs, tasks, labels (p, theta_ref), parameters and solve status of the samples.

    ``default`` = (p, theta_ref): the burner run's default parameters (benchmark initialization
    of the reference task on P-hat). ``rollouts``: compiled rollouts by structure key. A failed
    label solve is kept with ``success = False``.
    """
    rollouts = rollouts or {}
    sim = config["simulator"]
    n = int(config["N"])
    dt = float(config["dt"])
    tps = int(config["simulation"]["ticks_per_sample"])
    substeps = int(config["simulation"]["substeps_per_tick"])
    nominal = ModelParams.from_dict(config["model"])
    reference = Task.from_dict(config["example_task"])
    geometry = (nominal.l1, nominal.l2)
    consistent = sim["fidelity"] == "consistent"
    out: dict[str, list] = {k: [] for k in ("index", "burner", "task", "p", "theta_ref", "params",
                                            "success", "status")}
    for i in indices:
        rng = np.random.default_rng(np.random.SeedSequence([int(sim["seed"]), int(i)]))
        model = draw_machine(sim, nominal, rng)
        task = draw_task(sim, rng)
        machine = virtual_plant(sim, model, rng, dt / tps, substeps)
        steps = plant_substeps(machine, substeps)
        plant = Plant(machine, n, dt, tps, steps, config["simulation"]["reference_hold"],
                      geometry, rollouts.get(Structure.of(machine, steps).key))
        # Each label from the cold guess: a warm start from the reference task's solution was
        # tried and found a worse local optimum for 1 sample in 1000 (E 16045 against 3318).
        if consistent:  # the feedforward that makes this machine meet the measured task
            sol = label_step.solve(task, machine, geometry=geometry)
        else:
            sol = label_step.solve(task, model)
        out["index"].append(int(i))
        out["burner"].append(burner_run(plant, *default, reference))
        out["task"].append([task.x_min, task.k_left, task.k_right])
        out["p"].append(sol.p)
        out["theta_ref"].append(sol.theta_ref)
        out["params"].append([getattr(model, k) for k in (*PERTURBED, "tau_c", "f_c")])
        out["success"].append(sol.info.success)
        out["status"].append(sol.info.status)
    arrays = {k: np.asarray(v) for k, v in out.items()}
    arrays["param_names"] = np.array([*PERTURBED, "tau_c", "f_c"])
    return arrays


SIM_ONLY = "burner_sim_only"  # the consistent network trained on the simulated set alone


def burner_method(fidelity: str, default: str) -> str:
    """The hot-start method of the burner-run approach with a simulator of ``fidelity``:
    ``burner`` at the study's default fidelity, else ``burner_<fidelity>``."""
    return "burner" if fidelity == default else f"burner_{fidelity}"


def method_fidelity(method: str, default: str) -> str:
    """Inverse of ``burner_method``; ``burner_sim_only``: ``consistent_sim_only``."""
    if method == SIM_ONLY:
        return "consistent_sim_only"
    return default if method == "burner" else method.removeprefix("burner_")
