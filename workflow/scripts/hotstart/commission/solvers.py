"""The compiled solvers and rollouts of the procedure, built on first use and cached.

The same libraries as the workflow's rule ``build_solver``, ``build_rollout`` and
``build_sensitivity`` build (same generators, same names), so a study's ``results/solvers`` can
serve as the cache. The default cache is ``$HOTSTART_CACHE``, else ``$XDG_CACHE_HOME/hotstart``
(``~/.cache/hotstart``), in a folder per set of settings the code depends on (N, dt, the ticks per
sample, the CasADi version), so a study of another N gets its own.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path

from ..base.runtime import config_hash, installed_version
from ..control.drive_ocp import DriveControlStep
from ..control.ocp import ControlStep, CorrectionStep, compile_solver
from ..control.plant import Structure, compile_rollout
from ..control.sensitivity import compile_sensitivity
from ..learning.identify import CANDIDATES


def default_cache(config: dict) -> Path:
    """The cache folder of a config's compiled code."""
    root = os.environ.get("HOTSTART_CACHE")
    if root is None:
        base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
        root = Path(base) / "hotstart"
    key = config_hash({"N": config["N"], "dt": config["dt"],
                       "ticks_per_sample": config["simulation"]["ticks_per_sample"],
                       "casadi": installed_version("casadi")})
    return Path(root) / key[:12]


class SolverCache:
    """Compiled libraries in ``folder``, each built the first time it is asked for.

    ``progress``: called with a line for a person when a library is built (it takes seconds)."""

    def __init__(self, config: dict, folder: str | Path | None = None,
                 progress: Callable[[str], None] | None = None) -> None:
        self.config = config
        self.folder = Path(folder) if folder is not None else default_cache(config)
        self.progress = progress or (lambda line: None)

    def _get(self, name: str, build: Callable[[str], None]) -> str:
        path = self.folder / name
        if not path.exists():
            self.folder.mkdir(parents=True, exist_ok=True)
            self.progress(f"building {name} in {self.folder} (once)")
            t0 = time.perf_counter()
            build(str(path))
            self.progress(f"built {name} in {time.perf_counter() - t0:.1f} s")
        return str(path)

    def _tick(self) -> tuple[float, int]:
        tps = int(self.config["simulation"]["ticks_per_sample"])
        return float(self.config["dt"]) / tps, int(self.config["N"]) * tps

    def step(self, kind: str) -> str:
        """The control (``control_step``) or correction (``correction_step``) NLP."""
        step = {"control_step": ControlStep, "correction_step": CorrectionStep}[kind]
        substeps = int(self.config["ilc"]["model_substeps"])
        return self._get(f"{kind}_rk{substeps}.so", lambda out: compile_solver(
            step, out, int(self.config["N"]), float(self.config["dt"]), substeps))

    def drive(self, delay_ticks: int) -> str:
        """The drive-aware control step of a drive delay (the identified start's)."""
        substeps = int(self.config["simulator"]["ocp_substeps"])
        tps = int(self.config["simulation"]["ticks_per_sample"])
        return self._get(f"drive_control_step_d{int(delay_ticks)}_rk{substeps}.so",
                         lambda out: compile_solver(
                             DriveControlStep, out, int(self.config["N"]),
                             float(self.config["dt"]), substeps, delay_ticks=int(delay_ticks),
                             ticks_per_sample=tps))

    def rollout(self, structure: Structure) -> str:
        """The closed-loop rollout of a plant structure."""
        return self._get(f"rollout_{structure.key}.so",
                         lambda out: compile_rollout(structure, out, *self._tick()))

    def sensitivity(self, structure: Structure) -> str:
        """The fit's exact sensitivities of a plant structure."""
        return self._get(f"sensitivity_{structure.key}.so", lambda out: compile_sensitivity(
            structure, CANDIDATES, out, *self._tick()))
