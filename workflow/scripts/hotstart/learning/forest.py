"""The direct approach (Sec. IV-B): two random forests, task and system id -> p -> theta_ref.

Each forest is a bag of CART trees (scikit-learn's BaggingRegressor of DecisionTreeRegressor):
every tree is grown on a bootstrap sample of the training pairs and on a random subset of
``features_per_tree`` input features, drawn once per tree (the paper's psi_j), with the given
maximum depth and minimum samples to split. Training is repeated ``restarts`` times with different
seeds and the forest with the lowest out-of-bag MSE is kept. The out-of-bag prediction of a
sample averages the trees whose bootstrap sample missed it (scikit-learn's own OOB score is R^2
for regressors and single-output only for bagging, so it is computed here).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from sklearn.ensemble import BaggingRegressor
from sklearn.tree import DecisionTreeRegressor

FEATURES = ("x_min", "k_left", "k_right", "s")


@dataclass
class ForestFit:
    """A trained forest with its out-of-bag predictions and the losses of every restart."""

    model: BaggingRegressor
    oob_prediction: np.ndarray
    oob_mse: float
    restart_oob_mse: list[float] = field(default_factory=list)
    restart_seeds: list[int] = field(default_factory=list)


def oob_prediction(model: BaggingRegressor, x: np.ndarray) -> np.ndarray:
    """Average over the trees that did not see each training sample; NaN where all did."""
    n = x.shape[0]
    total = np.zeros((n, model.estimators_[0].n_outputs_))
    count = np.zeros(n)
    for tree, samples, feats in zip(model.estimators_, model.estimators_samples_,
                                    model.estimators_features_, strict=True):
        mask = np.ones(n, dtype=bool)
        mask[samples] = False
        if mask.any():
            pred = tree.predict(x[mask][:, feats])
            total[mask] += pred.reshape(mask.sum(), -1)
            count[mask] += 1
    with np.errstate(invalid="ignore"):
        return total / count[:, None]


def fit_forest(x: np.ndarray, y: np.ndarray, *, n_estimators: int, max_depth: int,
               min_samples_split: int, features_per_tree: int, restarts: int,
               seed: int) -> ForestFit:
    """Train ``restarts`` forests and keep the one with the lowest out-of-bag MSE."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float).reshape(len(x), -1)
    seeds = np.random.SeedSequence(seed).generate_state(restarts).tolist()
    best: ForestFit | None = None
    losses = []
    for s in seeds:
        model = BaggingRegressor(
            DecisionTreeRegressor(max_depth=max_depth, min_samples_split=min_samples_split),
            n_estimators=n_estimators, max_features=min(features_per_tree, x.shape[1]),
            bootstrap=True, bootstrap_features=False, random_state=int(s),
        ).fit(x, y)
        oob = oob_prediction(model, x)
        seen = ~np.isnan(oob).any(axis=1)
        mse = float(np.mean((oob[seen] - y[seen]) ** 2)) if seen.any() else float("inf")
        losses.append(mse)
        if best is None or mse < best.oob_mse:
            best = ForestFit(model, oob, mse)
    assert best is not None
    best.restart_oob_mse = losses
    best.restart_seeds = [int(s) for s in seeds]
    return best


def forest_inputs(tasks: list[dict], systems: list[int]) -> np.ndarray:
    """Forest 1 inputs [x_min, k_left, k_right, s] (s the integer system identifier)."""
    return np.array([[t["x_min"], t["k_left"], t["k_right"], s]
                     for t, s in zip(tasks, systems, strict=True)], dtype=float)


@dataclass
class DirectModel:
    """Forest 1 (task, s -> p) chained into forest 2 (p -> theta_ref)."""

    forest_p: BaggingRegressor
    forest_theta: BaggingRegressor
    info: dict

    def predict(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(p, theta_ref) for forest-1 inputs ``x`` (rows [x_min, k_left, k_right, s])."""
        p = self.forest_p.predict(np.asarray(x, dtype=float)).reshape(len(x), -1)
        theta = self.forest_theta.predict(p).reshape(len(x), -1)
        return p, theta


def train_direct(x: np.ndarray, p: np.ndarray, theta_ref: np.ndarray,
                 settings: dict) -> DirectModel:
    """Both forests of the direct approach (settings: the config's ``forest`` section).

    ``theta_ref_inputs: converged`` trains forest 2 on the benchmark's converged p, each paired
    with its own theta_ref; ``oob`` trains it on forest 1's out-of-bag p instead, the inputs it
    will see at prediction time (stacking). benchmarks/forest_loo.py compares the two.
    """
    kw = {k: int(settings[k]) for k in ("n_estimators", "max_depth", "min_samples_split",
                                        "features_per_tree", "restarts")}
    seeds = np.random.SeedSequence(int(settings["seed"])).generate_state(2)
    fit_p = fit_forest(x, p, seed=int(seeds[0]), **kw)
    if settings["theta_ref_inputs"] == "oob":
        inputs = np.where(np.isnan(fit_p.oob_prediction), p, fit_p.oob_prediction)
    else:
        inputs = np.asarray(p, dtype=float)
    fit_theta = fit_forest(inputs, theta_ref, seed=int(seeds[1]), **kw)
    info = {
        "features": list(FEATURES),
        "forest_p": {"oob_mse": fit_p.oob_mse, "restart_oob_mse": fit_p.restart_oob_mse,
                     "restart_seeds": fit_p.restart_seeds,
                     "kept_restart": int(np.argmin(fit_p.restart_oob_mse))},
        "forest_theta_ref": {"inputs": settings["theta_ref_inputs"], "oob_mse": fit_theta.oob_mse,
                             "restart_oob_mse": fit_theta.restart_oob_mse,
                             "restart_seeds": fit_theta.restart_seeds,
                             "kept_restart": int(np.argmin(fit_theta.restart_oob_mse))},
        "n_train": int(len(x)),
    }
    return DirectModel(fit_p.model, fit_theta.model, info)
