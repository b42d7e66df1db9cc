"""Shared fixtures: the library on sys.path, the configs, and solvers built once per session."""

from __future__ import annotations

import copy
import sys
from pathlib import Path

import pytest
import yaml
from snakemake.utils import update_config

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

from hotstart.study import make_steps, pair_config  # noqa: E402


def load_config(*overrides: str) -> dict:
    """config/config.yaml with override files merged over it, as ``--configfile`` does."""
    with open(ROOT / "config" / "config.yaml") as fh:
        config = yaml.safe_load(fh)
    for name in overrides:
        with open(ROOT / "config" / name) as fh:
            update_config(config, yaml.safe_load(fh))
    return config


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
