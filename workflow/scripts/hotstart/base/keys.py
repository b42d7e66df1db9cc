"""Names every layer shares: the keys of the benchmark dataset's files (``dataset.csv``,
``theta_ref.npz``), which the study writes and the learning side reads."""

from __future__ import annotations

P_COLUMNS = ["p1", "p2", "p3", "p4"]  # the converged p of a pair in dataset.csv


def theta_ref_key(system: int, task: int) -> str:
    """Key of a pair in theta_ref.npz, e.g. ``sys1_task11``."""
    return f"sys{system}_task{task:02d}"
