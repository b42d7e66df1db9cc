"""The files a rig exchanges with the commissioning procedure: plain CSV and JSON.

A *trial file* is what the rig plays: per sample ``k`` (1..N, every ``dt`` seconds) the
feedforward torque and the reference angle that the rig's PID tracks. A *measured file* is what
the rig returns for it: per sample the encoder angle, the slider position and the total commanded
torque (feedforward + PID). Both carry the trial's number and its ``plan`` (an identifier of the
trial: the rig copies both from the trial file), so a measured file cannot be taken for another
trial, task or machine. Units are in the column names. Every check names the file and the column.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..base.runtime import write_atomic

TRIAL_COLUMNS = ("trial", "plan", "k", "t [s]", "tau_ff [N m]", "theta_ref [rad]")
MEASURED_COLUMNS = ("trial", "plan", "k", "t [s]", "theta [rad]", "x_slider [m]", "tau [N m]")
BURNER_TRIAL = 0  # the burner run's trial number; the ILC's trials are 1, 2, ...
# The largest torque a file may hold [N m]: the study's trials command at most about 16 N m; a
# value beyond this is a unit off (mN m) or a broken sensor, not a trial of this machine class.
TAU_BOUND = 100.0


class InputError(ValueError):
    """A file refused before anything is written; the message names the file and the column."""


@dataclass(frozen=True)
class Trial:
    """One trial to play: its number, its plan and its inputs per sample."""

    trial: int
    plan: str
    tau_ff: np.ndarray  # N m, the feedforward torque of each sample
    theta_ref: np.ndarray  # rad, the reference angle of each sample


@dataclass(frozen=True)
class Measured:
    """What the rig measured in one trial, per sample."""

    trial: int
    plan: str
    theta: np.ndarray  # rad, the encoder angle
    x_slider: np.ndarray  # m, the slider position
    tau: np.ndarray  # N m, the total commanded torque (feedforward + PID)


def plan_id(*parts: object) -> str:
    """A short identifier of a trial from what defines it (JSON-serializable parts)."""
    text = json.dumps(parts, sort_keys=True, default=lambda a: np.asarray(a).tolist())
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def file_sha256(path: str | Path) -> str:
    """The SHA-256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _table(trial: int, plan: str, dt: float, columns: tuple[str, ...],
           signals: list[np.ndarray]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    for k, values in enumerate(zip(*signals, strict=True), start=1):
        # repr of a float reads back to the same float: a file round trip changes no bit
        writer.writerow([trial, plan, k, repr(float((k - 1) * dt)), *(repr(float(v))
                                                                       for v in values)])
    return out.getvalue()


def write_trial(path: str | Path, trial: Trial, dt: float) -> None:
    """Write a trial file (atomically)."""
    write_atomic(path, _table(trial.trial, trial.plan, dt, TRIAL_COLUMNS,
                              [trial.tau_ff, trial.theta_ref]))


def write_measured(path: str | Path, measured: Measured, dt: float) -> None:
    """Write a measured file (atomically)."""
    write_atomic(path, _table(measured.trial, measured.plan, dt, MEASURED_COLUMNS,
                              [measured.theta, measured.x_slider, measured.tau]))


def _read_table(path: str | Path, columns: tuple[str, ...], n: int,
                dt: float) -> tuple[int, str, dict[str, np.ndarray]]:
    """The trial number, the plan and the signal columns of a CSV file, checked: exactly
    ``columns``, ``n`` rows, one trial and plan, k = 1..n, t = (k - 1) dt, finite numbers."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror})") from exc
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        raise InputError(f"{path}: empty, expected the columns {', '.join(columns)}")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in columns if c not in header]
    extra = [c for c in header if c not in columns]
    if missing or extra:
        raise InputError(f"{path}: " + "; ".join(
            ([f"missing column(s) {', '.join(repr(c) for c in missing)}"] if missing else [])
            + ([f"extra column(s) {', '.join(repr(c) for c in extra)}"] if extra else []))
            + f" (expected {', '.join(columns)})")
    if len(set(header)) != len(header):
        raise InputError(f"{path}: a column appears twice in {header}")
    body = rows[1:]
    if len(body) != n:
        raise InputError(f"{path}: {len(body)} samples, the study's trials have N = {n}")
    index = {c: header.index(c) for c in columns}
    for i, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise InputError(f"{path}: line {i} has {len(row)} fields, the header {len(header)}")
    trials = {row[index["trial"]].strip() for row in body}
    plans = {row[index["plan"]].strip() for row in body}
    if len(trials) != 1 or len(plans) != 1:
        raise InputError(f"{path}: columns 'trial' and 'plan' must hold one value each, not "
                         f"{sorted(trials)[:3]} and {sorted(plans)[:3]}")
    try:
        trial = int(trials.pop())
    except ValueError as exc:
        raise InputError(f"{path}: column 'trial' is not an integer ({exc})") from exc
    signals = {}
    for c in columns:
        if c in ("trial", "plan"):
            continue
        values = []
        for i, row in enumerate(body, start=2):
            if not row[index[c]].strip():
                raise InputError(f"{path}: column {c!r}, line {i}: empty (a missing value)")
            try:
                v = float(row[index[c]])
            except ValueError as exc:
                raise InputError(f"{path}: column {c!r}, line {i}: not a number "
                                 f"({row[index[c]]!r})") from exc
            if not math.isfinite(v):
                raise InputError(f"{path}: column {c!r}, line {i}: {v} is not a finite number")
            values.append(v)
        signals[c] = np.array(values)
    if not np.array_equal(signals["k"], np.arange(1, n + 1)):
        raise InputError(f"{path}: column 'k' must count the samples 1..{n}")
    t = signals.pop("t [s]")
    expected = (np.arange(n)) * dt
    if not np.allclose(t, expected, rtol=1e-9, atol=1e-9 * dt):
        ratio = t[1] / expected[1] if n > 1 and expected[1] else float("nan")
        hint = " (a time in ms?)" if abs(ratio - 1000) < 1 else ""
        raise InputError(f"{path}: column 't [s]' must be (k - 1) dt with dt = {dt} s; "
                         f"line 3 has {t[1]!r}{hint}")
    del signals["k"]
    return trial, plans.pop(), signals


def _check_range(path: Path, column: str, values: np.ndarray, bound: float, unit: str) -> None:
    """Refuse a column whose magnitude is beyond what the machine can reach (a wrong unit)."""
    peak = float(np.max(np.abs(values)))
    if peak > bound:
        factor = (" (a unit off by a factor of 1000?)" if peak > 10 * bound
                  and peak / 1000 <= bound else "")
        raise InputError(f"{path}: column {column!r} reaches {peak:.6g}, beyond the "
                         f"{bound:.6g} {unit} the machine can reach{factor}")


def read_trial(path: str | Path, n: int, dt: float, tau_bound: float = TAU_BOUND) -> Trial:
    """A trial file, checked (``_read_table``), its torque within ``tau_bound`` N m and its
    reference within 8 pi rad."""
    trial, plan, s = _read_table(path, TRIAL_COLUMNS, n, dt)
    _check_range(Path(path), "tau_ff [N m]", s["tau_ff [N m]"], tau_bound, "N m")
    _check_range(Path(path), "theta_ref [rad]", s["theta_ref [rad]"], 8 * math.pi, "rad")
    return Trial(trial, plan, s["tau_ff [N m]"], s["theta_ref [rad]"])


def read_measured(path: str | Path, n: int, dt: float, stroke: float,
                  tau_bound: float = TAU_BOUND) -> Measured:
    """A measured file, checked (``_read_table``); the slider within 1.5 ``stroke`` m, the
    angle within 8 pi rad and the torque within ``tau_bound`` N m of zero (a value beyond them
    is a unit off or a broken sensor)."""
    trial, plan, s = _read_table(path, MEASURED_COLUMNS, n, dt)
    path = Path(path)
    _check_range(path, "theta [rad]", s["theta [rad]"], 8 * math.pi, "rad")
    _check_range(path, "x_slider [m]", s["x_slider [m]"], 1.5 * stroke, "m")
    _check_range(path, "tau [N m]", s["tau [N m]"], tau_bound, "N m")
    return Measured(trial, plan, s["theta [rad]"], s["x_slider [m]"], s["tau [N m]"])


def read_json(path: str | Path, kind: str) -> dict:
    """A JSON document of the procedure (``kind``: its ``"kind"`` entry), checked to be one."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text())
    except OSError as exc:
        raise InputError(f"{path}: cannot be read ({exc.strerror})") from exc
    except ValueError as exc:
        raise InputError(f"{path}: not JSON ({exc})") from exc
    if not isinstance(doc, dict) or doc.get("kind") != kind:
        got = doc.get("kind") if isinstance(doc, dict) else type(doc).__name__
        raise InputError(f"{path}: not a {kind} file (its 'kind' is {got!r})")
    return doc


def write_json(path: str | Path, doc: dict) -> None:
    """Write a JSON document atomically."""
    write_atomic(path, json.dumps(doc, indent=1) + "\n")
