"""Which library modules a job runs: the closure behind every rule's ``code`` params.

A module is named by its dotted path inside the library (``control.model``); a package by its
folder (``control``, its ``__init__.py``); the library's own ``__init__.py`` is ``__init__``.
"""

from __future__ import annotations

import ast
import functools
import os
from pathlib import Path

PACKAGE = "hotstart"
ROOT_INIT = "__init__"


def module_path(folder: str | os.PathLike, name: str) -> Path:
    """The source file of library module or package ``name`` in the library ``folder``."""
    if name == ROOT_INIT:
        return Path(folder, "__init__.py")
    path = Path(folder, *name.split("."))
    return path / "__init__.py" if path.is_dir() else path.with_suffix(".py")


def _is_module(folder: str | os.PathLike, parts: list[str]) -> bool:
    path = Path(folder, *parts)
    return (path / "__init__.py").is_file() or path.with_suffix(".py").is_file()


def _with_packages(parts: list[str]) -> list[str]:
    """A module and the packages that Python runs to import it, outermost first."""
    if parts == [ROOT_INIT]:
        return [ROOT_INIT]
    return [ROOT_INIT, *(".".join(parts[:i]) for i in range(1, len(parts) + 1))]


def _resolve(folder: str | os.PathLike, tree: ast.Module, package: list[str] | None,
             where: str, lazy: bool) -> set[str]:
    """Library modules (with their packages) that the imports of ``tree`` name; ``package`` is
    the library package the code is in (None: outside the library, absolute imports only)."""
    out: set[str] = set()
    for node in ast.walk(tree) if lazy else tree.body:
        targets: list[list[str]] = []
        if isinstance(node, ast.Import):
            targets = [a.name.split(".")[1:] for a in node.names
                       if a.name.split(".")[0] == PACKAGE]
        elif isinstance(node, ast.ImportFrom):
            module = (node.module or "").split(".") if node.module else []
            if node.level and package is not None:
                up = node.level - 1
                if up > len(package):
                    raise ValueError(f"{where}: 'from {'.' * node.level}{node.module or ''}' "
                                     "goes above the library")
                stem = [*package[: len(package) - up], *module]
            elif node.level == 0 and module[:1] == [PACKAGE]:
                stem = module[1:]
            else:
                continue
            for alias in node.names:  # a submodule, or a name defined in the module
                sub = [*stem, alias.name]
                targets.append(sub if _is_module(folder, sub) else stem)
        for parts in targets:
            out.update(_with_packages(parts))
    return out


def imports(folder: str | os.PathLike, name: str, *, lazy: bool = False) -> set[str]:
    """Library modules (and their packages) that library module ``name`` imports: relative
    imports of any level and absolute ``hotstart.`` ones; at its top level only, or anywhere
    with ``lazy`` (imports inside functions too)."""
    return set(_imports(str(Path(folder).resolve()), name, lazy,
                        module_path(folder, name).stat().st_mtime_ns))


@functools.cache
def _imports(folder: str, name: str, lazy: bool, mtime: int) -> frozenset[str]:
    """``imports`` of one version of a module (keyed by its mtime): a workflow computes the
    closures of many rules, and a plan parses each module once."""
    path = module_path(folder, name)
    tree = ast.parse(path.read_text(), filename=str(path))
    if name == ROOT_INIT:
        package: list[str] = []
    else:
        parts = name.split(".")
        package = parts if path.name == "__init__.py" else parts[:-1]
    return frozenset(_resolve(folder, tree, package, str(path), lazy) - {name})


def file_imports(path: str | os.PathLike, folder: str | os.PathLike, *,
                 lazy: bool = True) -> set[str]:
    """Library modules (and their packages) that a file outside the library in ``folder``
    imports (a rule script, a benchmark, a test): its absolute ``hotstart.`` imports."""
    tree = ast.parse(Path(path).read_text(), filename=str(path))
    return _resolve(folder, tree, None, str(path), lazy)


def module_closure(folder: str | os.PathLike, modules: tuple[str, ...]) -> list[str]:
    """``modules`` of the library in ``folder``, the packages they belong to and every module
    they import at their top level, followed transitively; sorted. Imports inside functions are
    lazy on purpose and are not followed: a rule that runs one lists it itself."""
    seen: set[str] = set()
    todo = [m for name in modules for m in _with_packages(name.split("."))]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        if not module_path(folder, name).is_file():
            raise ValueError(f"no library module {name!r} in {folder}")
        seen.add(name)
        todo += sorted(imports(folder, name))
    return sorted(seen)
