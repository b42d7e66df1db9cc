"""A control step on a machine's own model with its drive: the "consistent" simulator label.

``ocp.ControlStep`` solves Eq. 2, 5, 6 on a slider-crank model whose drive turns the command u into
the torque k_t u at once. The machines of ``plant.py`` have a drive that first delays the command
by ``delay_ticks`` controller ticks and then lags it by a first-order filter,
tau_m' = (k_t u - tau_m) / T_lag. ``DriveControlStep`` is the same NLP (E = tau^T tau over the
feedforward samples tau = M p, Eq. 5, 9-10; the constraints of Eq. 6) on the model extended with
that drive, so that its optimum is the feedforward that makes the machine itself, not P-hat, meet
the task. Play and the encoder are left out (both are non-smooth; the PID closes the loop on
them); what leaving them out costs is measured by ``benchmarks/consistent_labels.py``.

Model (per 1 ms sample k, paper sample k + 1), state x_k = [theta, omega, tau_m]:

- The command reaching the drive during controller tick t (``ticks_per_sample`` ticks a sample)
  is u_cmd(s) = tau(s) + alpha(s) of sample s = floor((t - delay_ticks) / ticks_per_sample), and
  0 when s < 0 (the plant's delay line starts empty). The PID part is left out: on a trajectory
  that is tracked, it is zero. With the fleet's delay_ticks = 2 = ticks_per_sample the drive sees
  tau(k - 1) during sample k, held over the sample, and 0 during the first sample.
- The lag is integrated exactly over each tick (the command is held there):
  tau_m(t0 + s) = k_t u + (tau_m(t0) - k_t u) exp(-s / T_lag). The mechanics (Eq. 11-12 with the
  machine's Coulomb friction, driven by tau_m) take classic RK4 steps whose stages see that
  tau_m at the stage times. So the lag is exact and stable for any T_lag > 0 (plain RK4 on the
  lag state would need h < 2.79 T_lag), and the substeps are set by the friction alone.
- Boundary conditions: theta(1) = pi, theta(N) = 3 pi, zero speed at both ends (Eq. 6), and
  tau_m(1) = 0: the plant starts at rest with its drive producing no torque. tau_m(N) is free.

The delay is structural (an integer shift of the input samples, chosen at construction), so the
NLP's sparsity stays banded; the model parameters, T_lag, the task (M, the constraint samples and
x_min via the bounds), alpha and the geometry of the slider constraint are NLP parameters, so one
solver serves every machine and task. The slider constraint can be put on the machine's true
x_slider or on the one the rig measures (the encoder angle through the nominal geometry, which
is what nu of Eq. 8 sees): at x_slider = 0.075 m, l1 1% longer moves it by 0.72 mm (nu = 0.023).
alpha is added to the command before the delay, as an input correction of the drive's input.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from .model import N_PARAMS, ModelParams, crank_torque, geometry
from .ocp import (
    SYM,
    THETA_END,
    THETA_START,
    ControlSolution,
    Solvers,
    WarmStart,
    cosine_guess,
    linear_guess,
)
from .plant import PlantParams
from .tasks import Task, interpolation_matrix

NX = 3  # theta, omega, tau_m


def mechanics() -> ca.Function:
    """x' of [theta, omega] for the drive torque tau_m (Eq. 12 with Coulomb friction)."""
    x = ca.SX.sym("x", 2)
    tau_m = ca.SX.sym("tau_m")
    mp = ca.SX.sym("mp", N_PARAMS)
    q = {k: mp[i] for i, k in enumerate(ModelParams.names())}
    theta, omega = x[0], x[1]
    j_c, torque = crank_torque(theta, omega, mp)
    motor = tau_m - q["b_m"] * omega - q["tau_c"] * ca.tanh(omega / q["eps_omega"])
    acc = (motor + torque) / (q["Jm"] + j_c)
    return ca.Function("mechanics", [x, tau_m, mp], [ca.vertcat(omega, acc)])


def segments(delay_ticks: int, ticks_per_sample: int) -> int:
    """Inputs per sample: 1 when the delay is whole samples (held input), else one per tick."""
    return 1 if delay_ticks % ticks_per_sample == 0 else ticks_per_sample


# As model.xu_step: the drive step is differentiable in x and u only, not in mp and T_lag. It
# keeps CasADi's own AD (no built derivatives).
DRIVE_STEP_OPTIONS = {"is_diff_in": [True, True, False, False]}


def drive_step(dt: float, substeps: int, n_in: int = 1) -> ca.Function:
    """One sample F(x, u, mp, T_lag) -> x_next with x = [theta, omega, tau_m].

    ``u`` holds ``n_in`` commands, each held over 1/n_in of the sample with substeps / n_in RK4
    steps; the lag is exact over each of them (see the module docstring). Differentiable in x
    and u only, as ``model.rk4_step``.
    """
    if substeps % n_in:
        raise ValueError(f"substeps ({substeps}) must be a multiple of the inputs per sample "
                         f"({n_in}) when the delay is not whole samples")
    f = mechanics()
    x = ca.SX.sym("x", NX)
    u = ca.SX.sym("u", n_in)
    mp = ca.SX.sym("mp", N_PARAMS)
    t_lag = ca.SX.sym("T_lag")
    k_t = mp[ModelParams.names().index("k_t")]
    h = dt / substeps
    decay_half = ca.exp(-0.5 * h / t_lag)
    decay = decay_half**2
    mech, tau_m = x[:2], x[2]
    for j in range(n_in):
        target = k_t * u[j]
        for _ in range(substeps // n_in):
            gap = tau_m - target
            mid, end = target + gap * decay_half, target + gap * decay
            k1 = f(mech, tau_m, mp)
            k2 = f(mech + h / 2 * k1, mid, mp)
            k3 = f(mech + h / 2 * k2, mid, mp)
            k4 = f(mech + h * k3, end, mp)
            mech = mech + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            tau_m = end
    return ca.Function("F_drive", [x, u, mp, t_lag], [ca.vertcat(mech, tau_m)],
                       ["x", "u", "mp", "T_lag"], ["x_next"], DRIVE_STEP_OPTIONS)


def delay_indices(n: int, delay_ticks: int, ticks_per_sample: int) -> tuple[int, np.ndarray]:
    """(lead, idx): the drive's input of segment j of step k is u_pad[idx[j, k]].

    u_pad is the command (N samples) after ``lead`` leading zeros, the empty delay line; step k
    takes sample k to sample k + 1 (k = 0..N-2).
    """
    if delay_ticks < 0:
        raise ValueError(f"delay_ticks must be >= 0, not {delay_ticks}")
    n_in = segments(delay_ticks, ticks_per_sample)
    lead = -(-delay_ticks // ticks_per_sample)
    k = np.arange(n - 1)
    ticks = k[None, :] * ticks_per_sample + (np.arange(n_in) * ticks_per_sample // n_in)[:, None]
    return lead, (ticks - delay_ticks) // ticks_per_sample + lead


def drive_inputs(u: np.ndarray, delay_ticks: int, ticks_per_sample: int) -> np.ndarray:
    """The drive's inputs (n_in x N-1) of the command samples ``u`` (N), numpy."""
    u = np.asarray(u, dtype=float)
    lead, idx = delay_indices(u.size, delay_ticks, ticks_per_sample)
    return np.concatenate([np.zeros(lead), u])[idx]


def simulate(u: np.ndarray, machine: PlantParams, dt: float = 1e-3, substeps: int = 2,
             ticks_per_sample: int = 2) -> np.ndarray:
    """States (3 x N) of the drive model from rest at pi, command samples ``u`` (N), open loop."""
    u = np.asarray(u, dtype=float)
    n_in = segments(machine.delay_ticks, ticks_per_sample)
    roll = drive_step(dt, substeps, n_in).mapaccum("roll", u.size - 1)
    x0 = np.array([THETA_START, 0.0, 0.0])
    xs = roll(x0, drive_inputs(u, machine.delay_ticks, ticks_per_sample),
              machine.model.vector(), machine.T_lag)
    return np.hstack([x0.reshape(NX, 1), np.array(xs)])


class DriveControlStep:
    """The control step (Eq. 2, 5, 6) on a machine's model with drive delay and lag, built once.

    Variables: states X (3 x N: theta, omega, tau_m), p (4), torque samples U (N), U = M p.
    Parameters: alpha (N), M (N x 4), the model parameters, T_lag and the (l1, l2) of the slider
    constraint; the constraint samples and x_min enter as bounds of x_slider. ``delay_ticks`` and
    ``ticks_per_sample`` are structural (the fleet's 2 and 2 by default, so that
    ``ocp.compile_solver`` builds the fleet's NLP); ``solve`` refuses a machine with another delay.
    """

    name = "drive_control_step"

    def __init__(self, n: int, dt: float, substeps: int = 2, max_iter: int = 3000,
                 tol: float = 1e-8, library: str | None = None, dual_warm_start: bool = True,
                 delay_ticks: int = 2, ticks_per_sample: int = 2) -> None:
        self.n, self.dt, self.substeps = n, dt, substeps
        self.delay_ticks, self.ticks_per_sample = int(delay_ticks), int(ticks_per_sample)
        self._lead, self._idx = delay_indices(n, self.delay_ticks, self.ticks_per_sample)
        nlp = library if library is not None else self.nlp()
        self._solvers = Solvers(self.name, nlp, max_iter, tol, dual_warm_start)
        self._n_eq = n + NX * (n - 1)
        self._ubg = np.concatenate([np.zeros(self._n_eq), np.full(n, np.inf)])
        lbx = np.full(NX * n + 4 + n, -np.inf)
        ubx = np.full(lbx.size, np.inf)
        last = NX * (n - 1)
        for idx, val in ((0, THETA_START), (1, 0.0), (2, 0.0), (last, THETA_END),
                         (last + 1, 0.0)):
            lbx[idx] = ubx[idx] = val
        self._lbx, self._ubx = lbx, ubx

    def nlp(self) -> dict:
        """The NLP as CasADi expressions (MX, the drive step mapped over the horizon)."""
        n, n_in = self.n, self._idx.shape[0]
        step = drive_step(self.dt, self.substeps, n_in).map(n - 1)
        x = SYM.sym("X", NX, n)
        p = SYM.sym("p", 4)
        u = SYM.sym("U", n)
        alpha = SYM.sym("alpha", n)
        m = SYM.sym("M", n, 4)
        mp = SYM.sym("mp", N_PARAMS)
        t_lag = SYM.sym("T_lag")
        geo = SYM.sym("geometry", 2)  # (l1, l2) through which x_slider is constrained
        _, xs = geometry(x[0, :].T, geo[0], geo[1])
        u_pad = ca.vertcat(ca.MX.zeros(self._lead), u + alpha)
        u_drive = ca.reshape(u_pad[self._idx.T.ravel().tolist()], n_in, n - 1)
        gaps = x[:, 1:] - step(x[:, : n - 1], u_drive, ca.repmat(mp, 1, n - 1),
                               ca.repmat(t_lag, 1, n - 1))
        g = ca.vertcat(u - m @ p, ca.vec(gaps), xs)
        w = ca.vertcat(ca.vec(x), p, u)
        par = ca.vertcat(alpha, ca.vec(m), mp, t_lag, geo)
        return {"x": w, "p": par, "f": ca.dot(u, u), "g": g}

    def _pack(self, states: np.ndarray, p: np.ndarray, task: Task) -> np.ndarray:
        u = interpolation_matrix(task, self.n) @ p
        return np.concatenate([states.T.ravel(), p, u])

    def _guess(self, states2: np.ndarray, task: Task) -> WarmStart:
        return WarmStart(self._pack(np.vstack([states2, np.zeros(self.n)]), np.zeros(4), task))

    def warm_start(self, task: Task, p: np.ndarray, theta: np.ndarray,
                   machine: PlantParams | None = None) -> WarmStart:
        """An initial guess from a known (p, theta), e.g. a prediction.

        tau_m is the drive's response to tau(p) when ``machine`` is given, else the delayed tau.
        """
        p = np.asarray(p, dtype=float)
        theta = np.asarray(theta, dtype=float)
        omega = np.gradient(theta, self.dt)
        tau = interpolation_matrix(task, self.n) @ p
        if machine is None:
            tau_m = np.concatenate([[0.0], drive_inputs(tau, self.delay_ticks,
                                                        self.ticks_per_sample)[-1]])
        else:
            tau_m = simulate(tau, machine, self.dt, self.substeps, self.ticks_per_sample)[2]
        return WarmStart(self._pack(np.vstack([theta, omega, tau_m]), p, task))

    def solve(self, task: Task, params: PlantParams, alpha: np.ndarray | None = None,
              warm: WarmStart | None = None,
              geometry: tuple[float, float] | None = None) -> ControlSolution:
        """Optimal p and theta_ref for ``task`` on the machine ``params`` (its model, T_lag).

        ``geometry`` = (l1, l2) through which x_slider is constrained: the machine's own by
        default (the true slider, as ``ControlStep`` does), or the nominal one through which the
        rig derives the measured x_slider from the encoder (``Plant.geometry``), which is what
        nu (Eq. 8) and hence the ILC see. ``warm``: the initial guess, e.g. ``warm_start`` or a
        previous solution's ``warm`` (with its duals); without it a constant-speed sweep (retry:
        a cosine sweep).
        """
        if int(params.delay_ticks) != self.delay_ticks:
            raise ValueError(f"machine has delay_ticks = {params.delay_ticks}, this step was built "
                             f"for {self.delay_ticks}")
        if not params.T_lag > 0:
            raise ValueError(f"T_lag must be > 0 (a drive with a lag), not {params.T_lag}")
        n = self.n
        alpha = np.zeros(n) if alpha is None else np.asarray(alpha, dtype=float)
        m = interpolation_matrix(task, n)
        lbg = np.concatenate([np.zeros(self._n_eq), np.full(n, -np.inf)])
        lbg[self._n_eq + np.array(task.constraint_indices(n))] = task.x_min
        geo = (params.model.l1, params.model.l2) if geometry is None else geometry
        par = np.concatenate([alpha, m.T.ravel(), params.model.vector(), [params.T_lag],
                              np.asarray(geo, dtype=float)])
        cold = self._guess(linear_guess(n, self.dt), task)
        retry = self._guess(cosine_guess(n, self.dt), task)
        guesses = [cold, retry] if warm is None else [warm, cold]
        sol, info = self._solvers.solve(guesses, p=par, lbx=self._lbx, ubx=self._ubx, lbg=lbg,
                                        ubg=self._ubg)
        start = WarmStart.of(sol)
        states = start.x[: NX * n].reshape(n, NX).T
        p = start.x[NX * n: NX * n + 4]
        return ControlSolution(p=p, theta_ref=states[0].copy(), omega=states[1].copy(),
                               tau_ff=m @ p, info=info, warm=start)
