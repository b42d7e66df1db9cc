"""The two optimization steps of the two-step ILC (Sec. II-A), each built once and reused.

Control step (Eq. 2, 5, 6): minimize E = tau^T tau over p subject to y = P-hat(tau + alpha), the
slider constraints x_slider >= x_min at samples k_left and N - k_right and the boundary conditions
theta(1) = pi, theta(N) = 3 pi with zero speed at both ends. Model correction step (Eq. 3): the
non-parametric input correction alpha that makes P-hat(u + alpha) reproduce the measured angle,
regularized toward the previous alpha and in its change along time.

Everything that changes between tasks, machines and iterations (alpha, the interpolation matrix M,
the constraint samples, x_min, the model parameters, the measured signals) is an NLP parameter, so
one solver serves every call. Both NLPs use multiple shooting: the states are decision variables.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .codegen import compile_c
from .model import N_PARAMS, ModelParams, dynamics, geometry, rk4_step
from .tasks import Task, interpolation_matrix

THETA_START, THETA_END = np.pi, 3 * np.pi
SYM = ca.MX


def ipopt_options(max_iter: int = 3000, tol: float = 1e-8, warm: bool = False) -> dict:
    """Quiet IPOPT with MUMPS (the casadi wheel has no HSL solvers).

    ``warm``: start from given primal and dual values (the previous ILC iteration's solution)
    with a small barrier parameter and bound pushes, instead of IPOPT's own initialization.
    """
    opts = {
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",
        "print_time": False,
        "ipopt.max_iter": int(max_iter),
        "ipopt.tol": float(tol),
        "ipopt.linear_solver": "mumps",
    }
    if warm:
        opts.update({
            "ipopt.warm_start_init_point": "yes",
            "ipopt.mu_init": 1e-6,
            "ipopt.warm_start_bound_push": 1e-9,
            "ipopt.warm_start_mult_bound_push": 1e-9,
            "ipopt.warm_start_slack_bound_push": 1e-9,
        })
    return opts


@dataclass
class WarmStart:
    """An initial guess: primal values, and the duals of a previous solve if known."""

    x: np.ndarray
    lam_x: np.ndarray | None = None
    lam_g: np.ndarray | None = None

    @classmethod
    def of(cls, sol: dict) -> WarmStart:
        """The primal and dual solution of an nlpsol call, as a guess for the next solve."""
        return cls(*(np.array(sol[k]).ravel() for k in ("x", "lam_x", "lam_g")))


@dataclass
class SolveInfo:
    """Outcome of one NLP solve (after at most one retry)."""

    status: str
    success: bool
    iterations: int
    attempts: int

    def to_dict(self) -> dict:
        return {"status": self.status, "success": self.success,
                "iterations": self.iterations, "attempts": self.attempts}


@dataclass
class ControlSolution:
    """Result of a control step: p, the predicted state trajectory and the torque."""

    p: np.ndarray
    theta_ref: np.ndarray
    omega: np.ndarray
    tau_ff: np.ndarray
    info: SolveInfo
    warm: WarmStart = field(repr=False)  # the primal and dual solution, a guess for the next


@dataclass
class CorrectionSolution:
    """Result of a model correction step."""

    alpha: np.ndarray
    theta_model: np.ndarray
    info: SolveInfo
    warm: WarmStart = field(repr=False)


def linear_guess(n: int, dt: float) -> np.ndarray:
    """States (2 x N) of a constant-speed sweep from pi to 3 pi."""
    theta = np.linspace(THETA_START, THETA_END, n)
    omega = np.full(n, (THETA_END - THETA_START) / ((n - 1) * dt))
    return np.vstack([theta, omega])


def cosine_guess(n: int, dt: float) -> np.ndarray:
    """States (2 x N) of a rest-to-rest cosine sweep from pi to 3 pi (the retry guess)."""
    s = np.linspace(0.0, 1.0, n)
    span = THETA_END - THETA_START
    theta = THETA_START + span * 0.5 * (1 - np.cos(np.pi * s))
    omega = span * 0.5 * np.pi * np.sin(np.pi * s) / ((n - 1) * dt)
    return np.vstack([theta, omega])


class Solvers:
    """One NLP's IPOPT instances: cold (IPOPT's initialization) and, if enabled, dual-warm."""

    def __init__(self, name: str, nlp: dict | str, max_iter: int, tol: float,
                 dual_warm_start: bool) -> None:
        self._args = (name, "ipopt", nlp)
        self.cold = ca.nlpsol(*self._args, ipopt_options(max_iter, tol))
        self._warm_options = ipopt_options(max_iter, tol, warm=True) if dual_warm_start else None
        self._warm: ca.Function | None = None

    def solve(self, guesses: list[WarmStart], **kw) -> tuple[dict, SolveInfo]:
        """Solve from the first guess; on failure retry once from the second.

        A guess with duals uses the dual-warm instance (built on first use), if enabled.
        """
        attempts = 0
        for guess in guesses[:2]:
            attempts += 1
            solver, args = self.cold, {"x0": guess.x}
            if guess.lam_g is not None and self._warm_options is not None:
                if self._warm is None:
                    self._warm = ca.nlpsol(*self._args, self._warm_options)
                solver = self._warm
                args.update(lam_x0=guess.lam_x, lam_g0=guess.lam_g)
            sol = solver(**args, **kw)
            stats = solver.stats()
            if stats["success"]:
                break
        info = SolveInfo(str(stats.get("return_status", "unknown")), bool(stats["success"]),
                         int(stats.get("iter_count", -1)), attempts)
        return sol, info


class ControlStep:
    """The control step NLP (Eq. 2, 5, 6) for horizon N, built once.

    Variables: states X (2 x N), p (4), torque samples U (N) linked by U = M p.
    Parameters: alpha (N), M (N x 4) and the model parameters; the constraint samples and x_min
    enter as bounds of x_slider.
    """

    name = "control_step"

    def __init__(self, n: int, dt: float, substeps: int = 1, max_iter: int = 3000,
                 tol: float = 1e-8, library: str | None = None,
                 dual_warm_start: bool = True) -> None:
        self.n, self.dt, self.substeps = n, dt, substeps
        nlp = library if library is not None else self.nlp()
        self._solvers = Solvers(self.name, nlp, max_iter, tol, dual_warm_start)
        n_eq = n + 2 * (n - 1)
        self._n_eq = n_eq
        self._ubg = np.concatenate([np.zeros(n_eq), np.full(n, np.inf)])
        lbx = np.full(2 * n + 4 + n, -np.inf)
        ubx = np.full(lbx.size, np.inf)
        for idx, val in ((0, THETA_START), (1, 0.0), (2 * n - 2, THETA_END), (2 * n - 1, 0.0)):
            lbx[idx] = ubx[idx] = val
        self._lbx, self._ubx = lbx, ubx

    def nlp(self) -> dict:
        """The NLP as CasADi expressions (MX, the model step mapped over the horizon)."""
        n = self.n
        step = rk4_step(dynamics(), self.dt, self.substeps).map(n - 1)
        x = SYM.sym("X", 2, n)
        p = SYM.sym("p", 4)
        u = SYM.sym("U", n)
        alpha = SYM.sym("alpha", n)
        m = SYM.sym("M", n, 4)
        mp = SYM.sym("mp", N_PARAMS)
        names = ModelParams.names()
        _, xs = geometry(x[0, :].T, mp[names.index("l1")], mp[names.index("l2")])
        gaps = x[:, 1:] - step(x[:, : n - 1], (u + alpha)[: n - 1].T, ca.repmat(mp, 1, n - 1))
        # x_slider at every sample; the task's two constraint samples get lower bound x_min through
        # lbg, the others none, so the constraint Jacobian stays diagonal in theta.
        g = ca.vertcat(u - m @ p, ca.vec(gaps), xs)
        w = ca.vertcat(ca.vec(x), p, u)
        par = ca.vertcat(alpha, ca.vec(m), mp)
        return {"x": w, "p": par, "f": ca.dot(u, u), "g": g}

    def _pack(self, states: np.ndarray, p: np.ndarray, task: Task) -> np.ndarray:
        u = interpolation_matrix(task, self.n) @ p
        return np.concatenate([states.T.ravel(), p, u])

    def warm_start(self, task: Task, p: np.ndarray, theta: np.ndarray) -> WarmStart:
        """An initial guess from a known (p, theta) trajectory, e.g. a hot start's prediction."""
        omega = np.gradient(np.asarray(theta, dtype=float), self.dt)
        return WarmStart(self._pack(np.vstack([theta, omega]), np.asarray(p, dtype=float), task))

    def solve(self, task: Task, params: ModelParams, alpha: np.ndarray | None = None,
              warm: WarmStart | None = None) -> ControlSolution:
        """Optimal p and theta_ref for ``task`` on the model corrected by ``alpha``.

        ``warm``: the initial guess, e.g. the previous iteration's ``solution.warm``; without
        it a constant-speed sweep (retry: a cosine sweep).
        """
        n = self.n
        alpha = np.zeros(n) if alpha is None else np.asarray(alpha, dtype=float)
        m = interpolation_matrix(task, n)
        lbg = np.concatenate([np.zeros(self._n_eq), np.full(n, -np.inf)])
        lbg[self._n_eq + np.array(task.constraint_indices(n))] = task.x_min
        par = np.concatenate([alpha, m.T.ravel(), params.vector()])
        cold = WarmStart(self._pack(linear_guess(n, self.dt), np.zeros(4), task))
        retry = WarmStart(self._pack(cosine_guess(n, self.dt), np.zeros(4), task))
        guesses = [cold, retry] if warm is None else [warm, cold]
        sol, info = self._solvers.solve(guesses, p=par, lbx=self._lbx, ubx=self._ubx, lbg=lbg,
                                        ubg=self._ubg)
        start = WarmStart.of(sol)
        states = start.x[: 2 * n].reshape(n, 2).T
        p = start.x[2 * n: 2 * n + 4]
        return ControlSolution(p=p, theta_ref=states[0].copy(), omega=states[1].copy(),
                               tau_ff=m @ p, info=info, warm=start)


class CorrectionStep:
    """The model correction step (Eq. 3) for horizon N, built once.

    Minimizes sum((theta_meas - theta)/sigma_theta)^2 + sum((alpha - alpha_prev)/sigma_alpha)^2
    + sum(diff(alpha)/sigma_dalpha)^2 subject to theta = P-hat(u + alpha) from rest at pi.
    """

    name = "correction_step"

    def __init__(self, n: int, dt: float, substeps: int = 1, max_iter: int = 3000,
                 tol: float = 1e-8, library: str | None = None,
                 dual_warm_start: bool = True) -> None:
        self.n, self.dt, self.substeps = n, dt, substeps
        nlp = library if library is not None else self.nlp()
        self._solvers = Solvers(self.name, nlp, max_iter, tol, dual_warm_start)
        self._nw = 3 * n
        self._ng = 2 * (n - 1)
        lbx = np.full(self._nw, -np.inf)
        ubx = np.full(self._nw, np.inf)
        lbx[0] = ubx[0] = THETA_START
        lbx[1] = ubx[1] = 0.0
        self._lbx, self._ubx = lbx, ubx

    def nlp(self) -> dict:
        """The NLP as CasADi expressions (MX, the model step mapped over the horizon)."""
        n = self.n
        step = rk4_step(dynamics(), self.dt, self.substeps).map(n - 1)
        x = SYM.sym("X", 2, n)
        alpha = SYM.sym("alpha", n)
        u = SYM.sym("u", n)
        theta_meas = SYM.sym("theta_meas", n)
        alpha_prev = SYM.sym("alpha_prev", n)
        mp = SYM.sym("mp", N_PARAMS)
        sig = SYM.sym("sigma", 3)
        gaps = x[:, 1:] - step(x[:, : n - 1], (u + alpha)[: n - 1].T, ca.repmat(mp, 1, n - 1))
        r_theta = (theta_meas - x[0, :].T) / sig[0]
        r_alpha = (alpha - alpha_prev) / sig[1]
        r_smooth = (alpha[1:] - alpha[:-1]) / sig[2]
        f = ca.dot(r_theta, r_theta) + ca.dot(r_alpha, r_alpha) + ca.dot(r_smooth, r_smooth)
        w = ca.vertcat(ca.vec(x), alpha)
        par = ca.vertcat(u, theta_meas, alpha_prev, mp, sig)
        return {"x": w, "p": par, "f": f, "g": ca.vec(gaps)}

    def solve(self, u: np.ndarray, theta_meas: np.ndarray, alpha_prev: np.ndarray,
              params: ModelParams, sigma: tuple[float, float, float],
              previous: WarmStart | None = None) -> CorrectionSolution:
        """alpha such that P-hat(u + alpha) reproduces ``theta_meas`` (Eq. 3).

        The guess is the measured trajectory and ``alpha_prev``, with the duals of ``previous``
        (the ``warm`` solution of the run's last correction step) when given.
        """
        n = self.n
        theta_meas = np.asarray(theta_meas, dtype=float)
        omega = np.gradient(theta_meas, self.dt)
        omega[0] = 0.0
        warm = WarmStart(np.concatenate([np.vstack([theta_meas, omega]).T.ravel(), alpha_prev]))
        if previous is not None:
            warm.lam_x, warm.lam_g = previous.lam_x, previous.lam_g
        cold = WarmStart(np.concatenate([linear_guess(n, self.dt).T.ravel(), np.zeros(n)]))
        par = np.concatenate([u, theta_meas, alpha_prev, params.vector(), sigma])
        sol, info = self._solvers.solve([warm, cold], p=par, lbx=self._lbx, ubx=self._ubx,
                                        lbg=np.zeros(self._ng), ubg=np.zeros(self._ng))
        start = WarmStart.of(sol)
        return CorrectionSolution(alpha=start.x[2 * n:], theta_model=start.x[: 2 * n: 2].copy(),
                                  info=info, warm=start)


def compile_solver(step: type, library: str, n: int, dt: float, substeps: int = 1,
                   compiler: str | None = None, flags: str = "-O1", **structure) -> None:
    """Generate the C code of a step's NLP (with derivatives) and compile it to ``library``.

    The shared library is loaded by ``step(..., library=library)``; it holds the model functions
    only, so IPOPT options stay free at load time. ``structure``: further constructor arguments
    that shape the NLP (e.g. the drive delay of ``DriveControlStep``).
    """
    solver = ca.nlpsol(step.name, "ipopt", step(n, dt, substeps, library=None, **structure).nlp())
    compile_c(solver.generate_dependencies, library, compiler, flags)
