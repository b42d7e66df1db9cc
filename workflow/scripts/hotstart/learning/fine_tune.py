"""Fine-tuning the network of the simulated set alone on the fleet's real training pairs.

The network trained without any real pair (``real_weight`` 0) is trained further on the real
pairs only, full batch, with Adam at a small learning rate and its scalers kept. How many epochs:
leave one training system out. For each training system, a copy is fine-tuned on the other
systems' pairs and its loss on the left-out system's pairs recorded after every epoch; the number
of epochs (0 included: no fine-tuning) with the lowest mean of those losses is then run on every
real pair. The choice is made on the training pairs alone, and it asks what the validation pairs
ask: how well the tuned network reads a machine it was not tuned on.
"""

from __future__ import annotations

import copy

import numpy as np
import torch

from .network import TrainedNetwork, _tensor, weighted_loss


def _blocks(net: TrainedNetwork, real: dict[str, np.ndarray]) -> list[torch.Tensor]:
    s = net.scalers
    return [_tensor(s.burner.forward(real["burner"])), _tensor(s.task.forward(real["task"])),
            _tensor(s.p.forward(real["p"])), _tensor(s.theta.forward(real["theta"])),
            torch.ones(len(real["p"]))]


def _subset(real: dict[str, np.ndarray], keep: np.ndarray) -> dict[str, np.ndarray]:
    return {k: v[keep] for k, v in real.items()}


def tune(net: TrainedNetwork, real: dict[str, np.ndarray], epochs: int, learning_rate: float,
         seed: int, watch: dict[str, np.ndarray] | None = None
         ) -> tuple[TrainedNetwork, list[float], list[float]]:
    """A copy of ``net`` trained ``epochs`` full-batch Adam steps on ``real`` (keys burner, task,
    p, theta), with the loss on ``real`` and on ``watch`` before the first and after every step
    (``watch``'s list is empty without it)."""
    torch.manual_seed(int(seed))
    tuned = TrainedNetwork(copy.deepcopy(net.model), net.scalers, dict(net.architecture), {})
    train = _blocks(net, real)
    held = _blocks(net, watch) if watch is not None else None
    opt = torch.optim.Adam(tuned.model.parameters(), lr=float(learning_rate))
    train_curve: list[float] = []
    watch_curve: list[float] = []

    def record() -> None:
        tuned.model.eval()
        with torch.no_grad():
            train_curve.append(float(weighted_loss(tuned.model, *train)))
            if held is not None:
                watch_curve.append(float(weighted_loss(tuned.model, *held)))

    record()
    for _ in range(int(epochs)):
        tuned.model.train()
        loss = weighted_loss(tuned.model, *train)
        opt.zero_grad()
        loss.backward()
        opt.step()
        record()
    tuned.model.eval()
    tuned.curves = {"train_loss": train_curve}
    if held is not None:
        tuned.curves["holdout_loss"] = watch_curve
    return tuned, train_curve, watch_curve


def fine_tune(net: TrainedNetwork, real: dict[str, np.ndarray], systems: np.ndarray,
              settings: dict) -> tuple[TrainedNetwork, dict]:
    """(network, record): ``net`` fine-tuned on the real pairs ``real`` of the machines
    ``systems`` (one id per pair) for the number of epochs that leaving one training system out
    chooses, at most ``settings['max_epochs']``, at ``settings['learning_rate']``, seeded by
    ``settings['seed']``. The record has each fold's held-out loss curve, their mean and the
    epochs chosen. With fewer than two training systems there is nothing to leave out: ValueError.
    """
    systems = np.asarray(systems, dtype=int)
    ids = sorted({int(s) for s in systems})
    if len(ids) < 2:
        raise ValueError(f"fine-tuning chooses its epochs by leaving one training system out: "
                         f"it needs two or more training systems with real pairs, got {ids}")
    max_epochs, lr, seed = (int(settings["max_epochs"]), float(settings["learning_rate"]),
                            int(settings["seed"]))
    folds = {}
    for left_out in ids:
        keep = systems != left_out
        _, _, curve = tune(net, _subset(real, keep), max_epochs, lr, seed,
                           watch=_subset(real, ~keep))
        folds[str(left_out)] = curve
    mean = np.mean([folds[str(s)] for s in ids], axis=0)
    epochs = int(np.argmin(mean))  # the first of equal minima: the fewest epochs
    tuned, train_curve, _ = tune(net, real, epochs, lr, seed)
    record = {"epochs": epochs, "max_epochs": max_epochs, "learning_rate": lr,
              "real_pairs": int(len(systems)), "systems": ids,
              "left_out_loss": folds, "left_out_mean": [float(v) for v in mean],
              "real_loss_before": train_curve[0], "real_loss_after": train_curve[-1]}
    return tuned, record
