"""The two-step ILC loop (Sec. II-A), its cost (Eq. 7-8) and the convergence rule (Sec. III-B).

Iteration 1 applies the initialization: the benchmark's control step on P-hat with alpha = 0
(Sec. IV-A), or a hot start (p, theta_ref). Each later iteration i runs the model correction step
on iteration i-1's measured angle and commanded torque, then the control step with alpha_i, and
applies the new p and theta_ref. theta_ref is the control step's predicted angle; only tau_ff =
tau(p) reaches the plant (alpha corrects the model, it is not applied); the correction step sees
the total commanded torque (feedforward + PID), so alpha is pure model error, and E counts the
PID torque too.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .model import ModelParams
from .ocp import ControlStep, CorrectionStep, WarmStart
from .plant import Experiment, Plant
from .tasks import Task, tau_from_p

THETA_END = 3 * np.pi


@dataclass(frozen=True)
class ILCSettings:
    """Settings of the ILC and of its cost and convergence rule."""

    iterations: int = 10
    gamma: float = 1e3
    sigma_theta: float = 1e-3
    sigma_alpha: float = 0.3
    sigma_dalpha: float = 0.3
    cost_tolerance: float = 0.05
    nu_tolerance: float = 2e-2

    @classmethod
    def from_config(cls, d: dict) -> ILCSettings:
        keys = ("iterations", "gamma", "sigma_theta", "sigma_alpha", "sigma_dalpha",
                "cost_tolerance", "nu_tolerance")
        return cls(**{k: d[k] for k in keys})


def constraint_violation(theta: np.ndarray, x_slider: np.ndarray, task: Task) -> np.ndarray:
    """nu (4) of Eq. 8 from measured signals (paper sample k is index k - 1)."""
    n = theta.size
    i_left, i_right = task.constraint_indices(n)
    return np.array([
        abs(theta[n - 1] - THETA_END),
        abs(theta[n - 2] - THETA_END),
        10 * np.pi * np.maximum(0.0, task.x_min - x_slider[i_left]),  # NaN stays NaN
        10 * np.pi * np.maximum(0.0, task.x_min - x_slider[i_right]),
    ])


def cost(tau: np.ndarray, nu: np.ndarray, gamma: float) -> tuple[float, float]:
    """(E, J) with E = tau^T tau (Eq. 5) and J = E + gamma sum(nu) (Eq. 7)."""
    e = float(np.dot(tau, tau))
    return e, e + gamma * float(np.sum(nu))


def iterations_to_converge(J: list[float], nu: list[np.ndarray], cost_tolerance: float = 0.05,
                           nu_tolerance: float = 2e-2) -> int | None:
    """First 1-based iteration from which the rule holds at every later one, else None.

    The rule at iteration i: J_i differs less than cost_tolerance |J_final| from J_final, the last
    iteration's cost, and every nu_i entry is below nu_tolerance (Sec. III-B).
    """
    if not J:
        return None
    final = J[-1]
    ok = [abs(j - final) < cost_tolerance * abs(final)
          and bool(np.all(np.asarray(v) < nu_tolerance)) for j, v in zip(J, nu, strict=True)]
    first = None
    for i in range(len(ok) - 1, -1, -1):
        if not ok[i]:
            break
        first = i + 1
    return first


@dataclass
class Iteration:
    """What one ILC iteration applied and measured."""

    p: np.ndarray
    theta_ref: np.ndarray
    alpha: np.ndarray
    experiment: Experiment
    E: float
    nu: np.ndarray
    J: float


@dataclass
class ILCRun:
    """A whole ILC run: its iterations and the status of every solve."""

    iterations: list[Iteration] = field(default_factory=list)
    solves: list[dict] = field(default_factory=list)
    failed: bool = False

    def J(self) -> list[float]:
        return [it.J for it in self.iterations]

    def nu(self) -> list[np.ndarray]:
        return [it.nu for it in self.iterations]


@dataclass
class ILCState:
    """Where an ILC run stands before a trial: what trial ``trial`` applies (``p``, ``theta_ref``,
    planned with the model correction ``alpha``) and the guesses the next steps start from (the
    control step's primal-dual solution, the last correction step's duals)."""

    trial: int  # 1-based number of the trial that p and theta_ref are for
    p: np.ndarray
    theta_ref: np.ndarray
    alpha: np.ndarray
    control_warm: WarmStart
    correction_warm: WarmStart | None = None

    def to_dict(self) -> dict:
        """A JSON-ready form (floats as Python floats: ``from_dict`` gives the state back
        exactly)."""
        def vec(a):
            return None if a is None else [float(v) for v in np.asarray(a, dtype=float)]

        def warm(w):
            return None if w is None else {"x": vec(w.x), "lam_x": vec(w.lam_x),
                                           "lam_g": vec(w.lam_g)}

        return {"trial": int(self.trial), "p": vec(self.p), "theta_ref": vec(self.theta_ref),
                "alpha": vec(self.alpha), "control_warm": warm(self.control_warm),
                "correction_warm": warm(self.correction_warm)}

    @classmethod
    def from_dict(cls, d: dict) -> ILCState:
        def vec(a):
            return None if a is None else np.asarray(a, dtype=float)

        def warm(w):
            return None if w is None else WarmStart(vec(w["x"]), vec(w["lam_x"]),
                                                    vec(w["lam_g"]))

        return cls(int(d["trial"]), vec(d["p"]), vec(d["theta_ref"]), vec(d["alpha"]),
                   warm(d["control_warm"]), warm(d["correction_warm"]))


def ilc_start(task: Task, model: ModelParams, control: ControlStep,
              init: tuple[np.ndarray, np.ndarray] | None = None,
              alpha0: np.ndarray | None = None) -> tuple[ILCState | None, list[dict]]:
    """The state before trial 1 and the status of its solves (None when the benchmark's control
    step fails). ``init``, ``alpha0``: as ``run_ilc``'s."""
    n = control.n
    alpha = np.zeros(n) if alpha0 is None else np.array(alpha0, dtype=float)
    if alpha.shape != (n,):
        raise ValueError(f"alpha0 has shape {alpha.shape}, the task has {n} samples")
    if init is not None:
        p, theta_ref = np.asarray(init[0], dtype=float), np.asarray(init[1], dtype=float)
        warm = control.warm_start(task, p, theta_ref)  # as the benchmark warm-starts from its own
        return ILCState(1, p, theta_ref, alpha, warm), []
    sol = control.solve(task, model, alpha)
    solves = [{"iteration": 1, "step": "control", **sol.info.to_dict()}]
    if not sol.info.success:
        return None, solves
    return ILCState(1, sol.p, sol.theta_ref, alpha, sol.warm), solves


def ilc_next(state: ILCState, measured: Experiment, model: ModelParams, task: Task,
             control: ControlStep, correction: CorrectionStep,
             settings: ILCSettings) -> tuple[ILCState | None, list[dict]]:
    """The state before trial ``state.trial + 1`` from trial ``state.trial``'s measured angle
    and commanded torque: the model correction step, then the control step with its alpha.
    Returns the status of both solves; the state is None when one fails after its retry."""
    i = state.trial + 1
    sigma = (settings.sigma_theta, settings.sigma_alpha, settings.sigma_dalpha)
    corr = correction.solve(measured.tau, measured.theta, state.alpha, model, sigma,
                            state.correction_warm)
    solves = [{"iteration": i, "step": "correction", **corr.info.to_dict()}]
    if not corr.info.success:
        return None, solves
    sol = control.solve(task, model, corr.alpha, state.control_warm)
    solves.append({"iteration": i, "step": "control", **sol.info.to_dict()})
    if not sol.info.success:
        return None, solves
    return ILCState(i, sol.p, sol.theta_ref, corr.alpha, sol.warm, corr.warm), solves


def measure(measured: Experiment, state: ILCState, task: Task, gamma: float) -> Iteration:
    """The iteration of trial ``state.trial``: what it applied and its E, nu and J (Eq. 5-8)."""
    nu = constraint_violation(measured.theta, measured.x_slider, task)
    e, j = cost(measured.tau, nu, gamma)
    return Iteration(p=np.asarray(state.p, dtype=float), theta_ref=state.theta_ref,
                     alpha=state.alpha.copy(), experiment=measured, E=e, nu=nu, J=j)


def run_ilc(task: Task, model: ModelParams, plant: Plant, control: ControlStep,
            correction: CorrectionStep, settings: ILCSettings,
            init: tuple[np.ndarray, np.ndarray] | None = None,
            seed: list[int] | None = None,
            alpha0: np.ndarray | None = None) -> ILCRun:
    """Run ``settings.iterations`` ILC iterations of ``task`` on ``plant``.

    ``init`` = (p, theta_ref) hot-starts iteration 1; without it iteration 1 is the benchmark
    (control step on P-hat, alpha = 0). ``alpha0``: the model correction the start was planned
    with (zero by default); the first correction step starts from it and is pulled toward it,
    as every later one is toward its predecessor. A solve that still fails after its retry ends
    the run: its status is recorded and ``failed`` is set; the iterations done so far are kept.
    ``seed``: the run's seed; iteration i is the trial [*seed, i] of a machine that varies from
    trial to trial, so every run of a pair (benchmark or hot start) meets the same variation at
    the same iteration. Each trial is ``ilc_start`` or ``ilc_next``, then the plant, then
    ``measure``: the steps a rig in the loop takes one at a time.
    """
    run = ILCRun()
    state, solves = ilc_start(task, model, control, init, alpha0)
    run.solves.extend(solves)
    for i in range(1, settings.iterations + 1):
        if state is not None and i > 1:
            state, solves = ilc_next(state, run.iterations[-1].experiment, model, task, control,
                                     correction, settings)
            run.solves.extend(solves)
        if state is None:
            run.failed = True
            return run
        trial = None if seed is None else [*seed, i]
        exp = plant.run(tau_from_p(state.p, task, control.n), state.theta_ref, trial)
        run.iterations.append(measure(exp, state, task, settings.gamma))
    return run
