"""Run files: one JSON document per ILC run (schema: workflow/schemas/run.schema.json)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..base.runtime import package_versions
from ..control.ilc import ILCRun
from ..control.tasks import Task

SCHEMA_VERSION = 1
SIGNALS = ("theta_ref", "tau_ff", "tau", "theta", "x_slider", "alpha")


def _floats(a) -> list[float]:
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def run_record(run: ILCRun, *, system: int, task_number: int, task: Task, method: str,
               n: int, dt: float, budget: int, iterations_to_converge: int | None,
               seed: list[int], config_sha256: str,
               installed: tuple[str, ...] = ()) -> dict:
    """The JSON-ready record of an ILC run: per-iteration lists plus summary and provenance
    (``installed``: packages that ran the job from outside, as
    ``base.runtime.package_versions`` takes them)."""
    its = run.iterations
    rec: dict = {
        "schema_version": SCHEMA_VERSION,
        "method": method,
        "system": int(system),
        "task": int(task_number),
        **task.to_dict(),
        "N": int(n),
        "dt": float(dt),
        "budget": int(budget),
        "n_iterations": len(its),
        "p": [_floats(it.p) for it in its],
    }
    for name in SIGNALS:
        if name in ("theta_ref", "alpha"):
            rec[name] = [_floats(getattr(it, name)) for it in its]
        else:
            rec[name] = [_floats(getattr(it.experiment, name)) for it in its]
    rec["E"] = [float(it.E) for it in its]
    rec["nu"] = [_floats(it.nu) for it in its]
    rec["J"] = [float(it.J) for it in its]
    rec["iterations_to_converge"] = iterations_to_converge
    rec["converged"] = iterations_to_converge is not None
    rec["failed"] = bool(run.failed)
    rec["solves"] = run.solves
    rec["seed"] = [int(s) for s in seed]
    rec["provenance"] = {"packages": package_versions(installed), "config_sha256": config_sha256}
    return rec


def dumps(record: dict) -> str:
    """Deterministic JSON text of a record (NaN is refused)."""
    return json.dumps(record, allow_nan=False, separators=(",", ":")) + "\n"


def load(path: str | Path) -> dict:
    with open(path) as fh:
        return json.load(fh)


def initial_motion(record: dict) -> float:
    """||x_slider,1 - x_slider,last||_2 of a run (Sec. V); NaN when it has no iteration."""
    xs = record["x_slider"]
    if not xs:
        return float("nan")
    return float(np.linalg.norm(np.asarray(xs[0]) - np.asarray(xs[-1])))


def prediction_entry(document: dict, system: int, task: int) -> dict:
    """The entry of one pair in a predictions document; KeyError naming it if there is none."""
    for entry in document["pairs"]:
        if entry["system"] == system and entry["task"] == task:
            return entry
    raise KeyError(f"{document['method']} predictions: no pair system {system} task {task:02d} "
                   "(is it a validation pair?)")


def prediction_for(document: dict, system: int, task: int) -> tuple[np.ndarray, np.ndarray]:
    """(p, theta_ref) of one pair; KeyError naming it if the document has none."""
    entry = prediction_entry(document, system, task)
    return np.asarray(entry["p"]), np.asarray(entry["theta_ref"])


def prediction_alpha(document: dict, system: int, task: int) -> np.ndarray | None:
    """The model correction a pair's start was planned with (``transfer``), else None."""
    alpha = prediction_entry(document, system, task).get("alpha")
    return None if alpha is None else np.asarray(alpha, dtype=float)
