"""Hot starts without learning, the references a learned method is measured against.

- The copy baseline: a validation pair starts from the converged (p, theta_ref) of its most
  similar training pair.
- The oracle: a pair starts from its own benchmark's converged (p, theta_ref): the ILC's own
  answer, a reference that uses knowledge no practitioner has.
- The precision segment: starts (1 - lam) converged + lam benchmark initialization, consistent
  by construction (a real OCP solution moved toward the right one).
"""

from __future__ import annotations

import numpy as np

TASK_KEYS = ("x_min", "k_left", "k_right")
Pair = tuple[int, int]


def task_scale(tasks: list[dict]) -> np.ndarray:
    """Range of each task parameter over the task list (1 where it does not vary)."""
    x = np.array([[t[k] for k in TASK_KEYS] for t in tasks], dtype=float)
    span = x.max(axis=0) - x.min(axis=0)
    return np.where(span > 0, span, 1.0)


def copy_donor(pair: Pair, train: list[Pair], tasks: list[dict]) -> Pair:
    """The training pair a validation pair copies its (p, theta_ref) from.

    The same task on a training machine if there is one; otherwise the task nearest in
    (x_min, k_left, k_right), each scaled by its range over the task list. Ties go to the pair's
    own machine, then to the lowest system id, then to the lowest task number.
    """
    if not train:
        raise ValueError("the copy baseline needs at least one training pair")
    system, task = pair
    scale = task_scale(tasks)
    here = np.array([tasks[task - 1][k] for k in TASK_KEYS], dtype=float) / scale

    def rank(donor: Pair) -> tuple:
        there = np.array([tasks[donor[1] - 1][k] for k in TASK_KEYS], dtype=float) / scale
        distance = 0.0 if donor[1] == task else float(np.linalg.norm(there - here))
        return (donor[1] != task, round(distance, 12), donor[0] != system, donor[0], donor[1])

    return min(train, key=rank)


def segment_start(first: tuple[np.ndarray, np.ndarray], last: tuple[np.ndarray, np.ndarray],
                  lam: float) -> tuple[np.ndarray, np.ndarray]:
    """(p, theta_ref) = (1 - lam) * last + lam * first, for both (lam = 0: the oracle)."""
    return tuple((1 - lam) * np.asarray(b, dtype=float) + lam * np.asarray(a, dtype=float)
                 for a, b in zip(first, last, strict=True))
