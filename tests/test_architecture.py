"""The library's folders are its architecture: imports go one way, base <- control <- learning
<- study <- commission, and every script, benchmark and test finds what it imports.

The checks parse the code (every import, lazy ones inside functions included) and run nothing.
"""

import ast
from pathlib import Path

import pytest

from conftest import ROOT

LIBRARY = ROOT / "workflow" / "scripts" / "hotstart"
# What each package may import (besides itself): a layer sees only the layers below it.
ALLOWED = {
    "base": {"base"},
    "control": {"base", "control"},
    "learning": {"base", "control", "learning"},
    "study": {"base", "control", "learning", "study"},
    "commission": {"base", "control", "learning", "study", "commission"},
}


def library_imports(lib: Path):
    """(file, line, importing package, imported module parts) of every import in the library
    ``lib`` that names a library module, relative (any level) or absolute ``hotstart.``."""
    for path in sorted(lib.rglob("*.py")):
        parts = list(path.relative_to(lib).with_suffix("").parts)
        package = parts[:-1]  # a module's package; a package's __init__ is in its own folder
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.ImportFrom):
                module = node.module.split(".") if node.module else []
                if node.level:
                    if node.level - 1 > len(package):
                        yield path, node.lineno, package[:1], ["<above the library>"]
                        continue
                    target = package[: len(package) - (node.level - 1)] + module
                elif module[:1] == ["hotstart"]:
                    target = module[1:]
                else:
                    continue
                for alias in node.names:
                    yield path, node.lineno, package[:1], target + [alias.name]
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.split(".")[0] == "hotstart":
                        yield path, node.lineno, package[:1], alias.name.split(".")[1:]


def violations(lib: Path) -> list[str]:
    """Every import against the layering, and every module outside the layers."""
    out = []
    for path in sorted(lib.rglob("*.py")):
        rel = path.relative_to(lib)
        if len(rel.parts) == 1 and rel.name != "__init__.py":
            out.append(f"{rel}: a module outside the layers {', '.join(ALLOWED)}")
        elif len(rel.parts) > 1 and rel.parts[0] not in ALLOWED:
            out.append(f"{rel}: package {rel.parts[0]!r} is not one of {sorted(ALLOWED)}")
    for path, line, source, target in library_imports(lib):
        rel = path.relative_to(lib)
        if not source:  # the library's own __init__ imports nothing
            out.append(f"{rel}:{line}: the library's __init__ imports {'.'.join(target)}")
        elif source[0] in ALLOWED and target[0] not in ALLOWED[source[0]]:
            out.append(f"{rel}:{line}: {source[0]} imports {'.'.join(target)}")
    return out


def test_imports_follow_the_layers():
    assert violations(LIBRARY) == []


def test_every_layer_is_a_package_with_its_rules_in_its_docstring():
    for name in ALLOWED:
        doc = ast.get_docstring(ast.parse((LIBRARY / name / "__init__.py").read_text()))
        assert doc and "import" in doc, name


LAYERED = {
    "control/model.py": "def f():\n    from ..study.pairs import pair_config\n",
    "control/ocp.py": "from hotstart.learning.forest import fit_forest\n",
    "learning/forest.py": "from ..study import table1\n",
    "learning/network.py": "from ..control.model import ModelParams\n",
    "study/pairs.py": "from ..control.model import ModelParams\nfrom ..learning import forest\n",
    "base/runtime.py": "import hotstart.control.model\n",
    "base/keys.py": "from .runtime import x\n",
    "study/predict.py": "def f():\n    from ..commission.cli import main\n",
    "commission/cli.py": "from ..study.pairs import pair_config\n",
    "stray.py": "",
}


def test_the_check_fails_on_an_import_against_the_layers(tmp_path):
    for name, text in {**LAYERED, "__init__.py": ""}.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text)
    assert violations(tmp_path) == [
        "stray.py: a module outside the layers base, control, learning, study, commission",
        "base/runtime.py:1: base imports control.model",
        "control/model.py:2: control imports study.pairs.pair_config",
        "control/ocp.py:1: control imports learning.forest.fit_forest",
        "learning/forest.py:1: learning imports study.table1",
        "study/predict.py:2: study imports commission.cli.main",
    ]


def defined_names(path: Path) -> set[str]:
    """Names a module defines at its top level (functions, classes, assignments, imports)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets if isinstance(t, ast.Name))
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
        elif isinstance(node, ast.Import | ast.ImportFrom):
            names.update((a.asname or a.name).split(".")[0] for a in node.names)
    return names


def unresolved(path: Path) -> list[str]:
    """Absolute ``hotstart.`` imports of a file that name no module or no name in it."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            modules = [(node.module, [a.name for a in node.names])]
        elif isinstance(node, ast.Import):
            modules = [(a.name, []) for a in node.names]
        else:
            continue
        for module, names in modules:
            parts = module.split(".")
            if parts[0] != "hotstart":
                continue
            base = LIBRARY.joinpath(*parts[1:])
            source = base / "__init__.py" if base.is_dir() else base.with_suffix(".py")
            if not source.is_file():
                out.append(f"{path.name}:{node.lineno}: no module {module}")
                continue
            for name in names:
                if not ((base / name).with_suffix(".py").is_file() or (base / name).is_dir()
                        or name in defined_names(source)):
                    out.append(f"{path.name}:{node.lineno}: {module} has no {name}")
    return out


USERS = sorted([*(ROOT / "benchmarks").glob("*.py"), *(ROOT / "workflow" / "scripts").glob("*.py"),
                *(ROOT / "tests").glob("*.py")])


@pytest.mark.parametrize("path", USERS, ids=[f"{p.parent.name}/{p.name}" for p in USERS])
def test_benchmarks_scripts_and_tests_find_what_they_import(path):
    assert unresolved(path) == []


def test_the_resolution_check_fails_on_a_moved_module(tmp_path):
    script = tmp_path / "old.py"
    script.write_text("from hotstart.model import ModelParams\n"
                      "from hotstart.control.model import NoSuchThing\n"
                      "from hotstart.study import figures\n")
    assert unresolved(script) == ["old.py:1: no module hotstart.model",
                                  "old.py:2: hotstart.control.model has no NoSuchThing"]
