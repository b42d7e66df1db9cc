"""The twin start: a machine's ILC started where the ILC on its digital twin ended.

The twin is the machine as the fit of its burner run reads it (``learning.identify``,
``identified``), simulated noise-free. The twin's run is the benchmark ILC run on it, with the
study's ILC settings; its last iteration's ``p``, ``theta_ref`` and ``alpha`` (the model
correction that ``p`` and ``theta_ref`` were planned with) start the real machine's ILC, which
goes on from that ``alpha`` (``control.ilc.run_ilc``'s ``alpha0``), as ``transfer`` does from
its donor's. ``oracle_alpha`` starts from the pair's own benchmark run the same way.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..control.model import ModelParams
from ..control.plant import Plant, Structure
from ..learning.identify import fitted_machine

# The starts read from a run's last iteration, and whether each carries its alpha.
LAST_ITERATION_METHODS = {"twin": True, "twin_no_alpha": False, "oracle_alpha": True}


def twin_plant(pc: dict, fit: dict, simulator: dict, rollouts: list[str] | None = None) -> Plant:
    """The digital twin of a pair config's machine: ``fit`` (an ``identify`` document) read
    into the consistent simulator's plant (``simulator``: its config, the fit's priors), with no
    encoder rounding and no trial-to-trial variation.

    ``rollouts``: compiled rollout libraries (``rollout_{structure}.so``); the one of the twin's
    structure is used, and a ValueError names the structure when none is given for it.
    """
    model = ModelParams.from_dict(pc["model"])
    params = fitted_machine(simulator, model, fit)
    sim = pc["simulation"]
    substeps = int(sim["substeps_per_tick"])
    library = None
    if rollouts is not None:
        key = Structure.of(params, substeps).key
        by_key = {Path(r).name.removeprefix("rollout_").removesuffix(".so"): r for r in rollouts}
        if key not in by_key:
            raise ValueError(f"twin of system {pc['system']}: no compiled rollout of structure "
                             f"{key!r} among {sorted(by_key)}")
        library = by_key[key]
    return Plant(params, int(pc["N"]), float(pc["dt"]), int(sim["ticks_per_sample"]), substeps,
                 sim["reference_hold"], (model.l1, model.l2), library)


def last_iteration(record: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(p, theta_ref, alpha) of a run record's last iteration; ValueError naming the pair when
    the run has no iteration (its first control solve failed)."""
    if not record["n_iterations"]:
        raise ValueError(f"run of system {record['system']} task {record['task']:02d} "
                         f"({record['method']}) has no iteration to start from")
    return (np.asarray(record["p"][-1], dtype=float),
            np.asarray(record["theta_ref"][-1], dtype=float),
            np.asarray(record["alpha"][-1], dtype=float))


def predict_last_iteration(method: str, runs: list[dict], pairs: list[tuple[int, int]]) -> dict:
    """The predictions document of a start read from runs' last iterations (``twin``,
    ``twin_no_alpha``: the twin's runs; ``oracle_alpha``: the benchmark runs), one run per pair
    in ``pairs`` order. Each entry names its source run's outcome; ``alpha`` only where the
    method carries it."""
    if method not in LAST_ITERATION_METHODS:
        raise ValueError(f"not a last-iteration start: {method!r} "
                         f"(one of {sorted(LAST_ITERATION_METHODS)})")
    got = [(int(r["system"]), int(r["task"])) for r in runs]
    if got != [(int(s), int(t)) for s, t in pairs]:
        raise ValueError(f"{method}: the runs are not the pairs, in order (first runs {got[:3]},"
                         f" first pairs {list(pairs)[:3]})")
    entries = []
    for r in runs:
        p, theta_ref, alpha = last_iteration(r)
        entry = {"system": int(r["system"]), "task": int(r["task"]),
                 "p": [float(v) for v in p], "theta_ref": [float(v) for v in theta_ref]}
        if LAST_ITERATION_METHODS[method]:
            entry["alpha"] = [float(v) for v in alpha]
        entry["source"] = {"method": r["method"], "n_iterations": int(r["n_iterations"]),
                           "converged": bool(r["converged"]), "failed": bool(r["failed"]),
                           "J": float(r["J"][-1])}
        entries.append(entry)
    return {"method": method, "pairs": entries}
