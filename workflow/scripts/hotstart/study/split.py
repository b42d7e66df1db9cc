"""The training / validation split of the machine-task pairs (Sec. V-A)."""

from __future__ import annotations

import numpy as np

Pair = tuple[int, int]  # (system, task number)


def split_pairs(config: dict) -> tuple[list[Pair], list[Pair]]:
    """(train, validation) pairs: tasks_per_system random tasks of each training system.

    Each training system draws its tasks independently from its own stream
    SeedSequence([split.seed, system]); a pure function of the config. Both lists are sorted.
    """
    sp = config["split"]
    n_tasks = len(config["tasks"])
    train: list[Pair] = []
    for system in sp["train_systems"]:
        rng = np.random.default_rng(np.random.SeedSequence([int(sp["seed"]), int(system)]))
        tasks = rng.choice(np.arange(1, n_tasks + 1), size=int(sp["tasks_per_system"]),
                           replace=False)
        train += [(int(system), int(t)) for t in sorted(tasks)]
    chosen = set(train)
    validation = [(int(s["id"]), t) for s in config["systems"] for t in range(1, n_tasks + 1)
                  if (int(s["id"]), t) not in chosen]
    return sorted(train), sorted(validation)


def split_document(config: dict) -> dict:
    """The split as written to results/split.json."""
    train, validation = split_pairs(config)
    return {"train": [{"system": s, "task": t} for s, t in train],
            "validation": [{"system": s, "task": t} for s, t in validation]}
