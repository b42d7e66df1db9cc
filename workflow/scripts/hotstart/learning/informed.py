"""The two-legged network given the identified parameters as extra inputs (the informed network).

Fig. 7's network with one change: beside the 3 task parameters, its second leg passes on the
machine's parameters as identification reads them from the burner run (``identified``'s 16, in
prior standard deviations from the prior mean), so the trunk sees the burner run's features, the
task and the fit. Trained as the consistent network is (``network`` settings, the simulated set
with its held-out tenth, the real pairs at ``real_weight``), on each simulated machine's own fit
of its burner run and each real machine's, by ``network.py``'s training loop.
"""

from __future__ import annotations

import numpy as np
from torch import nn

from .network import (
    Scalers,
    TrainedNetwork,
    TwoLeggedNet,
    fit_adam,
    standardized_blocks,
    weighted_loss,
)


class InformedNet(TwoLeggedNet):
    """Burner run (N), task (3) and fitted parameters (``extra``) -> p (4) and theta_ref (N)."""

    def __init__(self, n: int = 150, burner_hidden: int = 64, burner_features: int = 16,
                 trunk_hidden: int = 64, bottleneck: int = 16, extra: int = 16) -> None:
        super().__init__(n, burner_hidden, burner_features, trunk_hidden, bottleneck)
        self.trunk = nn.Sequential(nn.Linear(burner_features + 3 + extra, trunk_hidden),
                                   nn.Sigmoid())


class InformedNetwork(TrainedNetwork):
    """A trained informed network: its ``task`` inputs are [x_min, k_left, k_right, fit]."""

    @classmethod
    def from_state(cls, state: dict) -> InformedNetwork:
        model = InformedNet(**state["architecture"])
        model.load_state_dict(state["state_dict"])
        model.eval()
        return cls(model, Scalers.from_state(state["scalers"]), dict(state["architecture"]), {})


def fit_inputs(fits: list[dict], names: tuple[str, ...]) -> np.ndarray:
    """Fit documents (``Identified.to_dict``) as rows of prior standard deviations from the
    prior mean, in ``names``' order."""
    return np.array([[(f["parameters"][k] - f["prior_mean"][k]) / f["prior_std"][k]
                      for k in names] for f in fits], dtype=float)


def train_informed(train: dict[str, np.ndarray], holdout: dict[str, np.ndarray], settings: dict,
                   n: int) -> InformedNetwork:
    """Train with Adam on ``train`` (keys burner, task with the fit appended, p, theta,
    weight), seeded; ``holdout`` gives the validation loss after every epoch."""
    extra = int(train["task"].shape[1]) - 3
    arch = {"n": n, "extra": extra, **{k: int(settings[k]) for k in (
        "burner_hidden", "burner_features", "trunk_hidden", "bottleneck")}}
    s = Scalers.fit(train["burner"], train["task"], train["p"], train["theta"])
    data = standardized_blocks(s, train, train["weight"])
    held = standardized_blocks(s, holdout, np.ones(len(holdout["p"])))
    model, curves = fit_adam(lambda: InformedNet(**arch), data, data[4], held, weighted_loss,
                             settings)
    return InformedNetwork(model, s, arch, curves)
