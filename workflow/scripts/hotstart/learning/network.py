"""The burner-run approach's two-legged network (Sec. IV-C, Fig. 7) in PyTorch.

One leg maps the burner run (N values) through a hidden layer to ``burner_features`` values; the
other passes the 3 task parameters on as they are. The merged representation goes through a
hidden layer; from it, one head gives p (4) and another, through a ``bottleneck`` of 16 values,
gives theta_ref (N). Sigmoid activations. Inputs and outputs are standardized with statistics
of the training set, stored with the weights. The loss is MSE(p) + MSE(theta_ref) on the
standardized outputs (each the mean over its own entries, so the 150 reference samples do not
drown the 4 parameters), weighted per sample.
"""

from __future__ import annotations

import io
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import pandas as pd
import torch
from torch import nn

from ..base.runtime import write_atomic


class TwoLeggedNet(nn.Module):
    """Burner run (N) and task (3) -> p (4) and theta_ref (N), as Fig. 7."""

    def __init__(self, n: int = 150, burner_hidden: int = 64, burner_features: int = 16,
                 trunk_hidden: int = 64, bottleneck: int = 16) -> None:
        super().__init__()
        self.burner_leg = nn.Sequential(nn.Linear(n, burner_hidden), nn.Sigmoid(),
                                        nn.Linear(burner_hidden, burner_features), nn.Sigmoid())
        self.trunk = nn.Sequential(nn.Linear(burner_features + 3, trunk_hidden), nn.Sigmoid())
        self.p_head = nn.Linear(trunk_hidden, 4)
        self.theta_head = nn.Sequential(nn.Linear(trunk_hidden, bottleneck), nn.Sigmoid(),
                                        nn.Linear(bottleneck, n))

    def forward(self, burner: torch.Tensor,
                task: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h = self.trunk(torch.cat([self.burner_leg(burner), task], dim=1))
        return self.p_head(h), self.theta_head(h)


@dataclass
class Scaler:
    """Affine standardization x -> (x - mean) / std; std may be a scalar or per column."""

    mean: np.ndarray
    std: np.ndarray

    @classmethod
    def fit(cls, x: np.ndarray, per_column: bool = True) -> Scaler:
        mean = x.mean(axis=0)
        std = x.std(axis=0) if per_column else np.full(x.shape[1], (x - mean).std())
        return cls(mean, np.where(std > 1e-12, std, 1.0))

    def forward(self, x: np.ndarray) -> np.ndarray:
        return (x - self.mean) / self.std

    def inverse(self, z: np.ndarray) -> np.ndarray:
        return z * self.std + self.mean


@dataclass
class Scalers:
    """Standardization of the four blocks: burner run, task, p, theta_ref."""

    burner: Scaler
    task: Scaler
    p: Scaler
    theta: Scaler

    @classmethod
    def fit(cls, burner, task, p, theta) -> Scalers:
        # Signals share one scale (a per-sample std would blow up the samples near the ends,
        # where every burner run and reference is nearly the same); parameters get their own.
        return cls(Scaler.fit(burner, per_column=False), Scaler.fit(task), Scaler.fit(p),
                   Scaler.fit(theta, per_column=False))

    def to_state(self) -> dict[str, torch.Tensor]:
        return {f"{name}_{part}": torch.as_tensor(getattr(getattr(self, name), part))
                for name in ("burner", "task", "p", "theta") for part in ("mean", "std")}

    @classmethod
    def from_state(cls, state: dict) -> Scalers:
        def get(name: str) -> Scaler:
            return Scaler(state[f"{name}_mean"].numpy(), state[f"{name}_std"].numpy())

        return cls(get("burner"), get("task"), get("p"), get("theta"))


def weighted_loss(model: TwoLeggedNet, burner, task, p, theta, weight) -> torch.Tensor:
    """Weighted mean over samples of MSE(p) + MSE(theta_ref), standardized tensors."""
    p_hat, theta_hat = model(burner, task)
    per_sample = ((p_hat - p) ** 2).mean(dim=1) + ((theta_hat - theta) ** 2).mean(dim=1)
    return (per_sample * weight).sum() / weight.sum()


@dataclass
class TrainedNetwork:
    """The network, its scalers and architecture, and the loss curves of its training."""

    model: TwoLeggedNet
    scalers: Scalers
    architecture: dict
    curves: dict[str, list[float]]

    def predict(self, burner: np.ndarray, task: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(p, theta_ref) in physical units for burner runs (n x N) and tasks (n x 3)."""
        s = self.scalers
        with torch.no_grad():
            p, theta = self.model(_tensor(s.burner.forward(np.atleast_2d(burner))),
                                  _tensor(s.task.forward(np.atleast_2d(task))))
        return s.p.inverse(p.numpy().astype(float)), s.theta.inverse(theta.numpy().astype(float))

    def loss(self, burner, task, p, theta, weight=None) -> float:
        """Unweighted (or weighted) loss on data in physical units."""
        s = self.scalers
        w = np.ones(len(burner)) if weight is None else weight
        with torch.no_grad():
            return float(weighted_loss(self.model, _tensor(s.burner.forward(burner)),
                                       _tensor(s.task.forward(task)), _tensor(s.p.forward(p)),
                                       _tensor(s.theta.forward(theta)), _tensor(w)))

    def state(self) -> dict:
        """What ``torch.save`` stores: weights, scalers, architecture (tensors and plain data)."""
        return {"state_dict": self.model.state_dict(), "scalers": self.scalers.to_state(),
                "architecture": self.architecture}

    @classmethod
    def from_state(cls, state: dict) -> TrainedNetwork:
        model = TwoLeggedNet(**state["architecture"])
        model.load_state_dict(state["state_dict"])
        model.eval()
        return cls(model, Scalers.from_state(state["scalers"]), dict(state["architecture"]), {})


def _tensor(x) -> torch.Tensor:
    return torch.as_tensor(np.asarray(x), dtype=torch.float32)


def fit_adam(make_model: Callable[[], nn.Module], blocks: Sequence[torch.Tensor],
             weight: torch.Tensor, held: Sequence[torch.Tensor], loss: Callable[..., torch.Tensor],
             settings: dict) -> tuple[nn.Module, dict[str, list[float]]]:
    """(model, curves): ``make_model()`` trained with Adam in seeded shuffled minibatches.

    ``loss(model, *blocks)`` is a minibatch's loss (rows of ``blocks`` taken together);
    ``weight`` (one per row) weighs each minibatch in the epoch's train loss; ``loss(model,
    *held)`` is the held-out loss after every epoch. ``settings``: seed, threads, epochs,
    batch_size, learning_rate. The model is made after the seed is set, so its initial weights
    are the seed's.
    """
    torch.manual_seed(int(settings["seed"]))
    torch.set_num_threads(int(settings["threads"]))
    model = make_model()
    opt = torch.optim.Adam(model.parameters(), lr=float(settings["learning_rate"]))
    gen = torch.Generator().manual_seed(int(settings["seed"]))
    curves: dict[str, list[float]] = {"train_loss": [], "holdout_loss": []}
    for _ in range(int(settings["epochs"])):
        model.train()
        order = torch.randperm(len(weight), generator=gen)
        total = total_weight = 0.0
        for idx in torch.split(order, int(settings["batch_size"])):
            batch_loss = loss(model, *(b[idx] for b in blocks))
            opt.zero_grad()
            batch_loss.backward()
            opt.step()
            w = float(weight[idx].sum())
            total, total_weight = total + batch_loss.item() * w, total_weight + w
        model.eval()
        with torch.no_grad():
            curves["train_loss"].append(total / total_weight)
            curves["holdout_loss"].append(float(loss(model, *held)))
    return model, curves


def standardized_blocks(scalers: Scalers, data: dict[str, np.ndarray],
                        weight: np.ndarray) -> list[torch.Tensor]:
    """``weighted_loss``'s tensors of ``data`` (keys burner, task, p, theta) and ``weight``."""
    return [_tensor(scalers.burner.forward(data["burner"])),
            _tensor(scalers.task.forward(data["task"])), _tensor(scalers.p.forward(data["p"])),
            _tensor(scalers.theta.forward(data["theta"])), _tensor(weight)]


def train_network(train: dict[str, np.ndarray], holdout: dict[str, np.ndarray], settings: dict,
                  n: int) -> TrainedNetwork:
    """Train with Adam on ``train`` (keys burner, task, p, theta, weight), seeded.

    ``holdout`` (same keys but weight) gives the validation loss after every epoch.
    """
    arch = {"n": n, **{k: int(settings[k]) for k in ("burner_hidden", "burner_features",
                                                     "trunk_hidden", "bottleneck")}}
    scalers = Scalers.fit(train["burner"], train["task"], train["p"], train["theta"])
    blocks = standardized_blocks(scalers, train, train["weight"])
    held = standardized_blocks(scalers, holdout, np.ones(len(holdout["p"])))
    model, curves = fit_adam(lambda: TwoLeggedNet(**arch), blocks, blocks[4], held,
                             weighted_loss, settings)
    return TrainedNetwork(model, scalers, arch, curves)


class Trained(Protocol):
    """A trained network as ``write_trained`` takes it (``TrainedNetwork``, ``TrainedParamNet``)."""

    curves: dict[str, list[float]]

    def state(self) -> dict: ...


def write_trained(net: Trained, metrics: dict, model: str, metrics_file: str,
                  curves: str | None = None) -> None:
    """Write a trained network's state (``torch.save``) to ``model``, ``metrics`` (JSON) to
    ``metrics_file`` and, given ``curves``, its loss curves (CSV: epoch, then one column per
    curve), each atomically."""
    buf = io.BytesIO()
    torch.save(net.state(), buf)
    write_atomic(model, buf.getvalue())
    if curves is not None:
        table = pd.DataFrame({"epoch": np.arange(1, len(net.curves["train_loss"]) + 1),
                              **net.curves})
        write_atomic(curves, table.to_csv(index=False))
    write_atomic(metrics_file, json.dumps(metrics, indent=1) + "\n")
