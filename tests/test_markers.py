"""The README's two test commands select what they say: the full one every test, the one for a
user without root every test but the SLURM and the browser tests."""

import subprocess
import sys

from conftest import ROOT

NO_ROOT = "not cluster and not browser"


def collected(*args: str) -> set[str]:
    out = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", *args],
                         cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    return {line for line in out.stdout.splitlines() if "::" in line}


def test_the_commands_select_what_the_readme_says():
    every, no_root = collected(), collected("-m", NO_ROOT)
    left_out = every - no_root
    assert no_root < every
    # every test of the SLURM module and the report's browser test, nothing else
    assert {t for t in every if t.startswith("tests/test_cluster.py::")} <= left_out
    assert "tests/test_workflow.py::test_report_shows_table1_in_headless_chromium" in left_out
    assert all(t.startswith("tests/test_cluster.py::") or "chromium" in t for t in left_out)
    assert any(t.startswith("tests/test_cluster_helpers.py::") for t in no_root)  # no SLURM
    assert any(t.startswith("tests/test_evidence_smoke.py::") for t in no_root)  # slow, kept
    readme = (ROOT / "README.md").read_text()
    assert f'python -m pytest -m "{NO_ROOT}"' in readme and "&& python -m pytest\n" in readme
