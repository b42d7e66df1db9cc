"""Hot-start predictions (p, theta_ref) for validation pairs, one document per method.

Only rule predict imports this; ILC jobs read the documents with ``runfile.prediction_for``.
scikit-learn and torch are imported only by the methods that use them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..control.tasks import Task

if TYPE_CHECKING:
    from ..control.drive_ocp import DriveControlStep
    from ..control.model import ModelParams
    from ..control.ocp import ControlStep
    from ..control.plant import PlantParams
    from ..learning.forest import DirectModel
    from ..learning.network import TrainedNetwork

TASK_KEYS = ("x_min", "k_left", "k_right")

SWAP_MACHINES = 6  # burner runs swapped in for the diagnostics (predict_burner)


def _document(method: str, pairs: list[tuple[int, int]], p: np.ndarray,
              theta: np.ndarray) -> dict:
    return {"method": method, "pairs": [
        {"system": int(s), "task": int(t), "p": [float(v) for v in p[i]],
         "theta_ref": [float(v) for v in theta[i]]}
        for i, (s, t) in enumerate(pairs)]}


def predict_direct(model: DirectModel, pairs: list[tuple[int, int]], tasks: list[dict]) -> dict:
    """Forest 1 on [x_min, k_left, k_right, s], forest 2 on forest 1's p."""
    from ..learning.forest import forest_inputs

    x = forest_inputs([tasks[t - 1] for _, t in pairs], [s for s, _ in pairs])
    p, theta = model.predict(x)
    return _document("direct", pairs, p, theta)


def predict_burner(net: TrainedNetwork, burners: dict[int, np.ndarray],
                   pairs: list[tuple[int, int]], tasks: list[dict]) -> dict:
    """The network on each machine's known burner run and the task parameters.

    Each pair also gets ``p_with_burner_of``: the p predicted with another known machine's burner
    run in place of its own, which shows how much the prediction depends on the burner run: for
    the first ``SWAP_MACHINES`` machines (all of the paper's three; a large fleet's every pair
    would otherwise carry one p per machine, and every hot-start job reads the document).
    """
    burner = np.array([burners[s] for s, _ in pairs])
    task = np.array([[tasks[t - 1][k] for k in TASK_KEYS] for _, t in pairs], dtype=float)
    p, theta = net.predict(burner, task)
    doc = _document("burner", pairs, p, theta)
    for s_other, run in list(burners.items())[:SWAP_MACHINES]:
        p_other, _ = net.predict(np.tile(run, (len(pairs), 1)), task)
        for entry, row in zip(doc["pairs"], p_other, strict=True):
            entry.setdefault("p_with_burner_of", {})[str(s_other)] = [float(v) for v in row]
    return doc


def predict_mean(p_train: np.ndarray, theta_train: np.ndarray,
                 pairs: list[tuple[int, int]]) -> dict:
    """The baseline: the training pairs' mean p and theta_ref for every pair."""
    k = len(pairs)
    return _document("mean", pairs, np.tile(p_train.mean(axis=0), (k, 1)),
                     np.tile(theta_train.mean(axis=0), (k, 1)))


def predict_oracle(p_conv: np.ndarray, theta_conv: np.ndarray,
                   pairs: list[tuple[int, int]]) -> dict:
    """The reference: every pair's own benchmark's converged p and theta_ref (the answer)."""
    return _document("oracle", pairs, p_conv, theta_conv)


def predict_copy(p_train: np.ndarray, theta_train: np.ndarray, train: list[tuple[int, int]],
                 pairs: list[tuple[int, int]], tasks: list[dict]) -> dict:
    """The baseline without learning: the converged p and theta_ref of the most similar
    training pair (``baselines.copy_donor``); each entry names its donor."""
    from .baselines import copy_donor

    index = {pair: i for i, pair in enumerate(train)}
    donors = [copy_donor(pair, train, tasks) for pair in pairs]
    rows = [index[d] for d in donors]
    doc = _document("copy", pairs, p_train[rows], theta_train[rows])
    for entry, (s, t) in zip(doc["pairs"], donors, strict=True):
        entry["donor"] = {"system": int(s), "task": int(t)}
    return doc


def predict_segment(method: str, first: tuple[np.ndarray, np.ndarray],
                    last: tuple[np.ndarray, np.ndarray], pairs: list[tuple[int, int]],
                    lam: float) -> dict:
    """Starts on the segment (1 - lam) converged + lam benchmark initialization, per pair.

    ``first`` and ``last``: (p, theta_ref) arrays (pairs x ...) of the benchmark's first and last
    iterations.
    """
    from .baselines import segment_start

    p, theta = segment_start(first, last, lam)
    return _document(method, pairs, p, theta)


def predict_drive_model(step: DriveControlStep, method: str, model: ModelParams, prior: dict,
                        pairs: list[tuple[int, int]], tasks: list[dict],
                        geometry: tuple[float, float]) -> dict:
    """The ``drive_model`` start of every pair: one drive-aware control step per task on P-hat
    with the prior means; each entry names the prior it was planned with."""
    from .baselines import drive_start, prior_machine

    machine = prior_machine(model, prior)
    by_task = {t: drive_start(step, Task.from_dict(tasks[t - 1]), machine, geometry)
               for t in sorted({t for _, t in pairs})}
    doc = _document(method, pairs, np.array([by_task[t].p for _, t in pairs]),
                    np.array([by_task[t].theta_ref for _, t in pairs]))
    used = {"T_lag": machine.T_lag, "delay_ticks": machine.delay_ticks,
            "tau_c": machine.model.tau_c, "f_c": machine.model.f_c}
    for entry in doc["pairs"]:
        entry["prior"] = used
    return doc


def predict_true_model(steps: dict[int, DriveControlStep], machines: dict[int, PlantParams],
                       pairs: list[tuple[int, int]], tasks: list[dict],
                       geometry: tuple[float, float]) -> dict:
    """The ``true_model`` reference of every pair: the drive-aware control step on the pair's
    machine itself (``steps`` by drive delay); each entry names the machine's drive."""
    from .baselines import drive_start

    sols = [drive_start(steps[machines[s].delay_ticks], Task.from_dict(tasks[t - 1]),
                        machines[s], geometry) for s, t in pairs]
    doc = _document("true_model", pairs, np.array([s.p for s in sols]),
                    np.array([s.theta_ref for s in sols]))
    for entry, (s, _) in zip(doc["pairs"], pairs, strict=True):
        m = machines[s]
        entry["machine"] = {"system": int(s), "T_lag": m.T_lag, "delay_ticks": m.delay_ticks,
                            "k_t": m.model.k_t, "tau_c": m.model.tau_c, "f_c": m.model.f_c}
    return doc


def predict_transfer(step: ControlStep, model: ModelParams, donor_alpha: dict, train,
                     pairs: list[tuple[int, int]], tasks: list[dict]) -> dict:
    """The ``transfer`` start of every validation pair: the control step on P-hat for its task
    with the converged alpha of its copy donor (``donor_alpha`` by training pair); each entry
    holds that alpha, which the ILC goes on from, and names its donor."""
    from .baselines import copy_donor, transfer_start

    donors = [copy_donor(pair, train, tasks) for pair in pairs]
    sols = [transfer_start(step, Task.from_dict(tasks[t - 1]), model, donor_alpha[d])
            for (_, t), d in zip(pairs, donors, strict=True)]
    doc = _document("transfer", pairs, np.array([s.p for s in sols]),
                    np.array([s.theta_ref for s in sols]))
    for entry, (s, t) in zip(doc["pairs"], donors, strict=True):
        entry["donor"] = {"system": int(s), "task": int(t)}
        entry["alpha"] = [float(v) for v in donor_alpha[(s, t)]]
    return doc
