"""Held-out virtual machines of the consistent simulator, as plants and as config entries.

Drawn as the consistent simulator draws its own (``simulator.draw_machine``, ``virtual_plant``),
machine i from the stream SeedSequence([simulator.seed, i, 2]), which neither the simulated set
([seed, i]) nor the label check ([seed, i, 1]) uses; as entries of the config's ``systems`` they
make a study root of their own (the reading evidence's virtual validation set).
"""

from __future__ import annotations

import numpy as np

from ..control.model import ModelParams
from ..control.plant import Plant, PlantParams, Structure
from .simulator import draw_machine, plant_substeps, virtual_plant

VIRTUAL_STREAM = 2  # a tag of 0 would collide: SeedSequence([a, b, 0]) is SeedSequence([a, b])


def config_plant(config: dict, machine: PlantParams, rollouts: dict[str, str]) -> Plant:
    """A virtual machine's closed loop as the config simulates it, with its compiled rollout
    from ``rollouts`` (by structure key) where there is one."""
    sim = config["simulation"]
    steps = plant_substeps(machine, int(sim["substeps_per_tick"]))
    nominal = config["model"]
    return Plant(machine, int(config["N"]), float(config["dt"]), int(sim["ticks_per_sample"]),
                 steps, sim["reference_hold"], (float(nominal["l1"]), float(nominal["l2"])),
                 rollouts.get(Structure.of(machine, steps).key))


def virtual_machine(config: dict, index: int) -> PlantParams:
    """Held-out virtual machine ``index`` of the consistent simulator (its own stream)."""
    sim = {**config["simulator"], "fidelity": "consistent"}
    rng = np.random.default_rng(np.random.SeedSequence([int(sim["seed"]), int(index),
                                                        VIRTUAL_STREAM]))
    nominal = ModelParams.from_dict(config["model"])
    model = draw_machine(sim, nominal, rng)
    tps = int(config["simulation"]["ticks_per_sample"])
    return virtual_plant(sim, model, rng, float(config["dt"]) / tps,
                         int(config["simulation"]["substeps_per_tick"]))


MECHANICS = ("l1", "l2", "m1", "J1", "m2", "J2", "m3", "Jm", "b_m", "b_s", "g")
FRICTION = ("tau_c", "f_c", "eps_omega", "eps_v")


def machine_entry(machine: PlantParams, system: int) -> dict:
    """A machine as an entry of the config's ``systems`` (``PlantParams.from_config``'s
    inverse)."""
    m = machine.model
    return {"id": int(system),
            "mechanics": {k: float(getattr(m, k)) for k in MECHANICS},
            "friction": {k: float(getattr(m, k)) for k in FRICTION},
            "drive": {"k_t": float(m.k_t), "T_lag": float(machine.T_lag),
                      "delay_ticks": int(machine.delay_ticks)},
            "play": {"width": float(machine.play), "stiffness": float(machine.k_play),
                     "damping": float(machine.c_play)},
            "pid": {"Kp": float(machine.Kp), "Ki": float(machine.Ki), "Kd": float(machine.Kd)},
            "encoder": {"cpr": int(machine.cpr), "noise_std": float(machine.noise_std)}}


def virtual_root_config(config: dict) -> dict:
    """The config of the virtual validation set: ``config`` with its machines replaced by the
    held-out virtual machines 1..``evidence/reading/virtual_machines`` of the consistent
    simulator (``learning.identify.virtual_machine``)."""
    n = int(config["evidence"]["reading"]["virtual_machines"])
    systems = [machine_entry(virtual_machine(config, i), i) for i in range(1, n + 1)]
    return {**config, "systems": systems, "fleet": {**config["fleet"], "machines": None}}
