"""Exact forward sensitivities of a noise-free closed-loop run to the machine's parameters.

The derivative of the rollout that ``plant.rollout_function`` integrates (the same ticks, the same
RK4 steps): for the named parameters p_j, S = d z / d p (the state's sensitivity, nz x k) goes
through each tick with the state. The PID, the delay line and the RK4 combinations are linear, so
their tangents are CasADi's forward mode on them; inside each RK4 stage the tangent is the stage's
own Jacobians (``ode_jacobians``: d f/d x, d f/d u and d f/d p, from ``ca.jacobian``) applied to S,
so the ODE's expression graph is differentiated once per stage instead of once per direction
(statement-level preaccumulation: a fifth of the operations of CasADi's forward mode over the
whole tick, with the same values to rounding).

The run is the identification's (``identification``): no encoder quantization (a rounded reading
has no derivative), no trial-to-trial variation. The parameters are ``PlantParams.vector``'s
entries by name (ModelParams fields or ``plant.DRIVE_KEYS``); the play also sets the initial
state (``Plant.initial_state``), which enters as the seed ``S0``.
"""

from __future__ import annotations

import functools

import casadi as ca
import numpy as np

from .codegen import compile_c
from .model import ModelParams, x_slider_np
from .plant import DRIVE_KEYS, Plant, Structure, _continuous

PARAMETERS = (*ModelParams.names(), *DRIVE_KEYS)  # PlantParams.vector's order


def _selection(names: tuple[str, ...]) -> ca.DM:
    """The constant seed d pp / d p: one unit column per named parameter."""
    unknown = [n for n in names if n not in PARAMETERS]
    if unknown:
        raise ValueError(f"not a machine parameter: {', '.join(unknown)}")
    seed = np.zeros((len(PARAMETERS), len(names)))
    for j, name in enumerate(names):
        seed[PARAMETERS.index(name), j] = 1.0
    return ca.DM(seed)


def ode_jacobians(play: bool, lag: bool, names: tuple[str, ...]) -> ca.Function:
    """(x, u, pp) -> (f, df/dx, df/du, df/dp): the plant's ODE and its Jacobians, the last by
    the named parameters."""
    ode = _continuous(play, lag)
    x = ca.SX.sym("x", ode.size1_in(0))
    u = ca.SX.sym("u")
    pp = ca.SX.sym("pp", len(PARAMETERS))
    f = ode(x, u, pp)[0]
    return ca.Function("ode_jacobians", [x, u, pp],
                       [f, ca.jacobian(f, x), ca.jacobian(f, u),
                        ca.mtimes(ca.jacobian(f, pp), _selection(names))])


def sensitivity_tick(structure: Structure, tick: float, names: tuple[str, ...]) -> ca.Function:
    """One controller tick with the state's sensitivity: ([z; vec(S)], in, pp) ->
    ([z+; vec(S+)], [theta_enc, d theta_enc/dp]). ``in``: tau_ff, theta_ref and the angle's
    noise, as ``plant.tick_function``'s."""
    s = structure
    if s.quantize or s.disturbed:
        raise ValueError(f"sensitivities need a run without encoder rounding or torque "
                         f"disturbance, not {s.key}")
    k = len(names)
    jac = ode_jacobians(s.play, s.lag, names)
    nx = jac.size1_in(0)
    nz = s.state_size
    z = ca.SX.sym("z", nz)
    sz = ca.SX.sym("S", nz, k)
    inp = ca.SX.sym("in", 3)
    pp = ca.SX.sym("pp", len(PARAMETERS))
    d = {key: pp[len(ModelParams.names()) + i] for i, key in enumerate(DRIVE_KEYS)}
    theta_enc = z[0] + inp[2]
    err = inp[1] - theta_enc
    e_int = z[nx] + err * tick
    u_cmd = inp[0] + d["Kp"] * err + d["Ki"] * e_int + d["Kd"] * (err - z[nx + 1]) / tick
    u_drive = z[nx + 2] if s.delay_ticks else u_cmd
    glue = ca.vertcat(e_int, err, u_cmd, u_drive)
    tangent = ca.jtimes(glue, ca.vertcat(z, pp), ca.vertcat(sz, _selection(names)))
    e_int_s, err_s, u_cmd_s, u_s = (tangent[i, :] for i in range(4))
    x, xs = z[:nx], sz[:nx, :]
    h = tick / s.substeps

    def stage(xa, xa_s):
        f, fx, fu, fp = jac(xa, u_drive, pp)
        return f, ca.mtimes(fx, xa_s) + ca.mtimes(fu, u_s) + fp

    for _ in range(s.substeps):
        k1, k1_s = stage(x, xs)
        k2, k2_s = stage(x + h / 2 * k1, xs + h / 2 * k1_s)
        k3, k3_s = stage(x + h / 2 * k2, xs + h / 2 * k2_s)
        k4, k4_s = stage(x + h * k3, xs + h * k3_s)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        xs = xs + h / 6 * (k1_s + 2 * k2_s + 2 * k3_s + k4_s)
    if s.delay_ticks:
        line, line_s = ca.vertcat(z[nx + 3:], u_cmd), ca.vertcat(sz[nx + 3:, :], u_cmd_s)
    else:
        line, line_s = ca.SX(0, 1), ca.SX(0, k)
    z_next = ca.vertcat(x, e_int, err, line, ca.vec(ca.vertcat(xs, e_int_s, err_s, line_s)))
    out = ca.vertcat(theta_enc, sz[0, :].T)
    return ca.Function("sensitivity_tick", [ca.vertcat(z, ca.vec(sz)), inp, pp], [z_next, out])


@functools.lru_cache(maxsize=16)
def sensitivity_function(structure: Structure, tick: float, n_ticks: int,
                         names: tuple[str, ...]) -> ca.Function:
    """(z0, inputs, pp, S0) -> (theta_enc, d theta_enc / d p): the run over ``n_ticks`` ticks
    (``inputs``: 3 x n_ticks, as the rollout's) and the encoder angle's derivatives by the
    named parameters (len(names) x n_ticks); ``S0``: d z0 / d p."""
    roll = sensitivity_tick(structure, tick, names).mapaccum("sensitivity_rollout", n_ticks)
    k, nz = len(names), structure.state_size
    z0 = ca.MX.sym("z0", nz)
    s0 = ca.MX.sym("S0", nz, k)
    inputs = ca.MX.sym("inputs", 3, n_ticks)
    pp = ca.MX.sym("pp", len(PARAMETERS))
    _, out = roll(ca.vertcat(z0, ca.vec(s0)), inputs, pp)
    return ca.Function("sensitivity", [z0, inputs, pp, s0], [out[0, :], out[1:, :]])


def compile_sensitivity(structure: Structure, names: tuple[str, ...], library: str,
                        tick: float, n_ticks: int, flags: str = "-O1") -> None:
    """Generate the C code of ``sensitivity_function`` and compile it to ``library``."""
    fn = sensitivity_function(structure, tick, n_ticks, tuple(names))
    compile_c(lambda c_file: fn.generate(c_file, {"with_header": False}), library, flags=flags)


@functools.lru_cache(maxsize=16)
def _load(library: str) -> ca.Function:
    return ca.external("sensitivity", library)


def x_slider_slope(theta: np.ndarray, l1: float, l2: float) -> np.ndarray:
    """d x_slider / d theta of ``model.x_slider_np``: -l1 sin(theta) - l2 sin(phi) dphi/dtheta,
    dphi/dtheta = (l1/l2) cos(theta) / cos(phi)."""
    theta = np.asarray(theta, dtype=float)
    ratio = l1 / l2
    phi = np.arcsin(ratio * np.sin(theta))
    return -l1 * np.sin(theta) - l2 * np.sin(phi) * ratio * np.cos(theta) / np.cos(phi)


def x_slider_sensitivity(plant: Plant, tau_ff: np.ndarray, theta_ref: np.ndarray,
                         names: tuple[str, ...], library: str | None = None
                         ) -> tuple[np.ndarray, np.ndarray]:
    """The measured x_slider of ``plant``'s noise-free run (N) and its derivatives by the named
    parameters (N x len(names)), through the rig's nominal geometry.

    ``library``: ``sensitivity_function`` of the plant's structure and ``names`` compiled by
    ``compile_sensitivity``; without it CasADi's virtual machine runs it (same values, slower).
    """
    names = tuple(names)
    n_ticks = plant.n * plant.tps
    if library is None:
        fn = sensitivity_function(plant.structure, plant.dt / plant.tps, n_ticks, names)
    else:
        fn = _load(str(library))
        if (fn.size1_in(0), fn.size2_in(1), fn.size2_in(3)) != (
                plant.structure.state_size, n_ticks, len(names)):
            raise ValueError(f"{library}: compiled for another plant structure, horizon or "
                             f"number of parameters than {plant.structure.key} with {n_ticks} "
                             f"ticks and {len(names)} parameters")
    theta_ref = np.asarray(theta_ref, dtype=float)
    inputs = np.vstack([np.repeat(np.asarray(tau_ff, dtype=float), plant.tps),
                        plant.reference_ticks(theta_ref), np.zeros(n_ticks)])
    s0 = np.zeros((plant.structure.state_size, len(names)))
    for j, name in enumerate(names):
        s0[:, j] = plant.initial_state_derivative(name)
    theta, dtheta = fn(plant.initial_state(float(theta_ref[0])), inputs, plant.params.vector(),
                       s0)
    theta = np.asarray(theta).ravel()[:: plant.tps]
    dtheta = np.asarray(dtheta)[:, :: plant.tps]
    slope = x_slider_slope(theta, *plant.geometry)
    return x_slider_np(theta, *plant.geometry), (dtheta * slope[None, :]).T

