"""The ``identified`` start's reading of a machine: its burner run fitted by identification.

What the consistent simulator draws (mechanics and k_t about P-hat, Coulomb friction, drive lag,
play; ``identification_prior``) is fitted to the machine's burner run by
``control.identification.identify`` on the rigs' known closed loop (the PID, the play contact,
the burner run's inputs), the delay by trying each integer of a range. No fleet data: a
machine's burner run alone. The held-out virtual machines on which the fit meets a known truth
are ``virtual``'s.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from ..control.identification import (
    Identified,
    Prior,
    identify,
    measurement_std,
    with_parameters,
)
from ..control.model import ModelParams
from ..control.plant import PlantParams, Structure
from ..control.sensitivity import x_slider_sensitivity
from ..control.tasks import Task, tau_from_p
from .simulator import PERTURBED, priors
from .virtual import config_plant

# Every parameter the fit may read, in its order (``identification_prior``'s rows): a prior
# fits those of them with a spread. The compiled sensitivities take them all.
CANDIDATES = (*PERTURBED, "tau_c", "f_c", "T_lag", "play")


def identification_prior(sim: dict, nominal: ModelParams, tick: float, substeps: int,
                         sigmas: float) -> Prior:
    """The consistent simulator's draws as the fit's prior: mechanics and k_t relative to P-hat,
    Coulomb friction, drive lag and play (a parameter with a standard deviation of 0 is not
    fitted). The search range is the mean +- ``sigmas`` standard deviations, clipped where the
    simulator clips its draws (mechanics at 5% of P-hat, friction at 0, the lag at 3 RK4 steps
    of a ``tick`` of ``substeps``); the play at a thousandth of its mean (the fit keeps the
    play's structure)."""
    prior = priors(sim)
    rows = []  # name, mean, std, physical floor
    for key in PERTURBED:
        value = getattr(nominal, key)
        rows.append((key, value, value * float(sim["relative_std"].get(key, 0.0)), 0.05 * value))
    for key in ("tau_c", "f_c"):
        rows.append((key, float(prior["friction_mean"][key]), float(prior["friction_std"][key]),
                     0.0))
    rows.append(("T_lag", float(prior["T_lag"][0]), float(prior["T_lag"][1]), 3 * tick / substeps))
    rows.append(("play", float(prior["play"][0]), float(prior["play"][1]),
                 1e-3 * float(prior["play"][0])))
    rows = [r for r in rows if r[2] > 0]
    mean = np.array([r[1] for r in rows])
    std = np.array([r[2] for r in rows])
    floor = np.array([r[3] for r in rows])
    return Prior(names=tuple(r[0] for r in rows), mean=mean, std=std,
                 lower=np.maximum(mean - sigmas * std, floor), upper=mean + sigmas * std)


def identification_template(sim: dict, nominal: ModelParams) -> PlantParams:
    """What the fit knows of every machine: the rigs' PID and play contact, P-hat's friction
    smoothing; no encoder rounding (the fitted run is smooth in the parameters)."""
    pid, ex, prior = sim["pid"], sim["plant_extras"], priors(sim)
    return PlantParams(model=nominal, play=float(prior["play"][0]), k_play=float(ex["stiffness"]),
                       c_play=float(ex["damping"]), T_lag=float(prior["T_lag"][0]),
                       delay_ticks=int(prior["delay_ticks"]), Kp=float(pid["Kp"]),
                       Ki=float(pid["Ki"]), Kd=float(pid["Kd"]), cpr=0)


def fit_structures(config: dict) -> list[Structure]:
    """The plant structures the fit simulates: play and lag, no encoder, each delay tried."""
    lo, hi = config["evidence"]["reading"]["identification"]["delay_ticks"]
    substeps = int(config["simulation"]["substeps_per_tick"])
    return [Structure(d, substeps, True, True, False) for d in range(int(lo), int(hi) + 1)]


def fit_prior(config: dict) -> Prior:
    """The fit's prior and search range of a study config (its consistent simulator's draws)."""
    sim = {**config["simulator"], "fidelity": "consistent"}
    tps = int(config["simulation"]["ticks_per_sample"])
    return identification_prior(sim, ModelParams.from_dict(config["model"]),
                                float(config["dt"]) / tps,
                                int(config["simulation"]["substeps_per_tick"]),
                                float(config["evidence"]["reading"]["identification"]["sigmas"]))


def fit_burner_run(config: dict, measured: np.ndarray, default: tuple[np.ndarray, np.ndarray],
                   rollouts: dict[str, str] | None = None,
                   sensitivities: dict[str, str] | None = None,
                   progress: Callable[[int, float], None] | None = None,
                   noise_std: float | None = None) -> Identified:
    """The consistent simulator's parameters of the machine whose burner run is ``measured``.

    ``config``: the study config, its ``simulator`` the consistent simulator's (its priors are
    the fit's); ``default``: the burner run's (p, theta_ref); ``rollouts`` and
    ``sensitivities``: compiled rollouts and sensitivity functions (of ``CANDIDATES``) by
    structure key (``fit_structures``); ``progress``: as ``identify``'s; ``noise_std``: the
    standard deviation of ``measured``'s error [m], the encoder's rounding
    (``rounding_std``) when None.
    """
    rollouts = rollouts or {}
    sensitivities = sensitivities or {}
    sim = {**config["simulator"], "fidelity": "consistent"}
    settings = config["evidence"]["reading"]["identification"]
    nominal = ModelParams.from_dict(config["model"])
    prior = fit_prior(config)
    reference = Task.from_dict(config["example_task"])
    p, theta_ref = default
    tau_ff = tau_from_p(p, reference, int(config["N"]))

    def simulate(machine: PlantParams) -> np.ndarray:
        return config_plant(config, machine, rollouts).run(tau_ff, theta_ref).x_slider

    columns = [CANDIDATES.index(k) for k in prior.names]

    def sensitivity(machine: PlantParams) -> np.ndarray:
        plant = config_plant(config, machine, rollouts)
        library = sensitivities.get(plant.structure.key)
        if library is None:  # CasADi's virtual machine: only the prior's parameters
            return x_slider_sensitivity(plant, tau_ff, theta_ref, prior.names)[1]
        return x_slider_sensitivity(plant, tau_ff, theta_ref, CANDIDATES, library)[1][:, columns]

    lo, hi = (int(d) for d in settings["delay_ticks"])
    sigma = rounding_std(config) if noise_std is None else float(noise_std)
    return identify(measured, identification_template(sim, nominal), prior,
                    list(range(lo, hi + 1)), simulate, sensitivity, sigma,
                    int(settings["max_evaluations"]), progress)


def rounding_std(config: dict) -> float:
    """The standard deviation of the encoder's rounding in a burner run's x_slider [m]: one
    count of the consistent simulator's encoder through the nominal crank (``measurement_std``)."""
    return measurement_std(int(config["simulator"]["plant_extras"]["cpr"]),
                           ModelParams.from_dict(config["model"]).l1)


def truth(machine: PlantParams, names: tuple[str, ...]) -> dict[str, float]:
    """The named parameters of a machine (ModelParams fields, T_lag, play) and its delay."""
    values = {**dataclasses.asdict(machine.model), "T_lag": machine.T_lag, "play": machine.play}
    return {**{k: float(values[k]) for k in names}, "delay_ticks": int(machine.delay_ticks)}


def fitted_machine(sim: dict, nominal: ModelParams, fit: dict) -> PlantParams:
    """The machine as a fit document (``Identified.to_dict``) reads it."""
    names = tuple(fit["parameters"])
    return with_parameters(identification_template(sim, nominal), names,
                           np.array([fit["parameters"][k] for k in names]),
                           int(fit["delay_ticks"]))
