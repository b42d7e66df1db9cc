"""The trial noise of a generated fleet: each fleet meets its own realization of it.

A pair's trials draw their variation from streams rooted at the config's ``seed``: trial
``[seed, system, task, iteration]`` draws kind k from ``SeedSequence([seed, system, task,
iteration, k])`` (``study.pairs.pair_seed``, ``control.plant``). A generated fleet whose machines
vary from trial to trial takes its own seed as that root, so an interval over fleets covers the
trial noise too. A fleet whose machines do not vary keeps the config's: none of its trials draws
a random number, so its runs stay as they are.

The fleet's seed also roots its machines' draws (``SeedSequence([fleet, id, part, key])``) and
its simulated sets' (``[fleet, i]``, ``[fleet, i, 1]``, ``[fleet, i, 2]``): four words or fewer,
which SeedSequence pads with zeros to its pool of four. A trial's stream has five words, so it
meets none of them.
"""

from __future__ import annotations


def varies(config: dict) -> bool:
    """Whether the machines of ``config``'s fleet differ from trial to trial: any of
    ``fleet/variation`` above zero, or an encoder noise of its distribution."""
    fleet = config["fleet"]
    if any(float(v) > 0 for v in fleet.get("variation", {}).values()):
        return True
    encoder = (fleet.get("distribution") or {}).get("encoder", {})
    return any(float(v) > 0 for v in encoder.get("noise_std", [0.0]))


def with_fleet_noise(config: dict, fleet: int) -> dict:
    """``config`` of generated fleet ``fleet``, its ``seed`` the fleet's where its machines vary
    (``varies``), else ``config`` itself."""
    if not varies(config):
        return config
    return {**config, "seed": int(fleet)}
