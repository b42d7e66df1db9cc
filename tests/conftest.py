"""Shared fixtures: the library on sys.path, the configs, and solvers built once per session."""

from __future__ import annotations

import contextlib
import copy
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

from hotstart.study.configfiles import load_config as load_study_config  # noqa: E402
from hotstart.study.pairs import make_steps, pair_config  # noqa: E402


def load_config(*overrides: str) -> dict:
    """The config files as the Snakefile reads them, with override files of config/ merged over
    them, as ``--configfile`` does."""
    return load_study_config(ROOT, *(ROOT / "config" / name for name in overrides))


@pytest.fixture(scope="session")
def config() -> dict:
    return load_config()


@pytest.fixture()
def config_copy(config) -> dict:
    return copy.deepcopy(config)


@pytest.fixture(scope="session")
def steps(config):
    """Control and correction steps built in memory (not compiled), shared by the tests."""
    return make_steps(pair_config(config, 1, 1))


def copy_workflow(dest: Path) -> Path:
    """The workflow's files (no results) copied into ``dest``."""
    for name in ("Snakefile", "workflow", "config", "profiles"):
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(src, dest / name)
    return dest


def snakemake(cwd: Path, *args: str, timeout: float = 1200) -> subprocess.CompletedProcess:
    """Run snakemake in ``cwd`` (bounded in time) and require success."""
    out = subprocess.run(["snakemake", *args], cwd=cwd, capture_output=True, text=True,
                         timeout=timeout)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return out


@contextlib.contextmanager
def chromium(profile: Path) -> Iterator:
    """A headless Chromium (Selenium's driver), its profile in ``profile``, quit on exit."""
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    options = Options()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--no-first-run", f"--user-data-dir={profile}",
                "--window-size=1400,1000"):
        options.add_argument(arg)
    options.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    try:
        driver.set_page_load_timeout(60)
        yield driver
    finally:
        driver.quit()


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The smoke study run end to end (and the default split's evidence table)."""
    root = copy_workflow(tmp_path_factory.mktemp("smoke"))
    snakemake(root, "all", "results/table1_evidence.csv", "--cores", "2", "--configfile",
              "config/smoke.yaml")
    return root
