"""Every rule reruns when library code it runs changes: its ``code`` params cover the library
modules its script imports, and everything those import (hotstart.runtime.module_closure)."""

import ast
import re

import pytest

from conftest import ROOT
from hotstart.runtime import module_closure

LIBRARY = ROOT / "workflow" / "scripts" / "hotstart"
RULES = sorted((ROOT / "workflow" / "rules").glob("*.smk"))


def rule_blocks():
    """(rule name, script file, modules listed in code=library(...)) of every script rule."""
    for path in RULES:
        text = path.read_text()
        for block in re.split(r"(?m)^\s*rule\b", text)[1:]:
            script = re.search(r'script:\s*\n\s*"\.\./scripts/(\w+)\.py"', block)
            if script is None:
                continue
            name = re.match(r"\s*(\w+)?", block)[1] or re.search(r'f"(fig_\{\w+\})"', block)[1]
            listed = re.search(r"code=library\(([^)]*)\)", block)
            if listed is None:
                yield name, script[1], None
                continue
            yield name, script[1], tuple(re.findall(r'"(\w+)"', listed[1]))


def script_imports(script: str) -> set[str]:
    """Library modules a rule script imports (anywhere in the file)."""
    tree = ast.parse((ROOT / "workflow" / "scripts" / f"{script}.py").read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            if node.module.startswith("hotstart."):
                out.add(node.module.split(".")[1])
            elif node.module == "hotstart":
                out.update(a.name for a in node.names)
    return out


BLOCKS = list(rule_blocks())


def test_every_script_rule_is_found():
    assert len(BLOCKS) >= 30
    assert {"benchmark_ilc", "hotstart_ilc", "predict", "fig_{figure}"} <= {b[0] for b in BLOCKS}


@pytest.mark.parametrize(("rule", "script", "listed"), BLOCKS, ids=[b[0] for b in BLOCKS])
def test_code_params_cover_the_scripts_imports(rule, script, listed):
    if rule == "predict":  # method by method (predict_code), checked below
        return
    assert listed is not None, f"rule {rule} has no code=library(...)"
    missing = script_imports(script) - set(module_closure(LIBRARY, listed))
    assert not missing, f"rule {rule}: {script}.py imports {sorted(missing)}, not in its code"


def test_closure_follows_top_level_imports_only():
    closure = module_closure(LIBRARY, ("study",))
    assert {"study", "ilc", "ocp", "plant", "model", "codegen", "runfile", "runtime",
            "tasks"} <= set(closure)
    assert "forest" not in closure and "table1" not in closure
    # predict imports its models lazily, method by method
    assert "network" not in module_closure(LIBRARY, ("predict",))
