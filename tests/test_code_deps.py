"""Every rule reruns when library code it runs changes: its ``code`` params cover the library
modules its script imports, and everything those import (hotstart.base.closure)."""

import re

import pytest

from conftest import ROOT
from hotstart.base.closure import file_imports, imports, module_closure

LIBRARY = ROOT / "workflow" / "scripts" / "hotstart"
SCRIPTS = ROOT / "workflow" / "scripts"
RULES = sorted((ROOT / "workflow" / "rules").glob("*.smk"))


def rule_blocks():
    """(rule name, script file, modules listed in code=library(...)) of every rule that runs a
    rule script: from ``script:``, or from ``shell:`` as ``{params.python} {params.script:q}`` with
    ``script=f"{SCRIPTS}/name.py"``."""
    for path in RULES:
        text = path.read_text()
        for block in re.split(r"(?m)^\s*rule\b", text)[1:]:
            script = re.search(r'script:\s*\n\s*"\.\./scripts/(\w+)\.py"', block) or re.search(
                SHELL_SCRIPT, block)
            if script is None:
                continue
            name = re.match(r"\s*(\w+)?", block)[1] or re.search(r'f"(fig_\{\w+\})"', block)[1]
            listed = re.search(r"code=library\(([^)]*)\)", block)
            if listed is None:
                yield name, script[1], None
                continue
            modules = re.sub(r'script="\w+"', "", listed[1])
            yield name, script[1], tuple(re.findall(r'"([\w.]+)"', modules))


SHELL_SCRIPT = (r'script=f"\{SCRIPTS\}/(\w+)\.py",'
                r'(?=[\s\S]*shell:[^\n]*\n\s*"\{params\.python\} \{params\.script:q\})')


def shell_script_rules():
    """(rule name, script, the script named in its code=library(..., script=...)) of every rule
    that runs its rule script from ``shell:``."""
    for path in RULES:
        for block in re.split(r"(?m)^\s*rule\b", path.read_text())[1:]:
            script = re.search(SHELL_SCRIPT, block)
            if script is not None:
                tracked = re.search(r'code=library\([^)]*script="(\w+)"', block)
                yield re.match(r"\s*(\w+)", block)[1], script[1], tracked and tracked[1]


# Library modules that are a job's entry point: what they import lazily is what the job runs.
ENTRY_POINTS = ("study.ilc_job",)


def script_imports(script: str) -> set[str]:
    """Library modules a rule script imports (anywhere in the file, lazy imports included), and
    those the entry points it imports import lazily."""
    direct = file_imports(SCRIPTS / f"{script}.py", LIBRARY)
    lazy = {m for name in direct if name in ENTRY_POINTS
            for m in imports(LIBRARY, name, lazy=True)}
    return direct | lazy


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


def test_shell_rules_track_their_script():
    """A ``shell:`` rule's script is not tracked by Snakemake: its code params must name it."""
    rules = list(shell_script_rules())
    assert {"benchmark_ilc", "hotstart_ilc"} <= {r[0] for r in rules}
    for rule, script, tracked in rules:
        assert tracked == script, f"rule {rule} runs {script}.py but its code names {tracked}"


def test_the_scripts_imports_are_found():
    assert {"study.pairs", "study.runfile", "base.runtime"} <= script_imports("hotstart_ilc")
    assert {"study.predict", "learning.network", "learning.burner_data"} <= script_imports(
        "predict")  # lazily, in the burner branch
    assert "study.figures" in script_imports("figure")  # from hotstart.study import figures


def test_closure_follows_top_level_imports_only():
    closure = module_closure(LIBRARY, ("study.pairs",))
    assert {"study.pairs", "control.ilc", "control.ocp", "control.plant", "control.model",
            "control.codegen", "study.runfile", "base.runtime", "control.tasks"} <= set(closure)
    assert "learning.forest" not in closure and "study.table1" not in closure
    # predict imports its models lazily, method by method
    assert "learning.network" not in module_closure(LIBRARY, ("study.predict",))


def test_closure_holds_the_packages_python_runs_on_import():
    closure = set(module_closure(LIBRARY, ("control.model",)))
    assert closure == {"__init__", "control", "control.model"}


def test_closure_reaches_control_through_a_parent_import(tmp_path):
    """A study module's closure reaches a control module through ``..``, through an absolute
    ``hotstart.`` import and through ``from .. import``, and follows them further."""
    lib = tmp_path / "hotstart"
    files = {
        "__init__.py": "",
        "control/__init__.py": "",
        "control/model.py": "from .tasks import Task\n",
        "control/tasks.py": "Task = 1\n",
        "control/ocp.py": "X = 1\n",
        "control/plant.py": "Y = 1\n",
        "learning/__init__.py": "",
        "learning/forest.py": "Z = 1\n",
        "study/__init__.py": "",
        "study/pairs.py": ("from ..control.model import Task\n"
                           "from hotstart.control.ocp import X\n"
                           "from .. import learning\n"
                           "from ..control import plant\n"
                           "def f():\n"
                           "    from ..learning.forest import Z\n"),
    }
    for name, text in files.items():
        (lib / name).parent.mkdir(parents=True, exist_ok=True)
        (lib / name).write_text(text)
    closure = module_closure(lib, ("study.pairs",))
    assert closure == ["__init__", "control", "control.model", "control.ocp", "control.plant",
                       "control.tasks", "learning", "study", "study.pairs"]
    assert "learning.forest" in imports(lib, "study.pairs", lazy=True)
    (lib / "study" / "bad.py").write_text("from ...outside import x\n")
    with pytest.raises(ValueError, match="above the library"):
        module_closure(lib, ("study.bad",))
    with pytest.raises(ValueError, match="no library module 'study.missing'"):
        module_closure(lib, ("study.missing",))


def predict_code_lists() -> list[tuple[str, ...]]:
    """The module lists of ``predict_code`` in studies.smk, one per branch of methods."""
    text = (ROOT / "workflow" / "rules" / "studies.smk").read_text()
    body = text.split("def predict_code", 1)[1].split("\ndef ", 1)[0]
    return [tuple(re.findall(r'"([\w.]+)"', m)) for m in re.findall(r"library\(([^)]*)\)", body)]


def test_predict_code_covers_every_branch_of_the_script():
    lists = predict_code_lists()
    assert len(lists) == 7  # direct, burner, segment, drive and true models, transfer,
    # the last-iteration starts (twin, twin_no_alpha, oracle_alpha), others
    covered = set().union(*(module_closure(LIBRARY, modules) for modules in lists))
    assert script_imports("predict") <= covered
    direct, burner = (set(module_closure(LIBRARY, m)) for m in lists[:2])
    assert "learning.forest" in direct and "learning.network" not in direct
    assert "learning.network" in burner and "learning.forest" not in burner
