"""The ILC jobs as shell commands (hotstart.study.ilc_job): their arguments, their run files and
their logs."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tomllib

import pytest
import snakemake as snakemake_package

from conftest import ROOT, snakemake
from hotstart.base.runtime import installed_version, package_versions

ARGS = ["--control", "c.so", "--correction", "k.so", "--rollout", "r.so", "--output", "o.json"]


def job(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "workflow/scripts/benchmark_ilc.py", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)


def test_a_pair_that_is_not_json_is_refused_naming_it():
    out = job("--pair", "{'seed': 1}", *ARGS)
    assert out.returncode == 2
    assert "--pair is not JSON" in out.stderr


def test_a_pair_that_is_not_an_object_is_refused():
    out = job("--pair", "[1, 2]", *ARGS)
    assert out.returncode == 2
    assert "--pair is not a JSON object" in out.stderr


def test_a_benchmark_job_refuses_predictions():
    out = job("--pair", "{}", *ARGS, "--predictions", "p.json")
    assert out.returncode != 0
    assert "--predictions is not for method 'benchmark'" in out.stderr


def test_an_installed_package_is_named_without_being_imported():
    assert installed_version("snakemake") == snakemake_package.__version__
    assert installed_version("no_such_package_here") is None
    assert installed_version("docs_check") is None  # importable, but no installed metadata
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert installed_version("hotstart") == project["version"]  # installed by environment.txt
    code = ("import sys; sys.path.insert(0, 'workflow/scripts');"
            "from hotstart.base.runtime import package_versions;"
            "v = package_versions(('snakemake',));"
            "assert 'snakemake' not in sys.modules, 'imported';"
            "assert list(v)[-1] == 'snakemake', v; print(v['snakemake'])")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == snakemake_package.__version__
    with pytest.raises(KeyError, match="not one of the study's packages"):
        package_versions(("slurm",))


@pytest.mark.parametrize("rule", ["benchmark_ilc", "hotstart_ilc"])
def test_a_job_rerun_alone_repeats_its_run_file_and_its_log(smoke, tmp_path, rule):
    """One ILC job rerun through its rule (``--force``) writes the run file the whole study
    wrote, and a log with the run's lines only."""
    root = tmp_path / "study"
    shutil.copytree(smoke, root, symlinks=True)
    split = json.loads((root / "results" / "split.json").read_text())
    pair = next(p for p in split["validation"] if p["system"] == 2)
    system, task = pair["system"], f"{int(pair['task']):02d}"
    if rule == "benchmark_ilc":
        target, name = f"results/benchmark/sys{system}/task{task}.json", f"sys{system}_task{task}"
    else:
        target = f"results/hotstart/burner/sys{system}/task{task}.json"
        name = f"burner_sys{system}_task{task}"
    before = (root / target).read_bytes()
    snakemake(root, target, "--cores", "1", "--force", "--configfile", "config/smoke.yaml")
    assert (root / target).read_bytes() == before
    record = json.loads(before)
    assert record["provenance"]["packages"]["snakemake"] == snakemake_package.__version__
    assert "torch" not in record["provenance"]["packages"]
    log = (root / "results" / "logs" / rule / f"{name}.log").read_text().splitlines()
    assert re.fullmatch(r"ILC run: [\d.]+ s", log[0]), log
    assert re.fullmatch(r"job: start [\d.]+ end [\d.]+ \(Unix s\)", log[-1]), log
    assert len(log) == 2, log  # no failed solve in the smoke study
