"""A generated fleet: M machines of one product drawn from the fleet's own distribution.

The distribution (config ``fleet/distribution``) gives every machine parameter a range
``[low, high]``; each machine draws each parameter uniformly from its range (integers from the
integers in it), rounded to 5 significant digits. It is the product's spread, not the randomized
simulator's assumption (``simulator``): a fleet drawn from the simulator's own distribution would
be in-distribution by construction. The PID is the rigs' known controller (``simulator/pid``).

Parameter ``k`` (in the order of ``PARTS``) of machine ``i`` (ids 1..M) draws from its own stream
``SeedSequence([fleet/seed, i, part, key])``: a larger fleet keeps the machines of a smaller one,
and a change to one range leaves every other parameter's draws as they were.

How hard the fleet is (``fleet/mismatch``, ``fleet/variation``), for written and drawn machines
alike: each scale of ``mismatch`` stretches every machine's distance from P-hat in one respect
(mechanics, torque constant and Coulomb friction about P-hat's values, which have no friction;
play and drive lag about zero, which P-hat lacks), ``extra_delay_ticks`` lengthens every drive's
delay, and ``variation`` gives every machine the same trial-to-trial variation
(``control.plant``). Scales of 1, no extra delay and no variation leave the machines exactly as
written or drawn.

Machines the simulator cannot be (``fleet/unmodelled``, ``unmodelled_machine``): dynamics that
neither P-hat, the consistent simulator nor the fit has, at one strength for every machine, each
machine's cogging phase drawn from its own stream ``SeedSequence([fleet/seed, id,
len(PARTS), 0])``. No strength set leaves the machines as they are.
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
    # the hardness only when it moves the machines: the default document stays as it was
    return {**source, **hardness(config["fleet"]), "systems": config["systems"]}


# fleet/mismatch and fleet/variation that leave the machines as they are.
NO_MISMATCH = {"mechanics": 1.0, "k_t": 1.0, "friction": 1.0, "play": 1.0, "T_lag": 1.0,
               "extra_delay_ticks": 0}
NO_VARIATION = {"encoder_std": 0.0, "current_std": 0.0, "load_std": 0.0, "friction_std": 0.0}
# fleet/unmodelled with no strength set; the other keys shape a kind that is set.
NO_UNMODELLED = {"stribeck": 0.0, "stribeck_speed": 1.0, "shaft_hz": 0.0, "hub_fraction": 0.25,
                 "shaft_damping_ratio": 0.05, "cogging": 0.0, "cogging_periods": 24,
                 "delay_fraction": 0.0}
STRENGTHS = ("stribeck", "shaft_hz", "cogging", "delay_fraction")  # 0: the kind is absent


def unmodelled_strengths(unmodelled: dict) -> dict:
    """The kinds of ``fleet/unmodelled`` that are set (strength above 0), by key."""
    u = {**NO_UNMODELLED, **unmodelled}
    return {k: u[k] for k in STRENGTHS if float(u[k]) > 0}


def hardness(fleet: dict) -> dict:
    """The parts of the fleet's ``mismatch``, ``variation`` and ``unmodelled`` that move the
    machines: each that is not neutral, by its key ({} for the machines as written or drawn)."""
    neutral = {"mismatch": NO_MISMATCH, "variation": NO_VARIATION}
    out = {k: fleet[k] for k, none in neutral.items() if {**none, **fleet[k]} != none}
    if unmodelled_strengths(fleet.get("unmodelled", {})):
        out["unmodelled"] = {**NO_UNMODELLED, **fleet["unmodelled"]}
    return out


def _about(value: float, centre: float, scale: float) -> float:
    """``value`` moved ``scale`` times as far from ``centre`` (5 significant digits)."""
    return _round(centre + float(scale) * (float(value) - centre))


def mismatched_machine(entry: dict, model: dict, mismatch: dict) -> dict:
    """A ``systems`` entry with its distance from P-hat (``model``) scaled by ``mismatch``."""
    m = {**NO_MISMATCH, **mismatch}
    out = {**entry, "mechanics": dict(entry["mechanics"]), "friction": dict(entry["friction"]),
           "drive": dict(entry["drive"]), "play": dict(entry["play"])}
    if m["mechanics"] != 1:
        out["mechanics"] = {k: _about(v, float(model[k]), m["mechanics"])
                            for k, v in entry["mechanics"].items()}
    if m["k_t"] != 1:
        out["drive"]["k_t"] = _about(entry["drive"]["k_t"], float(model["k_t"]), m["k_t"])
    if m["friction"] != 1:
        for key in ("tau_c", "f_c"):
            out["friction"][key] = _about(entry["friction"][key], float(model[key]),
                                          m["friction"])
    if m["play"] != 1:
        out["play"]["width"] = _about(entry["play"]["width"], 0.0, m["play"])
    if m["T_lag"] != 1:
        out["drive"]["T_lag"] = _about(entry["drive"]["T_lag"], 0.0, m["T_lag"])
    if m["extra_delay_ticks"]:
        out["drive"]["delay_ticks"] = int(entry["drive"]["delay_ticks"]) + int(
            m["extra_delay_ticks"])
    return out


def varied_machine(entry: dict, variation: dict) -> dict:
    """A ``systems`` entry with the fleet's trial-to-trial ``variation``: the encoder noise, and
    a ``variation`` part (current noise, load, friction factor) only when one of them is set."""
    v = {**NO_VARIATION, **variation}
    out = dict(entry)
    if float(v["encoder_std"]) > 0:
        out["encoder"] = {**entry["encoder"], "noise_std": float(v["encoder_std"])}
    kinds = {k: float(v[k]) for k in ("current_std", "load_std", "friction_std")}
    if any(x > 0 for x in kinds.values()):
        out["variation"] = kinds
    return out


def unmodelled_machine(entry: dict, unmodelled: dict, seed: int) -> dict:
    """A ``systems`` entry with the fleet's unmodelled dynamics (``control.plant``'s
    ``UNMODELLED`` keys in an ``unmodelled`` part), the entry itself when none is set.

    ``stribeck``: the motor's friction at rest above its Coulomb level, relative to it;
    ``shaft_hz``: the resonance [Hz] of the motor and a hub of ``hub_fraction`` of the motor's
    inertia (taken from it) on a shaft of damping ratio ``shaft_damping_ratio``; ``cogging``
    [N m] at ``cogging_periods`` per revolution, the phase drawn per machine;
    ``delay_fraction``: of a tick, besides the drive's whole ticks."""
    set_ = unmodelled_strengths(unmodelled)
    if not set_:
        return entry
    u = {**NO_UNMODELLED, **unmodelled}
    out = {**entry, "mechanics": dict(entry["mechanics"])}
    part: dict = {}
    if "stribeck" in set_:
        part["stribeck_torque"] = _round(float(u["stribeck"]) * float(entry["friction"]["tau_c"]))
        part["stribeck_speed"] = float(u["stribeck_speed"])
    if "shaft_hz" in set_:
        jm = float(entry["mechanics"]["Jm"])
        frac = float(u["hub_fraction"])
        mu = jm * frac * (1 - frac)  # reduced inertia of the rotor (1 - frac) and the hub (frac)
        stiffness = (2 * math.pi * float(u["shaft_hz"])) ** 2 * mu
        part["shaft_stiffness"] = _round(stiffness)
        part["shaft_damping"] = _round(2 * float(u["shaft_damping_ratio"])
                                       * math.sqrt(stiffness * mu))
        part["hub_inertia"] = _round(jm * frac)
        out["mechanics"]["Jm"] = _round(jm * (1 - frac))
    if "cogging" in set_:
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), int(entry["id"]),
                                                            len(PARTS), 0]))
        part["cogging_torque"] = float(u["cogging"])
        part["cogging_periods"] = int(u["cogging_periods"])
        part["cogging_phase"] = _round(float(rng.uniform(0.0, 2 * math.pi)))
    if "delay_fraction" in set_:
        part["delay_fraction"] = float(u["delay_fraction"])
    out["unmodelled"] = part
    return out


def check_difficulty(config: dict) -> list[tuple[str, str]]:
    """(config key, reason) of each setting of fleet/mismatch, fleet/variation and
    fleet/unmodelled that the machines cannot take: a variation or unmodelled dynamics set both
    for the fleet and by a machine, a drive delay that the extra ticks make negative, a shaft on
    a machine without play, a delay fraction of a tick or more."""
    fleet = config["fleet"]
    bad = []
    unmodelled = {**NO_UNMODELLED, **fleet.get("unmodelled", {})}
    if unmodelled_strengths(unmodelled):
        bad += [(f"systems/{i}/unmodelled", "is set, and so is fleet/unmodelled: set the "
                 "unmodelled dynamics in one of them")
                for i, e in enumerate(config["systems"]) if "unmodelled" in e]
    if float(unmodelled["delay_fraction"]) >= 1:
        bad += [("fleet/unmodelled/delay_fraction", f"{unmodelled['delay_fraction']} is a tick "
                 "or more: give whole ticks to fleet/mismatch/extra_delay_ticks")]
    if not 0 < float(unmodelled["hub_fraction"]) < 1:
        bad += [("fleet/unmodelled/hub_fraction", f"{unmodelled['hub_fraction']} is not "
                 "between 0 and 1 (the hub's share of the motor's inertia)")]
    if float(unmodelled["shaft_hz"]) > 0:
        bad += [("fleet/unmodelled/shaft_hz", f"a compliant shaft needs play, and system "
                 f"{e['id']} has none") for e in config["systems"]
                if float(e["play"]["width"]) <= 0]
    if float(fleet["variation"]["encoder_std"]) > 0:
        bad += [(f"systems/{i}/encoder/noise_std", "is set, and so is fleet/variation/"
                 "encoder_std: set the encoder noise in one of them")
                for i, e in enumerate(config["systems"]) if float(e["encoder"]["noise_std"]) > 0]
    if any(float(fleet["variation"][k]) > 0 for k in ("current_std", "load_std",
                                                       "friction_std")):
        bad += [(f"systems/{i}/variation", "is set, and so is fleet/variation: set the "
                 "trial-to-trial variation in one of them")
                for i, e in enumerate(config["systems"]) if "variation" in e]
    extra = int(fleet["mismatch"]["extra_delay_ticks"])
    bad += [("fleet/mismatch/extra_delay_ticks", f"{extra} makes the delay of system "
             f"{e['id']} negative") for e in config["systems"]
            if int(e["drive"]["delay_ticks"]) + extra < 0]
    return bad


def hardened_systems(config: dict) -> list[dict]:
    """The config's ``systems`` (written or drawn) at the fleet's mismatch, variation and
    unmodelled dynamics."""
    fleet = config["fleet"]
    if not hardness(fleet):
        return config["systems"]
    return [unmodelled_machine(
        varied_machine(mismatched_machine(e, config["model"], fleet["mismatch"]),
                       fleet["variation"]), fleet.get("unmodelled", {}), int(fleet["seed"]))
        for e in config["systems"]]
