"""A network that reads a machine's parameters from its burner run: the physics head.

Where the two-legged network maps a burner run (and a task) to the control parameters directly,
this one maps the burner run to what the consistent simulator drew for the machine (mechanics
and k_t about P-hat, Coulomb friction, drive lag, play: the parameters ``identified`` fits),
learned on the simulated set, where they are known by construction. The start is then the
consistent labels' control step on the machine so read, as for ``identified``: the learning
replaces the fit, the control step stays physics. The delay is the prior's (the consistent
simulator does not vary it, so there is nothing to learn).

Targets are each parameter's distance from its prior mean in prior standard deviations; the
burner run is standardized with one scale, as the two-legged network's. A multilayer perceptron
(burner run -> hidden -> hidden -> parameters, sigmoid activations), Adam on the mean squared
error, seeded. Its prediction is clipped to the fit's search range (``identification_prior``),
which keeps every machine physical.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from ..control.identification import Prior, with_parameters
from ..control.model import ModelParams
from ..control.plant import PlantParams
from .network import Scaler, _tensor, fit_adam
from .simulator import draw_machine, draw_task, virtual_plant


def replay_machines(sim: dict, nominal: ModelParams, indices, tick: float, substeps: int
                    ) -> list[PlantParams]:
    """The virtual machines of simulated samples ``indices``, drawn again from their streams
    SeedSequence([sim seed, i]) in the simulator's order (model, task, drive and play)."""
    machines = []
    for i in indices:
        rng = np.random.default_rng(np.random.SeedSequence([int(sim["seed"]), int(i)]))
        model = draw_machine(sim, nominal, rng)
        draw_task(sim, rng)
        machines.append(virtual_plant(sim, model, rng, tick, substeps))
    return machines


def parameter_values(machine: PlantParams, names: tuple[str, ...]) -> np.ndarray:
    """The named parameters of a machine (``ModelParams`` fields, ``T_lag``, ``play``)."""
    return np.array([getattr(machine, k) if k in ("T_lag", "play") else getattr(machine.model, k)
                     for k in names], dtype=float)


class ParamNet(nn.Module):
    """Burner run (N) -> hidden -> hidden -> parameters (k), sigmoid activations."""

    def __init__(self, n: int, hidden: int, k: int) -> None:
        super().__init__()
        self.layers = nn.Sequential(nn.Linear(n, hidden), nn.Sigmoid(), nn.Linear(hidden, hidden),
                                    nn.Sigmoid(), nn.Linear(hidden, k))

    def forward(self, burner: torch.Tensor) -> torch.Tensor:
        return self.layers(burner)


@dataclass
class TrainedParamNet:
    """The parameter network, its burner scaler, the prior it reads in, and its loss curves."""

    model: ParamNet
    burner: Scaler
    prior: Prior
    delay_ticks: int
    architecture: dict
    curves: dict[str, list[float]]

    def standardized(self, burner: np.ndarray) -> np.ndarray:
        """Predicted prior standard deviations from the mean (n x k), unclipped."""
        with torch.no_grad():
            z = self.model(_tensor(self.burner.forward(np.atleast_2d(burner))))
        return z.numpy().astype(float)

    def values(self, burner: np.ndarray) -> np.ndarray:
        """Predicted parameters (n x k), clipped to the prior's search range."""
        return np.clip(self.prior.values(self.standardized(burner)), self.prior.lower,
                       self.prior.upper)

    def machine(self, burner: np.ndarray, template: PlantParams) -> PlantParams:
        """The machine whose burner run is ``burner``, as the network reads it."""
        return with_parameters(template, self.prior.names, self.values(burner)[0],
                               self.delay_ticks)

    def state(self) -> dict:
        """What ``torch.save`` stores (tensors and plain data)."""
        p = self.prior
        return {"state_dict": self.model.state_dict(), "architecture": self.architecture,
                "burner_mean": torch.as_tensor(self.burner.mean),
                "burner_std": torch.as_tensor(self.burner.std), "names": list(p.names),
                **{f"prior_{k}": torch.as_tensor(getattr(p, k))
                   for k in ("mean", "std", "lower", "upper")},
                "delay_ticks": int(self.delay_ticks)}

    @classmethod
    def from_state(cls, state: dict) -> TrainedParamNet:
        model = ParamNet(**state["architecture"])
        model.load_state_dict(state["state_dict"])
        model.eval()
        prior = Prior(names=tuple(state["names"]),
                      **{k: state[f"prior_{k}"].numpy() for k in ("mean", "std", "lower", "upper")})
        return cls(model, Scaler(state["burner_mean"].numpy(), state["burner_std"].numpy()), prior,
                   int(state["delay_ticks"]), dict(state["architecture"]), {})


def train_param_network(burner: np.ndarray, values: np.ndarray, holdout: tuple[np.ndarray,
                        np.ndarray], prior: Prior, delay_ticks: int, settings: dict
                        ) -> TrainedParamNet:
    """Train on burner runs (n x N) and their machines' parameters (n x k, in ``prior``'s
    order); ``holdout`` (burner runs, parameters) gives the validation loss after every epoch.
    ``settings``: hidden, epochs, batch_size, learning_rate, seed, threads."""
    arch = {"n": int(burner.shape[1]), "hidden": int(settings["hidden"]), "k": len(prior.names)}
    scaler = Scaler.fit(burner, per_column=False)

    def blocks(b: np.ndarray, v: np.ndarray) -> tuple[torch.Tensor, torch.Tensor]:
        return _tensor(scaler.forward(b)), _tensor((v - prior.mean) / prior.std)

    def mse(model: nn.Module, x: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
        return ((model(x) - y) ** 2).mean()

    data = blocks(burner, values)
    model, curves = fit_adam(lambda: ParamNet(**arch), data, torch.ones(len(data[0])),
                             blocks(*holdout), mse, settings)
    return TrainedParamNet(model, scaler, prior, int(delay_ticks), arch, curves)


def holdout_errors(net: TrainedParamNet, burner: np.ndarray, values: np.ndarray
                   ) -> dict[str, dict[str, float]]:
    """Per parameter: the rms error of the network's reading and of the prior mean, in prior
    standard deviations, over held-out samples (as ``identified``'s table has them)."""
    p = net.prior
    read = (net.values(burner) - values) / p.std
    prior = (p.mean - values) / p.std
    return {k: {"network_rms": float(np.sqrt(np.mean(read[:, j] ** 2))),
                "prior_rms": float(np.sqrt(np.mean(prior[:, j] ** 2)))}
            for j, k in enumerate(p.names)}
