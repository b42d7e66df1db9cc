"""Tasks (Sec. III-B, III-D) and the input parametrization tau = M(task) p (Eq. 9-10).

Sample convention: the paper's sample k (1-based, k = 1..N) is array index k - 1 everywhere.
Breakpoints: the paper writes x = [1, k_left, k_right, N-1, N] (Eq. 9) but places the slider
constraint at N - k_right (Eq. 6). With k_left = k_right = 48 the literal reading would put two
breakpoints on one sample, so the consistent reading, used here, is
[1, k_left, N - k_right, N-1, N].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Task:
    """One task: slider height x_min [m] to clear at samples k_left and N - k_right."""

    x_min: float
    k_left: int
    k_right: int

    @classmethod
    def from_dict(cls, d: dict) -> Task:
        return cls(float(d["x_min"]), int(d["k_left"]), int(d["k_right"]))

    def to_dict(self) -> dict:
        return {"x_min": self.x_min, "k_left": self.k_left, "k_right": self.k_right}

    def constraint_indices(self, n: int) -> tuple[int, int]:
        """Array indices of the slider constraints, samples k_left and N - k_right (Eq. 6)."""
        return self.k_left - 1, n - self.k_right - 1

    def breakpoints(self, n: int) -> np.ndarray:
        """1-based breakpoint samples [1, k_left, N - k_right, N-1, N] (Eq. 9, see module doc)."""
        return np.array([1, self.k_left, n - self.k_right, n - 1, n])

    def check(self, n: int) -> None:
        """Raise ValueError if the breakpoints are not strictly increasing inside 1..N."""
        b = self.breakpoints(n)
        if not (b[0] < b[1] < b[2] < b[3]):
            raise ValueError(
                f"task {self.to_dict()}: need 1 < k_left < N - k_right < N - 1 (N = {n})"
            )


def interpolation_matrix(task: Task, n: int) -> np.ndarray:
    """M (N x 4) with tau = M p interpolating [p1, p2, p3, p4, 0] at the breakpoints (Eq. 9-10)."""
    task.check(n)
    knots = task.breakpoints(n) - 1  # array indices
    k = np.arange(n)
    m = np.zeros((n, 4))
    for j in range(4):
        y = np.zeros(5)
        y[j] = 1.0
        m[:, j] = np.interp(k, knots, y)
    return m


def tau_from_p(p: np.ndarray, task: Task, n: int) -> np.ndarray:
    """Feedforward torque samples tau (N) of parameters p (Eq. 9-10)."""
    return interpolation_matrix(task, n) @ np.asarray(p, dtype=float)


def tasks_from_config(config: dict) -> list[Task]:
    """Tasks in the order of the config's task list (numbered 01, 02, ... in that order)."""
    return [Task.from_dict(t) for t in config["tasks"]]
