"""Datasets of the burner-run approach: the simulated shards and the real training pairs."""

from __future__ import annotations

import numpy as np
import pandas as pd


def load_shards(paths: list[str]) -> dict[str, np.ndarray]:
    """The simulated set: all shards concatenated in sample order."""
    parts = [dict(np.load(p)) for p in paths]
    keys = ("index", "burner", "task", "p", "theta_ref", "params", "success", "status")
    data = {k: np.concatenate([part[k] for part in parts]) for k in keys}
    order = np.argsort(data["index"])
    data = {k: v[order] for k, v in data.items()}
    data["param_names"] = parts[0]["param_names"]
    return data


def load_burner_runs(paths: dict[int, str]) -> dict[int, np.ndarray]:
    """Known burner runs of the real machines, by system id."""
    return {int(s): pd.read_csv(p)["x_slider"].to_numpy(dtype=float) for s, p in paths.items()}


def holdout_split(n: int, fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(train, holdout) indices: a seeded random ``fraction`` of n held out."""
    order = np.random.default_rng(np.random.SeedSequence([seed, 1])).permutation(n)
    k = max(1, int(round(fraction * n)))
    return np.sort(order[k:]), np.sort(order[:k])


def training_sets(sim: dict[str, np.ndarray], real: dict[str, np.ndarray], settings: dict
                  ) -> tuple[dict, dict, dict]:
    """(train, holdout, counts): simulated samples with a held-out tenth, plus the real pairs.

    Failed label solves are left out and counted; the real pairs (keys burner, task, p, theta)
    join the training part only, with weight ``real_weight``; simulated samples weigh 1.
    """
    ok = np.flatnonzero(sim["success"])
    fit, held = holdout_split(ok.size, float(settings["holdout_fraction"]), int(settings["seed"]))
    fit, held = ok[fit], ok[held]

    def block(idx):
        return {"burner": sim["burner"][idx], "task": sim["task"][idx].astype(float),
                "p": sim["p"][idx], "theta": sim["theta_ref"][idx]}

    train = block(fit)
    for key in ("burner", "task", "p", "theta"):
        train[key] = np.concatenate([train[key], real[key]])
    train["weight"] = np.concatenate([np.ones(fit.size),
                                      np.full(len(real["p"]), float(settings["real_weight"]))])
    counts = {"simulated": int(sim["success"].size), "failed_label_solves":
              int((~sim["success"]).sum()), "simulated_train": int(fit.size),
              "simulated_holdout": int(held.size), "real_train": int(len(real["p"]))}
    return train, block(held), counts


def subsample(train: dict, n_real: int, keep: int, seed: int) -> dict:
    """The first ``keep`` simulated samples of a seeded shuffle of ``train``, plus its real pairs.

    The real pairs sit at the end of ``train`` (see :func:`training_sets`).
    """
    n_sim = len(train["p"]) - n_real
    order = np.random.default_rng(np.random.SeedSequence([seed, 3])).permutation(n_sim)
    idx = np.concatenate([np.sort(order[:keep]), np.arange(n_sim, n_sim + n_real)])
    return {k: v[idx] for k, v in train.items()}


def real_training_pairs(pairs: list[tuple[int, int]], burners: dict[int, np.ndarray],
                        tasks: list[dict], table: pd.DataFrame, refs) -> dict[str, np.ndarray]:
    """The real training pairs: their machine's burner run, task, converged p and theta_ref
    (empty arrays of the right widths when there are none: the simulated set alone)."""
    from .training import converged_targets

    if not pairs:
        n = len(next(iter(burners.values())))
        return {"burner": np.zeros((0, n)), "task": np.zeros((0, 3)), "p": np.zeros((0, 4)),
                "theta": np.zeros((0, n))}
    p, theta = converged_targets(table, refs, pairs)
    return {"burner": np.array([burners[s] for s, _ in pairs]),
            "task": np.array([[tasks[t - 1][k] for k in ("x_min", "k_left", "k_right")]
                              for _, t in pairs], dtype=float),
            "p": p, "theta": theta}


def network_datasets(simulated: list[str], burner: list[str], systems: list[int], split: dict,
                     tasks: list[dict], dataset: str, theta_ref: str, settings: dict
                     ) -> tuple[dict, dict, dict, dict]:
    """(real, train, holdout, counts) of the network from the workflow's files.

    The training pairs whose benchmark never converged are left out (``training.
    usable_training_pairs``) and named in ``counts``.
    """
    from .training import converged_flags, pair_records, usable_training_pairs

    table = pd.read_csv(dataset)
    pairs, dropped = usable_training_pairs(
        converged_flags(table), [(d["system"], d["task"]) for d in split["train"]])
    burners = load_burner_runs(dict(zip(systems, burner, strict=True)))
    real = real_training_pairs(pairs, burners, tasks, table, np.load(theta_ref))
    train, holdout, counts = training_sets(load_shards(simulated), real, settings)
    counts["real_not_converged"] = pair_records(dropped)
    return real, train, holdout, counts


def burner_gap(real: dict[int, np.ndarray], simulated: np.ndarray) -> dict:
    """How far each real burner run lies from the simulated ones (L2 to the nearest), next to
    the median nearest-neighbour distance among the simulated runs themselves."""
    sim = np.asarray(simulated, dtype=float)
    sq = (sim**2).sum(axis=1)
    gram = sq[:, None] + sq[None, :] - 2 * sim @ sim.T
    np.fill_diagonal(gram, np.inf)
    within = np.sqrt(np.maximum(gram.min(axis=1), 0.0))
    return {"real_to_nearest_simulated": {str(s): float(np.linalg.norm(sim - run, axis=1).min())
                                          for s, run in sorted(real.items())},
            "simulated_to_nearest_simulated_median": float(np.median(within)),
            "simulated_to_nearest_simulated_max": float(within.max())}
