"""The approximate slider-crank model P-hat (Appendix, Eq. 11-12) in CasADi.

The Newton-Euler equations of Eq. 11 with the constraint forces eliminated are written here in
Lagrangian form in the single coordinate theta: J(theta) theta'' + 1/2 J'(theta) theta'^2 + G(theta)
= tau - friction. Coordinates: crank pivot at the origin, slider on the horizontal x axis, gravity
along -y; x_slider = l1 cos(theta) + l2 cos(phi) + l1 - l2 is 0 at theta = pi and 2 l1 at 2 pi.
"""

from __future__ import annotations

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


def _crank_terms() -> ca.Function:
    """Function (theta, mp) -> (J_crank, dJ_crank/dtheta, G, dx/dtheta), motor inertia excluded."""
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


CRANK_TERMS = _crank_terms()


def crank_torque(theta, omega, mp):
    """Crank-side inertia J_c and torque -1/2 J_c' w^2 - G - slider damping and friction.

    ``mp`` is the parameter vector or a mapping of its named entries.
    """
    q = _unpack(mp) if not isinstance(mp, dict) else mp
    j_c, dj, grav, dx = CRANK_TERMS(theta, ca.vertcat(*[q[k] for k in ModelParams.names()]))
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
    j_c, _, _, _ = CRANK_TERMS(theta, mp)
    _, x_c = geometry(theta, q["l1"], q["l2"])
    g2y = 0.5 * q["l1"] * ca.sin(theta)
    potential = q["g"] * (q["m1"] * 0.5 * q["l1"] * ca.sin(theta) + q["m2"] * g2y)
    kinetic = 0.5 * (q["Jm"] + j_c) * omega**2
    return ca.Function("energy", [x, mp], [kinetic + potential])


# Options of the step F: the OCPs take the model parameters as data, so F is differentiable in x
# and u only. CasADi then generates no derivative code for mp: the NLPs' Jacobians and Hessians are
# the same to the bit, and compile in half the time (tests/test_ocp.py). The price: CasADi's
# sensitivities to those parameters (nlpsol's lam_p) would read zero; the study never uses them.
STEP_OPTIONS = {"is_diff_in": [True, True, False]}


def rk4_step(f: ca.Function, dt: float, substeps: int = 1) -> ca.Function:
    """Discrete step F(x, u, mp) over dt with ``substeps`` RK4 steps, u held constant.

    F is differentiable in x and u only: derivatives with respect to mp are zero.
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
    return ca.Function("F", [x, u, mp], [xk], ["x", "u", "mp"], ["x_next"], STEP_OPTIONS)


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
