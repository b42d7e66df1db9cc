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


def package_versions(installed: tuple[str, ...] = ()) -> dict[str, str]:
    """Versions of the study's packages that this process has imported (provenance), and of the
    ``installed`` ones that ran it from outside without being imported (a ``shell:`` job's
    Snakemake), in ``PACKAGES`` order.

    A package the process never imported cannot have shaped its results, and reading an imported
    module's version costs nothing (an installed-package lookup costs milliseconds each). A name
    in ``installed`` that is not one of ``PACKAGES`` raises KeyError.
    """
    unknown = set(installed) - set(PACKAGES)
    if unknown:
        raise KeyError(f"installed: not one of the study's packages: {sorted(unknown)}")
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        module = sys.modules.get(MODULES.get(name, name))
        if module is None:
            version = installed_version(name) if name in installed else None
            if version is not None:
                out[name] = version
            continue
        version = getattr(module, "__version__", None)
        if not version:  # rare: an installed-package lookup (importlib.metadata costs 11 ms)
            from importlib import metadata

            version = metadata.version(name)
        out[name] = str(version)
    return out


def installed_version(name: str) -> str | None:
    """The ``__version__`` a package declares in its ``__init__.py``, read without importing it
    (``import snakemake`` alone costs 0.2 s); None if it is not installed. A package that does
    not declare it there is looked up in its installed metadata (None if it has none)."""
    import importlib.util
    import re

    spec = importlib.util.find_spec(MODULES.get(name, name))
    if spec is None:
        return None
    if spec.origin and spec.origin.endswith("__init__.py"):
        declared = re.search(r"""^__version__ = ["']([^"']+)["']""",
                             Path(spec.origin).read_text(), re.M)
        if declared:
            return declared[1]
    from importlib import metadata

    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:  # a module without installed metadata
        return None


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
