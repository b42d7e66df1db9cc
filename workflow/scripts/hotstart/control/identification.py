"""Identification of a machine from one closed-loop run: its burner run.

The plant's structure is known (``plant.py``: the slider-crank with Coulomb friction, play, a
drive with a torque constant, a first-order lag and a delay of whole controller ticks, the known
PID); its parameters are not. ``identify`` fits them to the measured x_slider of one run with
known inputs (the burner run's feedforward and reference) by maximum a posteriori least squares
under a normal prior: the residuals are the run's samples over the measurement's standard
deviation and each parameter's distance from its prior mean in prior standard deviations. The
search range is the prior mean plus or minus a number of prior standard deviations, clipped to
physical bounds; the fit starts at the prior mean. The delay is an integer: each delay of a
range is fitted and the one with the lowest objective kept.

The simulated run of the fit has no encoder quantization (a rounded reading is piecewise
constant in the parameters, so it has no useful derivative); the measurement's standard
deviation is that rounding's, one count through the crank over sqrt(12). The Jacobian of the
residuals is exact: the run's forward sensitivities to the parameters (``sensitivity``), not
finite differences. The curvature of the objective at the fit (Gauss-Newton, J^T J, from the same
Jacobian) gives each parameter's posterior standard deviation: near its prior's, the run does
not determine it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .model import ModelParams
from .plant import PlantParams

DRIVE_PARAMETERS = ("T_lag", "play")  # fitted PlantParams fields; the others are ModelParams'


@dataclass(frozen=True)
class Prior:
    """Normal prior and search range of the fitted parameters, by name.

    A name is a ``ModelParams`` field or one of ``DRIVE_PARAMETERS``; ``lower`` and ``upper``
    bound the search (they must contain the mean).
    """

    names: tuple[str, ...]
    mean: np.ndarray
    std: np.ndarray
    lower: np.ndarray
    upper: np.ndarray

    def __post_init__(self) -> None:
        unknown = [k for k in self.names
                   if k not in ModelParams.names() and k not in DRIVE_PARAMETERS]
        if unknown:
            raise ValueError(f"not a fitted machine parameter: {', '.join(unknown)}")
        for k, m, s, lo, hi in zip(self.names, self.mean, self.std, self.lower, self.upper,
                                   strict=True):
            if not s > 0:
                raise ValueError(f"prior of {k}: standard deviation {s} is not above 0")
            if not lo <= m <= hi:
                raise ValueError(f"prior of {k}: search range [{lo}, {hi}] does not contain "
                                 f"the prior mean {m}")

    def values(self, z: np.ndarray) -> np.ndarray:
        """Parameter values of the normalized vector z (prior standard deviations from the
        mean)."""
        return self.mean + self.std * np.asarray(z, dtype=float)


def with_parameters(template: PlantParams, names: tuple[str, ...], values: np.ndarray,
                    delay_ticks: int) -> PlantParams:
    """``template`` with the named parameters set to ``values`` and the delay ``delay_ticks``."""
    model = {k: float(v) for k, v in zip(names, values, strict=True) if k in ModelParams.names()}
    drive = {k: float(v) for k, v in zip(names, values, strict=True) if k in DRIVE_PARAMETERS}
    return dataclasses.replace(template, model=dataclasses.replace(template.model, **model),
                               delay_ticks=int(delay_ticks), **drive)


@dataclass
class Identified:
    """The fit: the parameters at the best delay, their posterior standard deviations (Laplace,
    Gauss-Newton curvature) and the objective at every delay tried."""

    names: tuple[str, ...]
    values: np.ndarray
    posterior_std: np.ndarray
    prior_mean: np.ndarray
    prior_std: np.ndarray
    delay_ticks: int
    objective: dict[int, float]  # 0.5 * sum of squared residuals, data and prior, per delay
    rms: dict[int, float]  # rms data residual [m] per delay
    success: bool
    status: str
    evaluations: int  # simulated runs of the residuals, every delay's
    jacobians: int  # sensitivity runs (one per Jacobian), every delay's

    def machine(self, template: PlantParams) -> PlantParams:
        """``template`` with the fitted parameters and delay."""
        return with_parameters(template, self.names, self.values, self.delay_ticks)

    def to_dict(self) -> dict:
        return {
            "parameters": {k: float(v) for k, v in zip(self.names, self.values, strict=True)},
            "posterior_std": {k: float(v)
                              for k, v in zip(self.names, self.posterior_std, strict=True)},
            "prior_mean": {k: float(v) for k, v in zip(self.names, self.prior_mean, strict=True)},
            "prior_std": {k: float(v) for k, v in zip(self.names, self.prior_std, strict=True)},
            "delay_ticks": int(self.delay_ticks),
            "objective": {str(d): float(v) for d, v in self.objective.items()},
            "rms": {str(d): float(v) for d, v in self.rms.items()},
            "success": bool(self.success), "status": self.status,
            "evaluations": int(self.evaluations), "jacobians": int(self.jacobians),
        }


def measurement_std(cpr: int, crank: float) -> float:
    """Standard deviation of the encoder's rounding in x_slider: one count through the crank
    (its largest effect) over sqrt(12)."""
    return float(crank * 2 * np.pi / cpr / np.sqrt(12))


def identify(measured: np.ndarray, template: PlantParams, prior: Prior, delays: list[int],
             simulate: Callable[[PlantParams], np.ndarray],
             sensitivity: Callable[[PlantParams], np.ndarray], sigma: float,
             max_evaluations: int = 400,
             progress: Callable[[int, float], None] | None = None) -> Identified:
    """Fit the parameters of ``prior`` and the delay (each of ``delays``) to ``measured``.

    ``simulate``: the run's x_slider on a machine (the known inputs, no quantization);
    ``sensitivity``: its derivatives by the parameters of ``prior`` in their order (N x k);
    ``max_evaluations``: scipy's ``max_nfev`` per delay (runs of the residuals);
    ``template``: the known rest of the machine (PID, play contact, encoder off). A delay whose
    fit fails is kept with its objective; ``success`` is that of the chosen delay.
    ``progress``: called with each delay and its objective once its fit is done.
    """
    from scipy.optimize import least_squares  # only the fit needs it, not the workflow's plan

    measured = np.asarray(measured, dtype=float)
    if not delays:
        raise ValueError("identify: no delay to try")
    lo = (prior.lower - prior.mean) / prior.std
    hi = (prior.upper - prior.mean) / prior.std
    k = len(prior.names)
    fits = {}
    evaluations = jacobians = 0

    def fit(d: int, z0: np.ndarray):
        nonlocal evaluations, jacobians

        def machine(z: np.ndarray) -> PlantParams:
            return with_parameters(template, prior.names, prior.values(z), d)

        def residuals(z: np.ndarray) -> np.ndarray:
            return np.concatenate([(simulate(machine(z)) - measured) / sigma, z])

        def jacobian(z: np.ndarray, *_) -> np.ndarray:
            dx = np.asarray(sensitivity(machine(z)), dtype=float)
            if dx.shape != (measured.size, k):
                raise ValueError(f"identify: sensitivity of shape {dx.shape}, not "
                                 f"{(measured.size, k)}")
            return np.vstack([dx * (prior.std / sigma)[None, :], np.eye(k)])

        res = least_squares(residuals, np.clip(z0, lo, hi), bounds=(lo, hi), method="trf",
                            jac=jacobian, x_scale=1.0, max_nfev=int(max_evaluations))
        evaluations += int(res.nfev)
        jacobians += int(res.njev)
        return res

    for d in sorted(set(int(v) for v in delays)):
        fits[d] = fit(d, np.zeros(k))
        if progress is not None:
            progress(d, float(fits[d].cost))
    best = min(fits, key=lambda d: fits[d].cost)
    res = fits[best]
    jac = res.jac
    try:
        cov = np.linalg.inv(jac.T @ jac)
        post = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    except np.linalg.LinAlgError:
        post = np.full(k, np.nan)
    n = measured.size
    return Identified(
        names=tuple(prior.names), values=prior.values(res.x), posterior_std=post * prior.std,
        prior_mean=np.asarray(prior.mean, dtype=float),
        prior_std=np.asarray(prior.std, dtype=float), delay_ticks=best,
        objective={d: float(r.cost) for d, r in fits.items()},
        rms={d: float(np.sqrt(np.mean(r.fun[:n] ** 2)) * sigma) for d, r in fits.items()},
        success=bool(res.success), status=str(res.message), evaluations=evaluations,
        jacobians=jacobians)
