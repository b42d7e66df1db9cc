"""Process set-up shared by the rule scripts: thread caps, logging, atomic writes, provenance."""

from __future__ import annotations

import hashlib
import json
import os
import platform
import sys
import tempfile
from pathlib import Path

THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
               "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS")
PACKAGES = ("casadi", "numpy", "scipy", "pandas", "scikit-learn", "torch", "matplotlib",
            "joblib", "snakemake")


def limit_threads(threads: int) -> None:
    """Cap BLAS/OpenMP threads at the job's ``threads`` (call before importing numpy)."""
    for var in THREAD_VARS:
        os.environ[var] = str(int(threads))
    if "numpy" in sys.modules:
        from threadpoolctl import threadpool_limits

        threadpool_limits(int(threads))


def redirect_log(path: str | os.PathLike) -> None:
    """Send this process's stderr to the rule's log file, at the descriptor level too.

    Python warnings and tracebacks, and what C code (IPOPT, gcc) writes to stderr, all land in
    the log.
    """
    log = open(path, "w", buffering=1)  # noqa: SIM115 - lives as long as the process
    os.dup2(log.fileno(), 2)
    sys.stderr = log


MODULES = {"scikit-learn": "sklearn"}  # import names that differ from the package names


def package_versions() -> dict[str, str]:
    """Versions of the study's packages that this process has imported (provenance).

    A package the process never imported cannot have shaped its results, and reading an imported
    module's version costs nothing (an installed-package lookup costs milliseconds each).
    """
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        module = sys.modules.get(MODULES.get(name, name))
        if module is None:
            continue
        version = getattr(module, "__version__", None)
        if not version:  # rare: an installed-package lookup (importlib.metadata costs 11 ms)
            from importlib import metadata

            version = metadata.version(name)
        out[name] = str(version)
    return out


def config_hash(obj: object) -> str:
    """SHA-256 of the canonical JSON of ``obj`` (the config part a result depends on)."""
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, mode) as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
