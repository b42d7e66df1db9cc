"""The study's config files as the Snakefile reads them: the paper's study, then the evidence."""

from __future__ import annotations

import copy
from pathlib import Path

import yaml

# In the Snakefile's order; ``--configfile`` files are merged over both.
CONFIG_FILES = ("config/config.yaml", "config/evidence.yaml")


def merged(base: dict, update: dict) -> dict:
    """``update`` merged over ``base`` as Snakemake's ``--configfile`` merges (nested keys merged,
    lists replaced)."""
    out = copy.deepcopy(base)
    for key, value in update.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_config(root: str | Path, *overrides: str | Path) -> dict:
    """The config files of the checkout at ``root`` merged in order, then ``overrides`` (paths)."""
    config: dict = {}
    for name in (*(Path(root) / f for f in CONFIG_FILES), *map(Path, overrides)):
        with open(name) as fh:
            config = merged(config, yaml.safe_load(fh) or {})
    return config
