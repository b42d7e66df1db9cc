"""Static checks that belong to the test command: ruff, snakefmt and snakemake --lint."""

import shutil
import subprocess

import pytest

from conftest import ROOT


def test_snakemake_lint_is_clean():
    out = subprocess.run(["snakemake", "--lint"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


@pytest.mark.skipif(shutil.which("ruff") is None, reason="ruff is installed by environment.txt")
def test_ruff_is_clean():
    out = subprocess.run(["ruff", "check", "."], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


def test_rules_are_snakefmt_formatted():
    out = subprocess.run(
        ["snakefmt", "--check", "Snakefile", "workflow/rules"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
