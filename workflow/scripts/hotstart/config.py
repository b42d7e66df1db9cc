"""Config checks that a JSON Schema cannot express, with messages that name the key."""

from __future__ import annotations

from pathlib import Path

import yaml

from .model import ModelParams
from .tasks import Task


class ConfigError(ValueError):
    """A config value is missing, out of range or inconsistent; the message names the key."""


def load_schema(path: str | Path) -> dict:
    with open(path) as fh:
        return yaml.safe_load(fh)


def validate_schema(config: dict, schema: dict) -> None:
    """Validate against the JSON Schema; raise ConfigError naming the offending key."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        where = "/".join(str(p) for p in err.absolute_path) or "(top level)"
        raise ConfigError(f"config key '{where}': {err.message}")


def check_config(config: dict) -> None:
    """Cross-field checks: task breakpoints, example task and system, unique system ids."""
    n = int(config["N"])
    tasks = []
    for i, t in enumerate(config["tasks"]):
        task = Task.from_dict(t)
        try:
            task.check(n)
        except ValueError as exc:
            raise ConfigError(f"config key 'tasks/{i}' (task {i + 1:02d}): {exc}") from None
        tasks.append(task)
    if len(set(tasks)) != len(tasks):
        raise ConfigError("config key 'tasks': a task is listed twice")
    if Task.from_dict(config["example_task"]) not in tasks:
        raise ConfigError(f"config key 'example_task': {config['example_task']} is not in 'tasks'")
    ids = [int(s["id"]) for s in config["systems"]]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"config key 'systems': duplicate system id in {ids}")
    if int(config["example_system"]) not in ids:
        raise ConfigError(
            f"config key 'example_system': unknown system {config['example_system']} "
            f"(systems are {ids})"
        )
    unknown = sorted(set(config["model"]) - set(ModelParams.names()))
    if unknown:
        raise ConfigError(f"config key 'model': unknown parameter(s) {unknown}")


def validate(config: dict, schema_path: str | Path) -> None:
    """Schema validation, then the cross-field checks."""
    validate_schema(config, load_schema(schema_path))
    check_config(config)
