"""The simulated "real" machines (Sec. III-C): the slider-crank with what P-hat leaves out.

Each machine differs from P-hat in its physical parameters and adds: smooth Coulomb friction at the
motor and the slider, play (backlash) between motor shaft and crank, a drive with a torque
constant error, a first-order torque lag and a delay of whole controller ticks, a PID loop at the
controller rate (2 kHz: two 0.5 ms ticks per 1 ms sample, tau_ff held over each sample) and an
incremental encoder that quantizes the motor angle.

The controller interpolates theta_ref linearly between the 1 ms samples by default, as a motion
controller does with a position setpoint. Holding it instead (``reference_hold="zoh"``) gives a
sawtooth tracking error whose mean is a torque of about -Kp omega T_tick / 2 even on a perfect
trajectory; ILC, which plans with zero PID torque, then settles with a biased constraint error.

Continuous state [theta_m, omega_m, theta_c, omega_c, tau_m]: motor angle and speed, crank angle
and speed, torque produced by the drive. The play is a dead zone of width ``play`` in the
motor-crank angle difference with contact stiffness ``k_play`` and damping ``c_play``; the contact
only pushes. The encoder reads the motor angle; the measured x_slider is that angle through the
nominal geometry, as on the rig, which measures nothing else.

Trial-to-trial variation (all zero by default: every trial of a machine is then the same): white
noise on the encoder reading and on the drive's motor torque (current noise) at every tick, a load
torque on the motor shaft that is constant over a trial and drawn anew for each, and a factor on
the Coulomb friction drawn anew for each trial. Current noise and load act on the motor shaft,
on the drive's side of the play. A trial draws them from its own seed
(``Plant.run``), each kind from its own stream, so turning one on leaves the others' draws alone.

Unmodelled dynamics (``UNMODELLED``, all zero by default: the machine is then exactly the one
above), which neither P-hat, the consistent simulator nor the identification's fit has: a
Stribeck peak on the motor's Coulomb friction, a compliant shaft with a hub inertia between the
motor and the play (a torsional resonance), cogging of the motor and a delay of a fraction of a
tick besides the whole ticks (the drive sees the command linearly interpolated between two
ticks). docs/method.md, "Machines the simulator cannot be", gives their equations and sources.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, fields

import casadi as ca
import numpy as np

from .codegen import compile_c
from .model import ModelParams, crank_torque, x_slider_np

DRIVE_KEYS = ("play", "k_play", "c_play", "T_lag", "Kp", "Ki", "Kd", "cpr", "noise_std")
# The kinds of trial-to-trial variation, in the order of their streams (``Plant.run``).
VARIATION = ("noise_std", "current_std", "load_std", "friction_std")
# The unmodelled dynamics' parameters, appended to the parameter vector only when one is set.
UNMODELLED = ("stribeck_torque", "stribeck_speed", "shaft_stiffness", "shaft_damping",
              "hub_inertia", "cogging_torque", "cogging_periods", "cogging_phase",
              "delay_fraction")


@dataclass(frozen=True)
class PlantParams:
    """A machine: its mechanics (``model``), the drive, the play, the PID and the encoder.

    ``play = 0`` makes motor and crank one rigid body, ``T_lag = 0`` a drive without lag and
    ``cpr = 0`` an encoder without quantization: each drops that non-ideality from the model.
    The trial-to-trial variation (``VARIATION``): ``noise_std`` on the encoder angle [rad] and
    ``current_std`` on the motor torque [N m], per tick; ``load_std`` [N m], the standard
    deviation of a load torque constant over a trial; ``friction_std``, the relative standard
    deviation of a per-trial factor on both Coulomb frictions.

    The unmodelled dynamics (``UNMODELLED``; 0: absent): ``stribeck_torque`` [N m], the motor
    friction's excess at rest over its Coulomb level, decaying over ``stribeck_speed`` [rad/s];
    ``shaft_stiffness`` [N m/rad] and ``shaft_damping`` [N m s/rad] of the shaft between the
    motor and a hub of inertia ``hub_inertia`` [kg m^2] on the drive's side of the play;
    ``cogging_torque`` [N m], the amplitude of a torque on the motor of ``cogging_periods``
    periods per revolution at phase ``cogging_phase`` [rad]; ``delay_fraction``, the part of a
    tick the drive's delay has besides its whole ticks, in [0, 1).
    """

    model: ModelParams
    play: float
    k_play: float
    c_play: float
    T_lag: float
    delay_ticks: int
    Kp: float
    Ki: float
    Kd: float
    cpr: int
    noise_std: float = 0.0
    current_std: float = 0.0
    load_std: float = 0.0
    friction_std: float = 0.0
    stribeck_torque: float = 0.0
    stribeck_speed: float = 1.0
    shaft_stiffness: float = 0.0
    shaft_damping: float = 0.0
    hub_inertia: float = 0.0
    cogging_torque: float = 0.0
    cogging_periods: int = 0
    cogging_phase: float = 0.0
    delay_fraction: float = 0.0

    def __post_init__(self) -> None:
        if not 0 <= self.delay_fraction < 1:
            raise ValueError(f"delay_fraction must be in [0, 1), not {self.delay_fraction}")
        if self.shaft_stiffness > 0 and (self.hub_inertia <= 0 or self.play <= 0):
            raise ValueError("a compliant shaft (shaft_stiffness > 0) needs a hub_inertia > 0 "
                             "and play > 0 (the hub is the play's drive side)")
        if self.stribeck_torque > 0 and self.stribeck_speed <= 0:
            raise ValueError(f"stribeck_speed must be > 0, not {self.stribeck_speed}")
        if self.cogging_torque > 0 and self.cogging_periods < 1:
            raise ValueError("cogging (cogging_torque > 0) needs cogging_periods >= 1")

    @property
    def unmodelled(self) -> bool:
        """Whether the machine has any of the unmodelled dynamics (``UNMODELLED``)."""
        return (self.stribeck_torque > 0 or self.shaft_stiffness > 0 or self.cogging_torque > 0
                or self.delay_fraction > 0)

    @property
    def varies(self) -> bool:
        """Whether one trial differs from the next (any variation above zero)."""
        return any(getattr(self, k) > 0 for k in VARIATION)

    @property
    def disturbed(self) -> bool:
        """Whether a torque disturbance acts on the motor (current noise or a load)."""
        return self.current_std > 0 or self.load_std > 0

    @classmethod
    def from_config(cls, d: dict) -> PlantParams:
        """Build from a ``systems`` entry of the config (mechanics, friction, drive, ...; the
        optional ``variation`` part: current_std, load_std, friction_std; the optional
        ``unmodelled`` part: ``UNMODELLED``'s keys)."""
        mech = dict(d["mechanics"])
        mech.update(d["friction"])
        mech["k_t"] = d["drive"]["k_t"]
        return cls(
            model=ModelParams.from_dict(mech),
            play=float(d["play"]["width"]),
            k_play=float(d["play"]["stiffness"]),
            c_play=float(d["play"]["damping"]),
            T_lag=float(d["drive"]["T_lag"]),
            delay_ticks=int(d["drive"]["delay_ticks"]),
            Kp=float(d["pid"]["Kp"]),
            Ki=float(d["pid"]["Ki"]),
            Kd=float(d["pid"]["Kd"]),
            cpr=int(d["encoder"]["cpr"]),
            noise_std=float(d["encoder"]["noise_std"]),
            **{k: float(v) for k, v in d.get("variation", {}).items()},
            **{k: int(v) if k == "cogging_periods" else float(v)
               for k, v in d.get("unmodelled", {}).items()},
        )

    def vector(self) -> np.ndarray:
        """Numeric parameters in the order the rollout Function takes them (``UNMODELLED``'s
        last, for a machine that has them)."""
        drive = [float(getattr(self, k)) for k in DRIVE_KEYS]
        extra = [float(getattr(self, k)) for k in UNMODELLED] if self.unmodelled else []
        return np.concatenate([self.model.vector(), drive, extra])

    def to_dict(self) -> dict:
        skip = {"model"} if self.unmodelled else {"model", *UNMODELLED}
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in skip}
        out["model"] = self.model.to_dict()
        return out


@dataclass
class Experiment:
    """Signals of one closed-loop run, per 1 ms sample (N) unless named ``*_ticks``."""

    theta: np.ndarray  # encoder reading of the motor angle at each sample
    x_slider: np.ndarray  # measured slider position: encoder angle through the geometry
    tau: np.ndarray  # total commanded torque (feedforward + PID), mean over the sample's ticks
    tau_ff: np.ndarray
    theta_crank: np.ndarray  # true crank angle (simulation only, not measured on a rig)
    x_slider_true: np.ndarray
    ticks: dict


def _parameter_count(extras: bool) -> int:
    """Length of the rollout's parameter vector (``PlantParams.vector``)."""
    return len(ModelParams.names()) + len(DRIVE_KEYS) + (len(UNMODELLED) if extras else 0)


def _continuous(play: bool, lag: bool, disturbed: bool = False, stribeck: bool = False,
                shaft: bool = False, cogging: bool = False, extras: bool = False) -> ca.Function:
    """ODE of the mechanics (two bodies with play, or one rigid body) and the drive lag.

    State: [theta_m, omega_m, theta_c, omega_c] with play, else [theta, omega]; then the hub's
    [theta_h, omega_h] with a compliant ``shaft``; then tau_m if the drive has a lag (else the
    drive's torque is k_t u at once). ``disturbed``: a last input, a torque on the motor shaft
    besides the drive's (current noise and load). ``stribeck``, ``shaft``, ``cogging``: the
    unmodelled dynamics of ``PlantParams``; ``extras``: the parameter vector carries
    ``UNMODELLED`` (set whenever one of them, or a fractional delay, is on).
    """
    n_model = len(ModelParams.names())
    nx = (4 if play else 2) + (2 if shaft else 0) + (1 if lag else 0)
    z = ca.SX.sym("z", nx)
    u = ca.SX.sym("u")  # torque command reaching the drive
    pp = ca.SX.sym("pp", _parameter_count(extras or stribeck or shaft or cogging))
    w = ca.SX.sym("w") if disturbed else None
    mp = pp[:n_model]
    q = {k: mp[i] for i, k in enumerate(ModelParams.names())}
    d = {k: pp[n_model + i] for i, k in enumerate(DRIVE_KEYS)}
    x = {k: pp[n_model + len(DRIVE_KEYS) + i] for i, k in enumerate(UNMODELLED)} if (
        pp.numel() > n_model + len(DRIVE_KEYS)) else {}
    tau_m = z[nx - 1] if lag else q["k_t"] * u
    theta_m, omega_m = z[0], z[1]
    motor = tau_m - q["b_m"] * omega_m - q["tau_c"] * ca.tanh(omega_m / q["eps_omega"])
    if stribeck:  # friction above its Coulomb level near rest (Stribeck), same regularization
        motor = motor - x["stribeck_torque"] * ca.exp(-(omega_m / x["stribeck_speed"]) ** 2) \
            * ca.tanh(omega_m / q["eps_omega"])
    if cogging:  # a torque periodic in the motor angle, whatever the current
        motor = motor - x["cogging_torque"] * ca.sin(x["cogging_periods"] * theta_m
                                                     + x["cogging_phase"])
    if disturbed:
        motor = motor + w
    if play:
        theta_c, omega_c = z[2], z[3]
        if shaft:  # the play sits between the hub and the crank; the shaft twists
            theta_h, omega_h = z[4], z[5]
            tau_s = (x["shaft_stiffness"] * (theta_m - theta_h)
                     + x["shaft_damping"] * (omega_m - omega_h))
        else:
            theta_h, omega_h = theta_m, omega_m
        gap = theta_h - theta_c
        half = 0.5 * d["play"]
        depth = gap - ca.fmin(ca.fmax(gap, -half), half)
        raw = d["k_play"] * depth + d["c_play"] * (omega_h - omega_c)
        tau_b = ca.if_else(depth > 0, ca.fmax(raw, 0), ca.if_else(depth < 0, ca.fmin(raw, 0), 0))
        j_c, torque = crank_torque(theta_c, omega_c, q)
        if shaft:
            rates = [omega_m, (motor - tau_s) / q["Jm"], omega_c, (tau_b + torque) / j_c,
                     omega_h, (tau_s - tau_b) / x["hub_inertia"]]
        else:
            rates = [omega_m, (motor - tau_b) / q["Jm"], omega_c, (tau_b + torque) / j_c]
    elif shaft:
        raise ValueError("a compliant shaft needs the play's two bodies (play)")
    else:
        j_c, torque = crank_torque(theta_m, omega_m, q)
        rates = [omega_m, (motor + torque) / (q["Jm"] + j_c)]
    if lag:
        rates.append((q["k_t"] * u - z[nx - 1]) / d["T_lag"])
    inputs = [z, u, pp] + ([w] if disturbed else [])
    return ca.Function("plant_ode", inputs, [ca.vertcat(*rates), tau_m])


def tick_function(delay_ticks: int, tick: float, substeps: int, play: bool = True,
                  lag: bool = True, quantize: bool = True, disturbed: bool = False,
                  stribeck: bool = False, shaft: bool = False, cogging: bool = False,
                  frac: bool = False) -> ca.Function:
    """One controller tick: encoder, PID, delay line, then the plant over ``tick`` seconds.

    The structure flags drop a non-ideality from the model altogether (the simulator of the
    burner-run approach has neither play, lag nor quantization); ``disturbed`` adds a fourth
    input, a torque on the motor shaft held over the tick. ``stribeck``, ``shaft``,
    ``cogging`` and ``frac`` add the unmodelled dynamics (``PlantParams``); with ``frac`` the
    delay line holds one command more and the drive sees
    (1 - delay_fraction) u[k - delay_ticks] + delay_fraction u[k - delay_ticks - 1].
    """
    n_model = len(ModelParams.names())
    extras = stribeck or shaft or cogging or frac
    ode = _continuous(play, lag, disturbed, stribeck, shaft, cogging, extras)
    nx = ode.size1_in(0)
    n_line = delay_ticks + int(frac)
    nz = nx + 2 + n_line  # continuous, PID integral, previous error, delay line
    z = ca.SX.sym("z", nz)
    inp = ca.SX.sym("in", 4 if disturbed else 3)  # tau_ff, theta_ref, angle noise[, torque]
    extra = [inp[3]] if disturbed else []
    pp = ca.SX.sym("pp", _parameter_count(extras))
    d = {k: pp[n_model + i] for i, k in enumerate(DRIVE_KEYS)}
    if quantize:
        # cpr counts per revolution after decoding; the reading rounds to the nearest count.
        q_step = 2 * np.pi / d["cpr"]
        theta_enc = q_step * ca.floor((z[0] + inp[2]) / q_step + 0.5)
    else:
        theta_enc = z[0] + inp[2]
    err = inp[1] - theta_enc
    e_int = z[nx] + err * tick
    u_cmd = inp[0] + d["Kp"] * err + d["Ki"] * e_int + d["Kd"] * (err - z[nx + 1]) / tick
    if frac:  # line z[nx + 2 + j]: the command n_line - j ticks ago
        fraction = pp[n_model + len(DRIVE_KEYS) + UNMODELLED.index("delay_fraction")]
        whole = z[nx + 3] if delay_ticks else u_cmd
        u_drive = (1 - fraction) * whole + fraction * z[nx + 2]
        line = ca.vertcat(z[nx + 3:], u_cmd)
    elif delay_ticks:
        u_drive = z[nx + 2]
        line = ca.vertcat(z[nx + 3:], u_cmd)
    else:
        u_drive = u_cmd
        line = ca.SX(0, 1)
    x = z[:nx]
    tau_m = ode(x, u_drive, pp, *extra)[1]
    h = tick / substeps
    for _ in range(substeps):
        k1 = ode(x, u_drive, pp, *extra)[0]
        k2 = ode(x + h / 2 * k1, u_drive, pp, *extra)[0]
        k3 = ode(x + h / 2 * k2, u_drive, pp, *extra)[0]
        k4 = ode(x + h * k3, u_drive, pp, *extra)[0]
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    z_next = ca.vertcat(x, e_int, err, line)
    theta_c = z[2] if play else z[0]
    out = ca.vertcat(theta_enc, u_cmd, theta_c, tau_m, z[0] - theta_c)
    return ca.Function("tick", [z, inp, pp], [z_next, out])


@dataclass(frozen=True)
class Structure:
    """What a rollout's code depends on besides the horizon: the parameters are call-time inputs.

    ``key`` names it in file names, e.g. ``d2_k10_play_lag_enc`` (``rigid`` without the three;
    ``_dist`` when a torque disturbance acts; ``_strib``, ``_shaft``, ``_cog``, ``_frac`` for
    the unmodelled dynamics).
    """

    delay_ticks: int
    substeps: int
    play: bool
    lag: bool
    quantize: bool
    disturbed: bool = False
    stribeck: bool = False
    shaft: bool = False
    cogging: bool = False
    frac: bool = False

    FLAGS = ("play", "lag", "enc", "dist", "strib", "shaft", "cog", "frac")

    def _flags(self) -> tuple[bool, ...]:
        return (self.play, self.lag, self.quantize, self.disturbed, self.stribeck, self.shaft,
                self.cogging, self.frac)

    @property
    def key(self) -> str:
        flags = [f for f, on in zip(self.FLAGS, self._flags(), strict=True) if on]
        return f"d{self.delay_ticks}_k{self.substeps}_{'_'.join(flags) or 'rigid'}"

    @property
    def state_size(self) -> int:
        """Rollout state: mechanics (2, or 4 with play; 2 more with a shaft), drive torque if
        lagged, PID integral and previous error, and the delay line (one longer with a
        fractional delay)."""
        return ((4 if self.play else 2) + 2 * int(self.shaft) + int(self.lag) + 2
                + self.delay_ticks + int(self.frac))

    @classmethod
    def from_key(cls, key: str) -> Structure:
        """Inverse of ``key``; ValueError naming the key if it is not one."""
        parts = key.split("_")
        try:
            if parts[0][0] != "d" or parts[1][0] != "k":
                raise ValueError
            flags = set(parts[2:]) - {"rigid"}
            if flags - set(cls.FLAGS) or not parts[2:]:
                raise ValueError
            return cls(int(parts[0][1:]), int(parts[1][1:]), *(f in flags for f in cls.FLAGS))
        except (IndexError, ValueError):
            raise ValueError(
                f"not a plant structure key: {key!r} (e.g. 'd2_k10_play_lag_enc')") from None

    @classmethod
    def of(cls, params: PlantParams, substeps: int) -> Structure:
        """The structure of machine ``params`` simulated with ``substeps`` RK4 steps per tick."""
        return cls(int(params.delay_ticks), int(substeps), params.play > 0, params.T_lag > 0,
                   params.cpr > 0, params.disturbed, params.stribeck_torque > 0,
                   params.shaft_stiffness > 0, params.cogging_torque > 0,
                   params.delay_fraction > 0)


@functools.lru_cache(maxsize=16)
def rollout_function(structure: Structure, tick: float, n_ticks: int) -> ca.Function:
    """The closed-loop rollout over ``n_ticks`` ticks, built once per plant structure.

    Machines of one structure differ only in the parameter vector passed at call time, so the
    simulator's virtual machines and the fleet share a few of these.
    """
    s = structure
    return tick_function(s.delay_ticks, tick, s.substeps, s.play, s.lag, s.quantize,
                         s.disturbed, s.stribeck, s.shaft, s.cogging,
                         s.frac).mapaccum("rollout", n_ticks)


def compile_rollout(structure: Structure, library: str, tick: float, n_ticks: int,
                    flags: str = "-O1") -> None:
    """Generate the C code of a rollout and compile it to ``library`` (same results, ~5x faster).

    The C code evaluates the same operations in the same order as CasADi's virtual machine, so
    the signals agree to the bit (a test checks the encoder counts on every machine).
    """
    fn = rollout_function(structure, tick, n_ticks)
    compile_c(lambda c_file: fn.generate(c_file, {"with_header": False}), library, flags=flags)


class Plant:
    """Closed-loop rollout of one machine for N samples, built once per structure."""

    OUTPUTS = ("theta_enc", "u_cmd", "theta_crank", "tau_m", "gap")

    def __init__(self, params: PlantParams, n: int, dt: float = 1e-3, ticks_per_sample: int = 2,
                 substeps: int = 10, reference_hold: str = "linear",
                 geometry: tuple[float, float] = (0.05, 0.3), library: str | None = None) -> None:
        """``library``: the rollout of this structure compiled by ``compile_rollout``; without
        it the rollout runs in CasADi's virtual machine (same signals, slower)."""
        if reference_hold not in ("linear", "zoh"):
            raise ValueError(f"reference_hold must be 'linear' or 'zoh', not {reference_hold!r}")
        self.params, self.n, self.dt, self.tps = params, n, dt, ticks_per_sample
        self.reference_hold = reference_hold
        self.geometry = geometry  # nominal (l1, l2) through which the rig derives x_slider
        self.structure = Structure.of(params, substeps)
        self._play = self.structure.play
        n_ticks = n * ticks_per_sample
        if library is None:
            self._roll = rollout_function(self.structure, dt / ticks_per_sample, n_ticks)
        else:
            self._roll = ca.external("rollout", str(library))
            inputs = 4 if self.structure.disturbed else 3
            if (self._roll.size1_in(0), self._roll.size1_in(1), self._roll.size2_in(1)) != (
                    self.structure.state_size, inputs, n_ticks):
                raise ValueError(f"{library}: compiled for another plant structure or horizon "
                                 f"than {self.structure.key} with {n_ticks} ticks")
        self._nz = self._roll.size1_in(0)
        self._pv = params.vector()

    def initial_state(self, theta_ref0: float = np.pi) -> np.ndarray:
        """At rest at theta = pi, the crank resting on the play under gravity (gap = -play/2),
        a compliant shaft untwisted.

        The PID's previous error starts at the first error, so a reference that does not start
        exactly at pi gives no derivative kick.
        """
        z0 = np.zeros(self._nz)
        z0[0] = np.pi
        nx = self._nz - 2 - self.params.delay_ticks - int(self.structure.frac)
        if self._play:
            z0[2] = np.pi + 0.5 * self.params.play
        if self.structure.shaft:
            z0[4] = np.pi
        z0[nx + 1] = theta_ref0 - np.pi  # pi is on the encoder grid for any even cpr
        return z0

    def initial_state_derivative(self, name: str) -> np.ndarray:
        """d ``initial_state`` / d parameter ``name`` (a ``PlantParams.vector`` entry): only the
        play moves it, through the crank's resting angle."""
        dz0 = np.zeros(self._nz)
        if name == "play" and self._play:
            dz0[2] = 0.5
        return dz0

    def reference_ticks(self, theta_ref: np.ndarray) -> np.ndarray:
        """theta_ref at the controller ticks: linearly interpolated between samples, or held."""
        if self.reference_hold == "zoh":
            return np.repeat(theta_ref, self.tps)
        t_ticks = np.arange(self.n * self.tps) / self.tps
        return np.interp(t_ticks, np.arange(self.n), theta_ref)

    def run_ticks(self, tau_ff_ticks: np.ndarray, theta_ref_ticks: np.ndarray,
                  noise_ticks: np.ndarray | None = None, torque_ticks: np.ndarray | None = None,
                  params: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Tick-level signals (values at the start of each tick) for tick-level inputs.

        ``noise_ticks``: added to the encoder angle; ``torque_ticks``: a torque on the motor
        shaft (a disturbed structure only); ``params``: this trial's parameter vector
        (``PlantParams.vector``), the machine's by default."""
        nt = self.n * self.tps
        noise = np.zeros(nt) if noise_ticks is None else np.asarray(noise_ticks, dtype=float)
        rows = [tau_ff_ticks, theta_ref_ticks, noise]
        if self.structure.disturbed:
            rows.append(np.zeros(nt) if torque_ticks is None else torque_ticks)
        elif torque_ticks is not None:
            raise ValueError(f"a torque disturbance needs a disturbed plant structure, not "
                             f"{self.structure.key}")
        pv = self._pv if params is None else params
        _, out = self._roll(self.initial_state(float(theta_ref_ticks[0])), np.vstack(rows), pv)
        out = np.array(out)
        return {k: out[i].copy() for i, k in enumerate(self.OUTPUTS)}

    def trial_inputs(self, seed: list[int] | None) -> dict:
        """This trial's draws of the machine's variation (``run_ticks`` keywords): kind k of
        ``VARIATION`` from the stream SeedSequence([*seed, k]); {} for a machine that does not
        vary. ValueError when it varies and ``seed`` is None."""
        prm = self.params
        if not prm.varies:
            return {}
        if seed is None:
            raise ValueError("a machine with trial-to-trial variation needs a trial seed")
        nt = self.n * self.tps

        def stream(kind: str) -> np.random.Generator:
            entropy = [int(x) for x in seed] + [VARIATION.index(kind)]
            return np.random.default_rng(np.random.SeedSequence(entropy))

        out: dict = {}
        if prm.noise_std > 0:
            out["noise_ticks"] = stream("noise_std").normal(0.0, prm.noise_std, nt)
        if prm.disturbed:
            torque = np.zeros(nt)
            if prm.current_std > 0:
                torque += stream("current_std").normal(0.0, prm.current_std, nt)
            if prm.load_std > 0:
                torque += stream("load_std").normal(0.0, prm.load_std)
            out["torque_ticks"] = torque
        if prm.friction_std > 0:
            factor = max(0.0, 1.0 + prm.friction_std * stream("friction_std").standard_normal())
            model = prm.model
            trial = dataclasses.replace(model, tau_c=model.tau_c * factor,
                                        f_c=model.f_c * factor)
            out["params"] = dataclasses.replace(prm, model=trial).vector()
        return out

    def run(self, tau_ff: np.ndarray, theta_ref: np.ndarray,
            seed: list[int] | None = None) -> Experiment:
        """One experiment (trial): tau_ff and theta_ref (N samples), held over each sample's
        ticks. ``seed``: the trial's seed, needed when the machine varies (``trial_inputs``)."""
        tau_ff = np.asarray(tau_ff, dtype=float)
        theta_ref = np.asarray(theta_ref, dtype=float)
        sig = self.run_ticks(np.repeat(tau_ff, self.tps), self.reference_ticks(theta_ref),
                             **self.trial_inputs(seed))
        theta = sig["theta_enc"][:: self.tps]
        tau = sig["u_cmd"].reshape(self.n, self.tps).mean(axis=1)
        crank = sig["theta_crank"][:: self.tps]
        l1, l2 = self.params.model.l1, self.params.model.l2
        return Experiment(theta=theta, x_slider=x_slider_np(theta, *self.geometry), tau=tau,
                          tau_ff=tau_ff,
                          theta_crank=crank, x_slider_true=x_slider_np(crank, l1, l2), ticks=sig)
