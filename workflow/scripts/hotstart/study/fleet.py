"""A generated fleet: M machines of one product drawn from the fleet's own distribution.

The distribution (config ``fleet/distribution``) gives every machine parameter a range
``[low, high]``; each machine draws each parameter uniformly from its range (integers from the
integers in it), rounded to 5 significant digits. It is the product's spread, not the randomized
simulator's assumption (``simulator``): a fleet drawn from the simulator's own distribution would
be in-distribution by construction. The PID is the rigs' known controller (``simulator/pid``).

Parameter ``k`` (in the order of ``PARTS``) of machine ``i`` (ids 1..M) draws from its own stream
``SeedSequence([fleet/seed, i, part, key])``: a larger fleet keeps the machines of a smaller one,
and a change to one range leaves every other parameter's draws as they were.
"""

from __future__ import annotations

import math

import numpy as np

# The parts of a ``systems`` entry the distribution draws, and which of their keys are integers.
PARTS = {
    "mechanics": ("l1", "l2", "m1", "J1", "m2", "J2", "m3", "Jm", "b_m", "b_s", "g"),
    "friction": ("tau_c", "f_c", "eps_omega", "eps_v"),
    "drive": ("k_t", "T_lag", "delay_ticks"),
    "play": ("width", "stiffness", "damping"),
    "encoder": ("cpr", "noise_std"),
}
INTEGERS = {("drive", "delay_ticks"), ("encoder", "cpr")}


def is_generated(config: dict) -> bool:
    """Whether the config's systems are a generated fleet (``fleet/machines`` set)."""
    return config.get("fleet", {}).get("machines") is not None


def _round(value: float, digits: int = 5) -> float:
    """``value`` rounded to ``digits`` significant digits."""
    return float(f"{value:.{digits - 1}e}")


def draw_machine(distribution: dict, pid: dict, seed: int, system: int) -> dict:
    """One ``systems`` entry with id ``system`` drawn from ``distribution``."""
    entry: dict = {"id": int(system)}
    for i, (part, keys) in enumerate(PARTS.items()):
        entry[part] = {}
        for j, key in enumerate(keys):
            # one stream per parameter: a change to one range leaves the others' draws alone
            rng = np.random.default_rng(np.random.SeedSequence([int(seed), int(system), i, j]))
            low, high = distribution[part][key]
            if (part, key) in INTEGERS:
                entry[part][key] = int(rng.integers(int(low), int(high), endpoint=True))
            else:
                entry[part][key] = _round(float(rng.uniform(float(low), float(high))))
    entry["pid"] = {k: float(v) for k, v in pid.items()}
    return entry


def draw_fleet(config: dict) -> list[dict]:
    """The ``systems`` of a generated fleet: ``fleet/machines`` machines with ids 1..M."""
    fleet = config["fleet"]
    return [draw_machine(fleet["distribution"], config["simulator"]["pid"], int(fleet["seed"]), i)
            for i in range(1, int(fleet["machines"]) + 1)]


def check_distribution(distribution: dict) -> list[tuple[str, float, float]]:
    """(config key, low, high) of each range that is not finite or whose low end exceeds its
    high end."""
    return [(f"fleet/distribution/{part}/{key}", lo, hi)
            for part, keys in PARTS.items() for key in keys
            for lo, hi in [distribution[part][key]]
            if not (math.isfinite(float(lo)) and math.isfinite(float(hi))) or float(lo) > float(hi)]


def fleet_document(config: dict) -> dict:
    """What results/fleet.yaml holds: where the systems came from, and every one of them."""
    if is_generated(config):
        fleet = config["fleet"]
        source = {"source": "generated", "machines": int(fleet["machines"]),
                  "seed": int(fleet["seed"]), "distribution": fleet["distribution"],
                  "pid": config["simulator"]["pid"]}
    else:
        source = {"source": "config systems (the paper's study's three machines by default)"}
    return {**source, "systems": config["systems"]}
