"""The approximate slider-crank model P-hat (Appendix, Eq. 11-12) in CasADi.

The Newton-Euler equations of Eq. 11 with the constraint forces eliminated are written here in
Lagrangian form in the single coordinate theta: J(theta) theta'' + 1/2 J'(theta) theta'^2 + G(theta)
= tau - friction. Coordinates: crank pivot at the origin, slider on the horizontal x axis, gravity
along -y; x_slider = l1 cos(theta) + l2 cos(phi) + l1 - l2 is 0 at theta = pi and 2 l1 at 2 pi.
"""

from __future__ import annotations

import functools
from dataclasses import asdict, dataclass, fields

import casadi as ca
import numpy as np


@dataclass(frozen=True)
class ModelParams:
    """Physical parameters of one slider-crank (SI units).

    ``J1`` and ``J2`` are the inertias of crank and rod about their centres of mass (at l1/2 and
    mid-rod); ``Jm`` is the rotor inertia.
    ``k_t`` scales the commanded torque (torque-constant error), ``tau_c`` and ``f_c`` are smooth
    (tanh) Coulomb friction levels at the motor and the slider with regularization speeds
    ``eps_omega`` and ``eps_v``. The nominal P-hat has k_t = 1 and no Coulomb friction.
    """

    l1: float = 0.05
    l2: float = 0.3
    m1: float = 0.4
    J1: float = 1.0e-4
    m2: float = 0.6
    J2: float = 4.5e-3
    m3: float = 1.0
    Jm: float = 6.0e-4
    b_m: float = 0.01
    b_s: float = 5.0
    g: float = 9.81
    k_t: float = 1.0
    tau_c: float = 0.0
    f_c: float = 0.0
    eps_omega: float = 0.05
    eps_v: float = 0.005

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """Names in the order of :meth:`vector`."""
        return tuple(f.name for f in fields(cls))

    @classmethod
    def from_dict(cls, d: dict) -> ModelParams:
        """Build from a mapping; unknown keys raise ``KeyError`` naming them."""
        unknown = sorted(set(d) - set(cls.names()))
        if unknown:
            raise KeyError(f"unknown model parameter(s): {', '.join(unknown)}")
        return cls(**{k: float(v) for k, v in d.items()})

    def vector(self) -> np.ndarray:
        """Parameters as the vector that the CasADi functions take."""
        return np.array([getattr(self, k) for k in self.names()], dtype=float)

    def to_dict(self) -> dict:
        return asdict(self)


N_PARAMS = len(ModelParams.names())


def _unpack(mp: ca.SX) -> dict[str, ca.SX]:
    return {k: mp[i] for i, k in enumerate(ModelParams.names())}


def geometry(theta, l1, l2):
    """Rod angle phi and slider position x_slider for crank angle theta (Appendix)."""
    phi = ca.asin(l1 / l2 * ca.sin(theta))
    x_slider = l1 * ca.cos(theta) + l2 * ca.cos(phi) + l1 - l2
    return phi, x_slider


def x_slider_np(theta: np.ndarray, l1: float = 0.05, l2: float = 0.3) -> np.ndarray:
    """Slider position of crank angles ``theta`` (numpy), as the rig derives it from the encoder."""
    theta = np.asarray(theta, dtype=float)
    phi = np.arcsin(l1 / l2 * np.sin(theta))
    return l1 * np.cos(theta) + l2 * np.cos(phi) + l1 - l2


@functools.cache
def crank_terms() -> ca.Function:
    """Function (theta, mp) -> (J_crank, dJ_crank/dtheta, G, dx/dtheta), motor inertia excluded.

    Built on first use, not at import: an ILC job loads compiled solvers and never needs it."""
    theta = ca.SX.sym("theta")
    mp = ca.SX.sym("mp", N_PARAMS)
    q = _unpack(mp)
    l1, l2 = q["l1"], q["l2"]
    phi, x_c = geometry(theta, l1, l2)
    x_c = x_c - l1 + l2  # slider joint x coordinate
    # Rod centre of mass: midpoint between crank pin and slider joint.
    g2x = 0.5 * (l1 * ca.cos(theta) + x_c)
    g2y = 0.5 * l1 * ca.sin(theta)
    dphi = ca.jacobian(phi, theta)
    dx = ca.jacobian(x_c, theta)
    dg2x = ca.jacobian(g2x, theta)
    dg2y = ca.jacobian(g2y, theta)
    j_crank = (
        q["J1"]
        + q["m1"] * (0.5 * l1) ** 2
        + q["m2"] * (dg2x**2 + dg2y**2)
        + q["J2"] * dphi**2
        + q["m3"] * dx**2
    )
    dj = ca.jacobian(j_crank, theta)
    potential = q["g"] * (q["m1"] * 0.5 * l1 * ca.sin(theta) + q["m2"] * g2y)
    gravity = ca.jacobian(potential, theta)
    return ca.Function(
        "crank_terms", [theta, mp], [j_crank, dj, gravity, dx],
        ["theta", "mp"], ["J", "dJ", "G", "dx"],
    )


def crank_torque(theta, omega, mp):
    """Crank-side inertia J_c and torque -1/2 J_c' w^2 - G - slider damping and friction.

    ``mp`` is the parameter vector or a mapping of its named entries.
    """
    q = _unpack(mp) if not isinstance(mp, dict) else mp
    j_c, dj, grav, dx = crank_terms()(theta, ca.vertcat(*[q[k] for k in ModelParams.names()]))
    v = dx * omega
    friction = q["f_c"] * ca.tanh(v / q["eps_v"])
    torque = -0.5 * dj * omega**2 - grav - (q["b_s"] * v + friction) * dx
    return j_c, torque


def dynamics() -> ca.Function:
    """Continuous dynamics x' = f(x, u, mp) of Eq. 12, x = [theta, theta_dot], u = tau."""
    x = ca.SX.sym("x", 2)
    u = ca.SX.sym("u")
    mp = ca.SX.sym("mp", N_PARAMS)
    q = _unpack(mp)
    theta, omega = x[0], x[1]
    j_c, torque = crank_torque(theta, omega, mp)
    motor = q["k_t"] * u - q["b_m"] * omega - q["tau_c"] * ca.tanh(omega / q["eps_omega"])
    acc = (motor + torque) / (q["Jm"] + j_c)
    return ca.Function("f", [x, u, mp], [ca.vertcat(omega, acc)], ["x", "u", "mp"], ["xdot"])


def energy() -> ca.Function:
    """Total mechanical energy (kinetic + potential) of state x, for the energy-balance test."""
    x = ca.SX.sym("x", 2)
    mp = ca.SX.sym("mp", N_PARAMS)
    q = _unpack(mp)
    theta, omega = x[0], x[1]
    j_c, _, _, _ = crank_terms()(theta, mp)
    _, x_c = geometry(theta, q["l1"], q["l2"])
    g2y = 0.5 * q["l1"] * ca.sin(theta)
    potential = q["g"] * (q["m1"] * 0.5 * q["l1"] * ca.sin(theta) + q["m2"] * g2y)
    kinetic = 0.5 * (q["Jm"] + j_c) * omega**2
    return ca.Function("energy", [x, mp], [kinetic + potential])


# Derivatives of the step F. The OCPs take the model parameters as data, so F is differentiable
# in x and u only (``is_diff_in``): CasADi generates no derivative code for mp. The price:
# CasADi's sensitivities to those parameters (nlpsol's lam_p) would read zero; the study never
# uses them.
#
# With "built" (the study's), F also carries derivatives for more directions than it has
# differentiable inputs (3), in its ``cache`` option, where CasADi looks derivative functions up
# by name before it differentiates. The constraint Jacobian asks for 5 forward directions, and
# the correction step's Lagrangian Hessian for 5 forward-over-adjoint directions, of which 2
# carry zero seeds through each step. The built ``fwd{k}_F`` and (in the cache of ``adj1_F``)
# ``fwd{k}_adj1_F`` take F's Jacobian J and Hessian H in (x, u) from CasADi's own 3-direction
# sweeps with unit seeds and combine their columns: J [dx; du] and H [dx; du] + J' d(adj). The
# NLPs get AD's values to the bit, with less work (tests/test_ocp.py; per-call times in
# benchmarks/compare_solvers.py). "ad" (CasADi's AD only) and "full" (also differentiable in
# the data) are references for tests.
STEP_DERIVATIVES = "built"
STEP_DIRECTIONS = 8  # built directions up to this many; more fall back to AD


def xu_step(name: str, x: ca.SX, u: ca.SX, data: list[ca.SX], data_names: list[str],
            x_next: ca.SX) -> ca.Function:
    """Step ``name``(x, u, *data) -> x_next, differentiable in x and u (see STEP_DERIVATIVES)."""
    inputs, names = [x, u, *data], ["x", "u", *data_names]
    if STEP_DERIVATIVES not in ("built", "ad", "full"):
        raise ValueError(f"STEP_DERIVATIVES must be built, ad or full, not {STEP_DERIVATIVES!r}")
    options = {} if STEP_DERIVATIVES == "full" else {
        "is_diff_in": [True, True] + [False] * len(data)}
    plain = ca.Function(name, inputs, [x_next], names, ["x_next"], options)
    if STEP_DERIVATIVES != "built":
        return plain
    nx, nu = x.numel(), u.numel()
    n_xu = nx + nu
    forward, adjoint = plain.forward(n_xu), plain.reverse(1)
    over_adjoint = adjoint.forward(n_xu)
    # J = d x_next / d(x, u) and H = d(J' adj) / d(x, u), column by column: CasADi's own forward
    # and forward-over-adjoint sweeps with symbolic seeds (cse merges the nominal values they
    # share). The built derivatives (MX) feed them unit seeds at run time, so the columns are
    # AD's to the bit; unit seeds folded into SX as constants round differently.
    adj = ca.SX.sym("adj_x_next", x_next.sparsity())
    seed_x, seed_u = ca.SX.sym("seed_x", nx, n_xu), ca.SX.sym("seed_u", nu, n_xu)
    no_data = [ca.DM(ca.Sparsity(v.numel(), n_xu)) for v in data]
    jac = forward(x, u, *data, x_next, seed_x, seed_u, *no_data)
    grad = adjoint(x, u, *data, x_next, adj)
    hess = over_adjoint(x, u, *data, x_next, adj, *grad, seed_x, seed_u, *no_data,
                        ca.DM.zeros(x_next.numel(), n_xu), ca.DM.zeros(x_next.numel(), n_xu))
    jacobian = ca.Function(f"jac_columns_{name}", [x, u, *data, seed_x, seed_u], [jac])
    both = ca.Function(f"columns_{name}", [x, u, *data, adj, seed_x, seed_u],
                       [jac, ca.vertcat(hess[0], hess[1])], {"cse": True})
    unit_x, unit_u = ca.DM.eye(n_xu)[:nx, :], ca.DM.eye(n_xu)[nx:, :]
    n_in = len(inputs)

    def like(ref: ca.Function) -> list[ca.MX]:
        """Symbols for the inputs of CasADi's own derivative ``ref``, with its sparsity."""
        return [ca.MX.sym(ref.name_in(j), ref.sparsity_in(j)) for j in range(ref.n_in())]

    over_adj = {g.name(): g for g in map(adjoint.forward, range(1, n_xu + 1))}
    cache = {}
    for k in range(n_xu + 1, STEP_DIRECTIONS + 1):
        # fwd{k}: J [dx; du]
        ref = plain.forward(k)
        arg = like(ref)
        j_cols = jacobian(*arg[:n_in], unit_x, unit_u)
        seeds = ca.vertcat(arg[ref.index_in("fwd_x")], arg[ref.index_in("fwd_u")])
        cache[ref.name()] = ca.Function(ref.name(), arg, [ca.mtimes(j_cols, seeds)],
                                        ref.name_in(), ref.name_out())
        # fwd{k} of adj1: H [dx; du] + J' d(adj)
        ref = adjoint.forward(k)
        arg = like(ref)
        j_cols, h_cols = both(*arg[:n_in], arg[ref.index_in("adj_x_next")], unit_x, unit_u)
        seeds = ca.vertcat(arg[ref.index_in("fwd_x")], arg[ref.index_in("fwd_u")])
        d = ca.mtimes(h_cols, seeds) + ca.mtimes(j_cols.T, arg[ref.index_in("fwd_adj_x_next")])
        none = [ca.MX(ref.sparsity_out(j)) for j in range(2, ref.n_out())]
        over_adj[ref.name()] = ca.Function(ref.name(), arg, [d[:nx, :], d[nx:, :], *none],
                                           ref.name_in(), ref.name_out())
    out = ca.SX.sym("out_x_next", adjoint.sparsity_in(n_in))
    cache[adjoint.name()] = ca.Function(adjoint.name(), [*inputs, out, adj], list(grad),
                                        adjoint.name_in(), adjoint.name_out(), {"cache": over_adj})
    return ca.Function(name, inputs, [x_next], names, ["x_next"], {**options, "cache": cache})


def rk4_step(f: ca.Function, dt: float, substeps: int = 1) -> ca.Function:
    """Discrete step F(x, u, mp) over dt with ``substeps`` RK4 steps, u held constant.

    F is differentiable in x and u only: derivatives with respect to mp are zero.
    Its derivatives: see ``STEP_DERIVATIVES``.
    """
    x = ca.SX.sym("x", f.size1_in(0))
    u = ca.SX.sym("u", f.size1_in(1))
    mp = ca.SX.sym("mp", f.size1_in(2))
    h = dt / substeps
    xk = x
    for _ in range(substeps):
        k1 = f(xk, u, mp)
        k2 = f(xk + h / 2 * k1, u, mp)
        k3 = f(xk + h / 2 * k2, u, mp)
        k4 = f(xk + h * k3, u, mp)
        xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return xu_step("F", x, u, [mp], ["mp"], xk)


def simulate(
    u: np.ndarray, params: ModelParams, dt: float = 1e-3, substeps: int = 1,
    x0: tuple[float, float] = (np.pi, 0.0),
) -> np.ndarray:
    """States (2 x N) of the model driven by torque samples u (N); u[k] acts on [t_k, t_k+1)."""
    u = np.asarray(u, dtype=float)
    n = u.size
    step = rk4_step(dynamics(), dt, substeps)
    roll = step.mapaccum("roll", n - 1)
    xs = roll(np.array(x0), u[: n - 1].reshape(1, -1), params.vector())
    return np.hstack([np.array(x0).reshape(2, 1), np.array(xs)])
