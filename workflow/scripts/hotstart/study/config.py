"""Config checks that a JSON Schema cannot express, with messages that name the key."""

from __future__ import annotations

from pathlib import Path

import yaml

from ..control.model import ModelParams
from ..control.tasks import Task
from .fleet import check_difficulty, check_distribution, draw_fleet, hardened_systems, is_generated


class ConfigError(ValueError):
    """A config value is missing, out of range or inconsistent; the message names the key."""


def load_schema(path: str | Path) -> dict:
    """The schema at ``path`` with the schema files its ``$ref``s name inlined (the evidence's
    own, ``evidence.schema.yaml``), their references back to it made local."""
    path = Path(path)
    with open(path) as fh:
        schema = yaml.safe_load(fh)

    def inline(node):
        if isinstance(node, list):
            return [inline(v) for v in node]
        if not isinstance(node, dict):
            return node
        ref = node.get("$ref", "")
        if ref.startswith(f"{path.name}#"):
            return {**node, "$ref": ref.removeprefix(path.name)}
        if ref.endswith((".yaml", ".json")) and "#" not in ref:
            with open(path.parent / ref) as fh:
                other = yaml.safe_load(fh)
            other.pop("$schema", None)
            return inline(other)
        return {k: inline(v) for k, v in node.items()}

    return inline(schema)


def validate_schema(config: dict, schema: dict) -> None:
    """Validate against the JSON Schema; raise ConfigError naming the offending key."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        where = "/".join(str(p) for p in err.absolute_path) or "(top level)"
        raise ConfigError(f"config key '{where}': {err.message}")


def check_config(config: dict) -> None:
    """Cross-field checks: task breakpoints, example task and system, unique system ids."""
    check_fleet_distribution(config)
    n = int(config["N"])
    tasks = []
    for i, t in enumerate(config["tasks"]):
        task = Task.from_dict(t)
        try:
            task.check(n)
        except ValueError as exc:
            raise ConfigError(f"config key 'tasks/{i}' (task {i + 1:02d}): {exc}") from None
        tasks.append(task)
    if len(set(tasks)) != len(tasks):
        raise ConfigError("config key 'tasks': a task is listed twice")
    if Task.from_dict(config["example_task"]) not in tasks:
        raise ConfigError(f"config key 'example_task': {config['example_task']} is not in 'tasks'")
    ids = [int(s["id"]) for s in config["systems"]]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"config key 'systems': duplicate system id in {ids}")
    if int(config["example_system"]) not in ids:
        raise ConfigError(
            f"config key 'example_system': unknown system {config['example_system']} "
            f"(systems are {ids})"
        )
    unknown = sorted(set(config["model"]) - set(ModelParams.names()))
    if unknown:
        raise ConfigError(f"config key 'model': unknown parameter(s) {unknown}")
    for i, system in enumerate(config["split"]["train_systems"]):
        if int(system) not in ids:
            raise ConfigError(f"config key 'split/train_systems/{i}': unknown system {system} "
                              f"(systems are {ids})")
    if int(config["split"]["tasks_per_system"]) > len(tasks):
        raise ConfigError(f"config key 'split/tasks_per_system': "
                          f"{config['split']['tasks_per_system']} exceeds the {len(tasks)} tasks")
    ranges = config["simulator"]["task_ranges"]
    for key in ("x_min", "k_left", "k_right"):
        lo, hi = ranges[key]
        if lo > hi:
            raise ConfigError(f"config key 'simulator/task_ranges/{key}': {lo} > {hi}")
    for k_left in ranges["k_left"]:
        for k_right in ranges["k_right"]:
            try:
                Task(float(ranges["x_min"][0]), int(k_left), int(k_right)).check(n)
            except ValueError as exc:
                raise ConfigError(f"config key 'simulator/task_ranges': {exc}") from None
    if int(config["simulator"]["shards"]) > int(config["simulator"]["samples"]):
        raise ConfigError("config key 'simulator/shards': more shards than samples")
    check_integration_steps(config)
    check_priors(config)
    check_evidence(config)


def check_priors(config: dict) -> None:
    """The simulator's drive priors (plant_extras, consistent, each of evidence/priors) fit the
    virtual machines' RK4 step and the drive solver's substeps: a lag mean below the floor of the
    draws (3 RK4 steps) would be clipped silently, and a delay of part of a sample needs a
    drive input per controller tick."""
    sim, simulation = config["simulator"], config["simulation"]
    tps = int(simulation["ticks_per_sample"])
    h = float(config["dt"]) / tps / int(simulation["substeps_per_tick"])
    entries = [("simulator/plant_extras", sim["plant_extras"]),
               ("simulator/consistent", sim["consistent"]),
               *((f"evidence/priors/{name}", {**sim["consistent"], **shift})
                 for name, shift in config["evidence"]["priors"].items())]
    for key, prior in entries:
        if float(prior["T_lag"][0]) < 3 * h:
            raise ConfigError(f"config key '{key}/T_lag': mean {prior['T_lag'][0]} s is below "
                              f"the floor of the draws, 3 RK4 steps of {h:g} s")
        delay = int(prior["delay_ticks"])
        if delay % tps and int(sim["ocp_substeps"]) % tps:
            raise ConfigError(f"config key '{key}/delay_ticks': a delay of {delay} ticks needs "
                              f"simulator/ocp_substeps to be a multiple of {tps}")


def check_evidence(config: dict) -> None:
    """The evidence sweep: the default split among its splits, fractions the tasks allow, a
    calibration target the budget can reach among settings that exist."""
    ev = config["evidence"]
    if int(config["split"]["seed"]) not in [int(s) for s in ev["split_seeds"]]:
        raise ConfigError(f"config key 'evidence/split_seeds': {ev['split_seeds']} must include "
                          f"the default split's seed (split/seed = {config['split']['seed']})")
    n_tasks = len(config["tasks"])
    for i, k in enumerate(ev["fraction_tasks"]):
        if int(k) >= n_tasks:
            raise ConfigError(f"config key 'evidence/fraction_tasks/{i}': {k} training tasks per "
                              f"system leave no validation task of the {n_tasks}")
    fleets = ev["fleets"]
    for i, system in enumerate(fleets["train_systems"]):
        if int(system) > int(fleets["machines"]):
            raise ConfigError(f"config key 'evidence/fleets/train_systems/{i}': system {system} "
                              f"is not among the fleets' {fleets['machines']} machines")
    if len(fleets["train_systems"]) >= int(fleets["machines"]):
        raise ConfigError("config key 'evidence/fleets/train_systems': no machine of the fleets "
                          "is left to hold out")
    calibration = ev["calibration"]
    budget = int(config["ilc"]["iterations"])
    if int(calibration["target_iterations"]) > budget:
        raise ConfigError(f"config key 'evidence/calibration/target_iterations': "
                          f"{calibration['target_iterations']} iterations are beyond the "
                          f"ILC's budget (ilc/iterations = {budget})")
    for i, name in enumerate(calibration["candidates"]):
        if name not in ev["difficulty"]["settings"]:
            raise ConfigError(f"config key 'evidence/calibration/candidates/{i}': {name!r} is "
                              "not a setting of evidence/difficulty/settings")
    for key in ("levels", "benchmark"):
        for i, name in enumerate(ev["difficulty"].get(key) or []):
            if name not in ev["difficulty"]["settings"]:
                raise ConfigError(f"config key 'evidence/difficulty/{key}/{i}': {name!r} is not "
                                  "a setting of evidence/difficulty/settings")
    unmodelled = ev["unmodelled"]
    for kind, names in unmodelled["candidates"].items():
        for i, name in enumerate(names):
            if name not in ev["difficulty"]["settings"]:
                raise ConfigError(f"config key 'evidence/unmodelled/candidates/{kind}/{i}': "
                                  f"{name!r} is not a setting of evidence/difficulty/settings")
    every = [n for names in unmodelled["candidates"].values() for n in names]
    for i, name in enumerate(unmodelled["chosen"] or []):
        if name not in every:
            raise ConfigError(f"config key 'evidence/unmodelled/chosen/{i}': {name!r} is not "
                              "among evidence/unmodelled/candidates")
    if calibration["chosen"] is not None and calibration["chosen"] not in calibration["candidates"]:
        raise ConfigError(f"config key 'evidence/calibration/chosen': {calibration['chosen']!r} "
                          "is not among evidence/calibration/candidates")
    lo, hi = (int(d) for d in ev["reading"]["identification"]["delay_ticks"])
    delays = [("simulator/consistent", config["simulator"]["consistent"]["delay_ticks"]),
              *((f"evidence/priors/{name}", shift["delay_ticks"])
                for name, shift in ev["priors"].items() if "delay_ticks" in shift)]
    if lo > hi:
        raise ConfigError(f"config key 'evidence/reading/identification/delay_ticks': "
                          f"[{lo}, {hi}] is not a range (lowest first)")
    for key, delay in delays:
        if not lo <= int(delay) <= hi:
            raise ConfigError(f"config key 'evidence/reading/identification/delay_ticks': "
                              f"[{lo}, {hi}] does not contain the prior's delay of {delay} "
                              f"ticks ({key}/delay_ticks)")
    virtual_tasks = [int(t) for t in ev["reading"]["virtual_tasks"]]
    for i, t in enumerate(virtual_tasks):
        if t > n_tasks:
            raise ConfigError(f"config key 'evidence/reading/virtual_tasks/{i}': no task {t} "
                              f"among the {n_tasks} tasks")
    example = [i + 1 for i, t in enumerate(config["tasks"])
               if Task.from_dict(t) == Task.from_dict(config["example_task"])]
    if example and example[0] not in virtual_tasks:
        raise ConfigError(f"config key 'evidence/reading/virtual_tasks': {virtual_tasks} must "
                          f"include the example task (task {example[0]})")
    sim = config["simulator"]
    per_shard = int(sim["samples"]) // int(sim["shards"])
    for i, n in enumerate(ev["reading"]["variants"]["samples"]):
        if int(n) <= int(sim["samples"]) or int(n) % per_shard:
            raise ConfigError(f"config key 'evidence/reading/variants/samples/{i}': {n} samples "
                              f"must be more than simulator/samples ({sim['samples']}) and whole "
                              f"shards of {per_shard}")
    variants = {f"burner_consistent_n{int(n)}" for n in ev["reading"]["variants"]["samples"]}
    variants.add(f"burner_consistent_ensemble{int(ev['reading']['variants']['ensemble'])}")
    variants.update(("param_network", "burner_consistent_informed"))  # the physics-aware ones
    for i, name in enumerate(ev["reading"]["chosen"]):
        if name not in variants:
            raise ConfigError(f"config key 'evidence/reading/chosen/{i}': {name!r} is not a "
                              f"variant of evidence/reading/variants ({sorted(variants)})")
    for i, name in enumerate(ev["reading"].get("twin_settings") or []):
        if name != calibration["chosen"] and name not in (ev["difficulty"].get("levels") or []):
            raise ConfigError(f"config key 'evidence/reading/twin_settings/{i}': {name!r} is "
                              "neither evidence/calibration/chosen nor one of "
                              "evidence/difficulty/levels")
    repeats = ev["reading"].get("repeats") or {"settings": []}
    for i, name in enumerate(repeats["settings"]):
        where = f"config key 'evidence/reading/repeats/settings/{i}'"
        if name not in ev["difficulty"]["settings"]:
            raise ConfigError(f"{where}: {name!r} is not a setting of "
                              "evidence/difficulty/settings")
        variation = ev["difficulty"]["settings"][name].get("variation", {})
        if not any(float(v) > 0 for v in variation.values()):
            raise ConfigError(f"{where}: {name!r} has no trial-to-trial variation "
                              f"(evidence/difficulty/settings/{name}/variation): its burner runs "
                              "would repeat exactly")
    check_conditions(ev, calibration["chosen"], float(config["network"]["real_weight"]))
    fleet_data = ev["reading"]["fleet_data"]
    for i, name in enumerate(fleet_data["priors"]):
        if name not in ev["priors"]:
            raise ConfigError(f"config key 'evidence/reading/fleet_data/priors/{i}': {name!r} is "
                              f"not a prior of evidence/priors ({sorted(ev['priors'])})")
    if int(ev["fraction_splits"]) > len(ev["split_seeds"]):
        raise ConfigError(f"config key 'evidence/fraction_splits': {ev['fraction_splits']} "
                          f"exceeds the {len(ev['split_seeds'])} split seeds")


def check_conditions(ev: dict, calibrated: str | None, real_weight: float) -> None:
    """The conditions table: settings that have study roots, starts whose networks the
    evidence defines, references among its starts."""
    conditions = ev["reading"].get("conditions")
    if not conditions:
        return
    roots = {calibrated, *(ev["difficulty"].get("levels") or []),
             *(ev["unmodelled"]["chosen"] or [])}
    for i, name in enumerate(conditions["settings"]):
        if name not in roots:
            raise ConfigError(f"config key 'evidence/reading/conditions/settings/{i}': {name!r} "
                              "is neither evidence/calibration/chosen nor one of "
                              "evidence/difficulty/levels or evidence/unmodelled/chosen")
    samples = {int(n) for n in ev["reading"]["variants"]["samples"]}
    weights = {float(w) for w in ev["reading"]["fleet_data"]["real_weights"]} - {0.0, real_weight}
    for i, method in enumerate(conditions["methods"]):
        where = f"config key 'evidence/reading/conditions/methods/{i}'"
        size = method.removeprefix("burner_consistent_n")
        if size != method and int(size) not in samples:
            raise ConfigError(f"{where}: {method!r} is not a size of "
                              f"evidence/reading/variants/samples ({sorted(samples)})")
        weight = method.removeprefix("burner_consistent_w")
        if weight != method and float(weight) not in weights:
            raise ConfigError(f"{where}: {method!r} is not a weight of "
                              "evidence/reading/fleet_data/real_weights other than 0 and "
                              f"network/real_weight ({sorted(int(w) for w in weights)})")
    for i, ref in enumerate(conditions["references"]):
        if ref not in conditions["methods"]:
            raise ConfigError(f"config key 'evidence/reading/conditions/references/{i}': {ref!r} "
                              "is not among evidence/reading/conditions/methods")


def check_integration_steps(config: dict) -> None:
    """The plant's RK4 step must resolve the torque lag and the play contact of every system.

    RK4 is stable for real eigenvalues down to about -2.8 / h and imaginary ones up to 2.8 / h;
    the checks keep a margin: h / T_lag <= 1/3 and omega_contact h <= 2.
    """
    import numpy as np

    from ..control.model import crank_terms

    sim = config["simulation"]
    h = float(config["dt"]) / int(sim["ticks_per_sample"]) / int(sim["substeps_per_tick"])
    for i, entry in enumerate(config["systems"]):
        t_lag = float(entry["drive"]["T_lag"])
        if h > t_lag / 3:
            raise ConfigError(
                f"config key 'systems/{i}/drive/T_lag': {t_lag} s is too short for the RK4 step "
                f"of {h:g} s (need T_lag >= 3 h; raise simulation/substeps_per_tick)")
        mech = {**entry["mechanics"], **entry["friction"], "k_t": entry["drive"]["k_t"]}
        params = ModelParams.from_dict(mech)
        j_crank = float(crank_terms()(np.pi, params.vector())[0])
        reduced = params.Jm * j_crank / (params.Jm + j_crank)
        omega = np.sqrt(float(entry["play"]["stiffness"]) / reduced)
        if omega * h > 2:
            raise ConfigError(
                f"config key 'systems/{i}/play/stiffness': the contact mode ({omega:.0f} rad/s) "
                f"is too stiff for the RK4 step of {h:g} s (need omega h <= 2; raise "
                "simulation/substeps_per_tick)")


def check_fleet_distribution(config: dict) -> None:
    """Every range of the fleet's distribution is finite, its low end at or below its high end."""
    bad = check_distribution(config["fleet"]["distribution"])
    if bad:
        key, low, high = bad[0]
        raise ConfigError(f"config key '{key}': [{low}, {high}] is not a finite range with "
                          "low <= high")


def build_systems(config: dict) -> None:
    """Resolve ``systems`` in place: the generated fleet when ``fleet/machines`` is set, then
    every machine at the fleet's mismatch and variation (``fleet.hardened_systems``; unchanged at
    scales of 1 and no variation). Once per config: a second call on resolved written systems
    would stretch their mismatch again."""
    if is_generated(config):
        check_fleet_distribution(config)
        config["systems"] = draw_fleet(config)
    bad = check_difficulty(config)
    if bad:
        key, reason = bad[0]
        raise ConfigError(f"config key '{key}': {reason}")
    config["systems"] = hardened_systems(config)


def validate(config: dict, schema_path: str | Path) -> None:
    """Schema validation, the resolved systems (validated like written ones), then the
    cross-field checks. Builds the ``systems`` in place (``build_systems``)."""
    schema = load_schema(schema_path)
    validate_schema(config, schema)
    written = config["systems"]
    build_systems(config)
    if config["systems"] is not written:  # drawn or hardened machines, validated as if written
        validate_schema(config, schema)
    check_config(config)
