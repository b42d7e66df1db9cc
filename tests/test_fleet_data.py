"""The fleet's data given a fair chance: fine-tuning the network of the simulated set alone on the
real pairs (its epochs chosen by leaving a training system out), the network at other weights of
the real pairs, identified under a wrong prior, and the table that holds them together."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from conftest import ROOT, copy_workflow, snakemake
from hotstart.learning.fine_tune import fine_tune
from hotstart.learning.network import TrainedNetwork, train_network
from hotstart.study.config import ConfigError, validate
from hotstart.study.fleet_data import fleet_data_markdown, fleet_data_table

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
N = 12  # samples of a toy burner run and reference
SETTINGS = {"burner_hidden": 8, "burner_features": 4, "trunk_hidden": 8, "bottleneck": 4,
            "epochs": 60, "batch_size": 32, "learning_rate": 1e-2, "seed": 3, "threads": 1}


def toy_data(rng: np.random.Generator, n: int, gain: np.ndarray, shift: float = 0.0) -> dict:
    """Burner runs (n x N) whose level is a machine's gain; p and theta_ref follow the gain and
    the task, plus ``shift`` on p: what the simulator gets wrong."""
    g = gain.reshape(-1, 1)
    task = rng.uniform(0, 1, size=(n, 3))
    burner = g * np.linspace(0, 1, N) + 0.01 * rng.standard_normal((n, N))
    p = np.hstack([g + task[:, :1], 2 * g, task[:, 1:2] - g, g * task[:, 2:3]]) + shift
    theta = g * np.sin(np.linspace(0, 3, N)) + task[:, :1]
    return {"burner": burner, "task": task, "p": p, "theta": theta}


@pytest.fixture(scope="module")
def simulated_network() -> TrainedNetwork:
    rng = np.random.default_rng(0)
    sim = toy_data(rng, 400, rng.uniform(0.5, 1.5, 400))
    train = {**sim, "weight": np.ones(400)}
    held = toy_data(rng, 40, rng.uniform(0.5, 1.5, 40))
    return train_network(train, held, SETTINGS, n=N)


def real_pairs(shifts: dict[int, float]) -> tuple[dict, np.ndarray]:
    """7 pairs of each machine: one burner run (gain) per machine, its own shift of p."""
    rng = np.random.default_rng(1)
    parts, systems = [], []
    for system, shift in shifts.items():
        gain = np.full(7, 0.7 + 0.3 * system)
        parts.append(toy_data(rng, 7, gain, shift))
        systems += [system] * 7
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}, np.array(systems)


def loss(net: TrainedNetwork, data: dict) -> float:
    return net.loss(data["burner"], data["task"], data["p"], data["theta"])


TUNE = {"max_epochs": 150, "learning_rate": 1e-2, "seed": 5}


def test_a_shift_the_machines_share_is_learned_from_their_pairs(simulated_network):
    real, systems = real_pairs({2: 1.0, 3: 1.0})
    tuned, record = fine_tune(simulated_network, real, systems, TUNE)
    assert 0 < record["epochs"] <= TUNE["max_epochs"]
    assert record["real_loss_after"] < 0.5 * record["real_loss_before"]
    # the left-out system's loss fell on both folds: what one machine teaches holds for the other
    for curve in record["left_out_loss"].values():
        assert min(curve) < 0.5 * curve[0]
    # a third machine with the same shift, never tuned on, is read better too
    third, _ = real_pairs({1: 1.0})
    assert loss(tuned, third) < 0.5 * loss(simulated_network, third)
    # the base network is left as it was, and the same inputs give the same weights
    again, _ = fine_tune(simulated_network, real, systems, TUNE)
    for a, b in zip(tuned.model.parameters(), again.model.parameters(), strict=True):
        assert torch.equal(a, b)


def test_shifts_that_do_not_carry_over_are_not_tuned_on(simulated_network):
    """Each machine's own offset: tuning on one moves the other away from its truth, so leaving
    a system out stops early (here at once) and the network stays the simulated set's."""
    real, systems = real_pairs({2: 1.0, 3: -1.0})
    tuned, record = fine_tune(simulated_network, real, systems, TUNE)
    assert record["epochs"] == 0 == int(np.argmin(record["left_out_mean"]))
    assert record["real_loss_after"] == record["real_loss_before"]
    for a, b in zip(tuned.model.parameters(), simulated_network.model.parameters(), strict=True):
        assert torch.equal(a, b)


def test_fine_tuning_needs_two_training_systems(simulated_network):
    real, systems = real_pairs({2: 1.0})
    with pytest.raises(ValueError, match="two or more training systems"):
        fine_tune(simulated_network, real, systems, TUNE)


def run(iterations: int, first: float = 0.5) -> dict:
    """A run record: converged after ``iterations`` (never, above the budget of 10), its first
    motion ``first`` away from its last."""
    return {"converged": iterations <= 10, "iterations_to_converge":
            iterations if iterations <= 10 else None, "budget": 10, "n_iterations": 10,
            "x_slider": [[first, 0.0]] + [[0.0, 0.0]] * 9}


def test_fleet_data_table_by_hand():
    pairs = [(1, t) for t in range(1, 5)]
    benchmark = {p: run(4, first=1.0) for p in pairs}
    its = {"sim": 2, "w10": 2, "w100": 3, "ft": 1, "id": 1, "drive": 4,
           "sim-x": 4, "w10-x": 3, "w100-x": 3, "ft-x": 2, "id-x": 1, "drive-x": 11}
    hot = {m: {p: run(i) for p in pairs} for m, i in its.items()}

    def setting(name: str, tail: str) -> dict:
        return {"name": name, "network": [f"sim{tail}", f"w10{tail}", f"w100{tail}", f"ft{tail}"],
                "identified": f"id{tail}", "drive": f"drive{tail}", "sim_only": f"sim{tail}",
                "prior": {"T_lag": [3.5e-3, 5e-4], "delay_ticks": 2}}

    table = fleet_data_table(benchmark, hot, [setting("default", ""), setting("x", "-x")],
                             [0.0, 10.0, 100.0], {"default": 40, "x": 0}, 200, 1, 0.95)
    row = table.set_index(["setting", "label"])
    assert row.loc[("default", "network, real weight 0"), "saved"] == 50
    assert row.loc[("default", "network, fine-tuned (40 epochs)"), "minus_sim_only"] == 25
    assert row.loc[("x", "network, real weight 10"), "minus_sim_only"] == 25
    assert row.loc[("x", "network, real weight 0"), "minus_default_prior"] == -50
    assert row.loc[("x", "identified"), "minus_default_prior"] == 0
    assert row.loc[("x", "drive_model"), "not_converged"] == 4
    # every pair alike: the bootstrap has nothing to vary
    assert row.loc[("x", "network, fine-tuned (0 epochs)"), "minus_default_prior_low"] == -25
    md = fleet_data_markdown(table)
    assert "| x (lag 3.5 ms, delay 2) | network, real weight 10 | 25 [25, 25] | +25 [+25, +25] |" \
        " -25 [-25, -25] |" in md
    assert "bootstrap over the 4 validation pairs" in md
    assert (table["initial_motion"] == 50).all()


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda f: f.update(priors=["lag7"]), "'evidence/reading/fleet_data/priors/0'"),
        (lambda f: f.update(real_weights=[-1, 10]), "'evidence/reading/fleet_data/real_weights"),
        (lambda f: f["fine_tune"].update(max_epochs=0),
         "'evidence/reading/fleet_data/fine_tune/max_epochs'"),
        (lambda f: f["fine_tune"].update(learning_rate=0),
         "'evidence/reading/fleet_data/fine_tune/learning_rate'"),
    ],
)
def test_bad_fleet_data_settings_name_the_key(config_copy, mutate, key):
    mutate(config_copy["evidence"]["reading"]["fleet_data"])
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_dry_run_plans_the_fleet_data(tmp_path):
    root = copy_workflow(tmp_path)
    out = snakemake(root, "-n", "evidence_fleet_data", "--configfile", "config/smoke.yaml")
    plan = out.stdout
    # today's weight is today's network, 0 the simulated set alone: one new weight per prior
    assert "output: results/models/network_consistent_w100.pt" in plan
    assert "network_consistent_w10.pt" not in plan and "network_consistent_w0.pt" not in plan
    for prior in ("lag2", "delay1"):
        assert f"output: results/models/network_consistent-{prior}_w100.pt" in plan
        assert f"output: results/models/network_consistent-{prior}_sim_only.pt" in plan
        assert f"output: results/models/network_consistent-{prior}_finetuned.pt" in plan
        assert f"output: results/identified-{prior}/sys3.json" in plan
        assert f"output: results/hotstart/identified-{prior}/sys1/task01.json" in plan
    assert "output: results/models/network_consistent_finetuned.pt" in plan
    assert "consistent-lag5_w100" not in plan  # only the priors of fleet_data/priors


def test_fine_tune_job_on_the_smoke_study(smoke):
    target = "results/models/network_consistent_finetuned.json"
    out = snakemake(smoke, target, "--cores", "2", "--configfile", "config/smoke.yaml")
    assert out.returncode == 0
    record = json.loads((smoke / target).read_text())
    assert record["systems"] == [2, 3] and record["real_pairs"] >= 3
    assert 0 <= record["epochs"] <= record["max_epochs"]
    assert len(record["left_out_mean"]) == record["max_epochs"] + 1


def test_fraction_curve_pairs_the_network_with_the_simulated_set_by_split():
    import pandas as pd

    from hotstart.study.fleet_data import fraction_curve, fraction_markdown

    rows = []
    values = {4: {"net": [30, 34], "sim": [35, 35]}, 14: {"net": [40, 44], "sim": [34, 36]}}
    for k, by_method in values.items():
        for method, per_split in by_method.items():
            for split, v in zip((1, 2), per_split, strict=True):
                rows.append({"tasks_per_system": k, "split": split, "method": method,
                             "fidelity": "", "system": "pooled", "metric": "iterations_saved",
                             "value": float(v), "n_pairs": 72 - 2 * k, "n_not_converged": 0})
    curve = fraction_curve(pd.DataFrame(rows), "net", "sim", 0.95)
    cell = curve.set_index(["tasks_per_system", "kind", "method"])["mean"]
    assert cell[(4, "saving", "net")] == 32 and cell[(4, "minus reference", "net")] == -3
    assert cell[(14, "minus reference", "net")] == 7
    md = fraction_markdown(curve, "net", "sim", "pooled", 72, "Covers y.")
    assert "| 14 (39% of the pairs) | 44 | 42 [" in md and "Covers y." in md


def test_the_parameter_network_reads_what_the_burner_run_shows():
    """Two parameters, one written into the burner run and one not: the network reads the first
    far better than its prior mean, the second no better; its readings stay in the search range
    and survive a save and load."""
    from hotstart.control.identification import Prior
    from hotstart.learning.param_network import TrainedParamNet, holdout_errors, train_param_network

    rng = np.random.default_rng(4)
    prior = Prior(names=("m3", "T_lag"), mean=np.array([1.0, 3.5e-3]),
                  std=np.array([0.1, 5e-4]), lower=np.array([0.5, 1e-3]),
                  upper=np.array([1.5, 6e-3]))
    z = rng.standard_normal((500, 2))
    values = prior.mean + prior.std * z
    burner = z[:, :1] * np.linspace(0, 1, N) + 0.05 * rng.standard_normal((500, N))
    settings = {"epochs": 80, "batch_size": 32, "learning_rate": 3e-3, "seed": 1, "threads": 1,
                "hidden": 16}
    net = train_param_network(burner[:450], values[:450], (burner[450:], values[450:]), prior, 2,
                              settings)
    errors = holdout_errors(net, burner[450:], values[450:])
    assert errors["m3"]["network_rms"] < 0.3 * errors["m3"]["prior_rms"]
    assert errors["T_lag"]["network_rms"] > 0.8 * errors["T_lag"]["prior_rms"]
    far = net.values(100 * burner[:5])
    assert (far >= prior.lower).all() and (far <= prior.upper).all()
    back = TrainedParamNet.from_state(net.state())
    assert np.array_equal(back.values(burner[:5]), net.values(burner[:5]))
    assert back.delay_ticks == 2 and back.prior.names == prior.names


def test_param_network_job_replays_the_smoke_simulated_set(smoke):
    """The job draws every simulated machine again from its stream (and refuses if a draw
    differs from the stored parameters), then reads all 16 parameters."""
    target = "results/models/param_network.json"
    out = snakemake(smoke, target, "--cores", "2", "--configfile", "config/smoke.yaml")
    assert out.returncode == 0
    metrics = json.loads((smoke / target).read_text())
    assert len(metrics["parameters"]) == 16 and {"T_lag", "play"} <= set(metrics["parameters"])
    assert metrics["holdout"] + metrics["train"] == metrics["samples"]


def test_gap_figure_draws_each_start_it_has():
    import pandas as pd

    from hotstart.study.gap_figure import gap_figure, start_kind

    def table(methods: list[str]) -> pd.DataFrame:
        return pd.DataFrame([{"kind": "saving", "method": m, "metric": "iterations_saved",
                              "system": "average", "mean": 10.0 * i, "ci_low": 10.0 * i - 2,
                              "ci_high": 10.0 * i + 2} for i, m in enumerate(methods)])

    methods = ["true_model", "identified", "burner/consistent", "drive_model"]
    fig = gap_figure({"over splits": table(methods), "over fleets": table(methods[:3])},
                     methods, "true_model", "average")
    splits, fleets = fig.axes[:2]
    assert len(splits.lines) > len(fleets.lines)  # the fleets' table lacks drive_model
    assert [t.get_text() for t in splits.get_yticklabels()] == methods
    assert [start_kind(m) for m in methods] == ["reference", "identification", "network",
                                                "no reading"]


def test_the_informed_network_uses_the_fit_the_burner_run_does_not_show():
    """A machine property that the toy burner run hides but the fit reads: the informed network
    predicts p from it, the plain two-legged network cannot; a saved network loads back."""
    from hotstart.learning.informed import InformedNetwork, fit_inputs, train_informed

    rng = np.random.default_rng(7)

    def data(n: int) -> dict:
        gain = rng.uniform(0.5, 1.5, n)
        d = toy_data(rng, n, gain)
        d["burner"] = 0.01 * rng.standard_normal((n, N))  # shows nothing of the gain
        d["fit"] = ((gain - 1.0) / 0.3).reshape(-1, 1)
        return d

    train, held = data(400), data(60)
    plain = train_network({**train, "weight": np.ones(400)}, held, SETTINGS, n=N)
    informed = train_informed({**train, "task": np.hstack([train["task"], train["fit"]]),
                               "weight": np.ones(400)},
                              {**held, "task": np.hstack([held["task"], held["fit"]])},
                              SETTINGS, n=N)
    assert informed.curves["holdout_loss"][-1] < 0.5 * plain.curves["holdout_loss"][-1]
    back = InformedNetwork.from_state(informed.state())
    x = np.hstack([held["task"], held["fit"]])
    p_back, p_net = back.predict(held["burner"], x)[0], informed.predict(held["burner"], x)[0]
    assert np.array_equal(p_back, p_net)
    doc = {"parameters": {"m3": 1.3}, "prior_mean": {"m3": 1.0}, "prior_std": {"m3": 0.1}}
    assert fit_inputs([doc], ("m3",)).tolist() == [[pytest.approx(3.0)]]


def test_informed_network_jobs_on_the_smoke_study(smoke):
    """Each simulated machine fitted, the informed network trained on the fits and the real
    pairs, its start written for every validation pair."""
    target = "results/predictions/burner_consistent_informed.json"
    out = snakemake(smoke, target, "--cores", "2", "--configfile", "config/smoke.yaml")
    assert out.returncode == 0
    fits = np.load(smoke / "results" / "simulated" / "consistent" / "fits" / "shard0.npz")
    assert fits["values"].shape == (len(fits["index"]), 16) and int(fits["delay_ticks"]) == 2
    metrics = json.loads((smoke / "results" / "models" /
                          "network_consistent_informed.json").read_text())
    assert metrics["architecture"]["extra"] == 16 and "T_lag" in metrics["fit_inputs"]
    doc = json.loads((smoke / target).read_text())
    split = json.loads((smoke / "results" / "split.json").read_text())
    assert len(doc["pairs"]) == len(split["validation"])
    assert doc["method"] == "burner_consistent_informed" and len(doc["pairs"][0]["p"]) == 4


def test_wrong_prior_table_by_hand():
    """Each start against identified under its own prior and against itself at the default
    prior, worked out by hand on 4 pairs whose benchmark converges after 4 iterations."""
    from hotstart.study.wrong_priors import wrong_prior_markdown, wrong_prior_table

    pairs = [(1, t) for t in range(1, 5)]
    benchmark = {p: run(4, first=1.0) for p in pairs}
    its = {"net": 3, "big": 2, "par": 2, "id": 1, "net-x": 4, "big-x": 3, "par-x": 11, "id-x": 1}
    hot = {m: {p: run(i) for p in pairs} for m, i in its.items()}

    def setting(name: str, tail: str, delay: int) -> dict:
        return {"name": name, "prior": {"T_lag": [2e-3, 5e-4], "delay_ticks": delay},
                "identified": f"id{tail}",
                "starts": [[f"net{tail}", "today's"], [f"big{tail}", "big"],
                           [f"par{tail}", "param_network"], [f"id{tail}", "identified"]]}

    table = wrong_prior_table(benchmark, hot, [setting("default", "", 2), setting("x", "-x", 1)],
                              200, 1, 0.95)
    row = table.set_index(["setting", "label"])
    assert row.loc[("default", "big"), "saved"] == 50  # 2 of 4 iterations each
    assert row.loc[("default", "today's"), "minus_identified"] == -50  # 25 against 75
    assert row.loc[("x", "today's"), "saved"] == 0
    assert row.loc[("x", "big"), "minus_default_prior"] == -25
    assert row.loc[("x", "param_network"), "saved"] == -175  # 11 (never converged) against 4
    assert row.loc[("x", "param_network"), "not_converged"] == 4
    assert row.loc[("x", "identified"), "minus_default_prior"] == 0
    assert row.loc[("x", "big"), "minus_identified_high"] == -50  # every pair alike
    md = wrong_prior_markdown(table)
    assert "| x (lag 2 ms, delay 1) | big | 25 [25, 25] | -50 [-50, -50] | -25 [-25, -25] |" in md
    assert "| default (lag 2 ms, delay 2) | identified | 75 [75, 75] |  |  |" in md


def test_dry_run_plans_the_larger_networks_under_wrong_priors(tmp_path):
    root = copy_workflow(tmp_path)
    out = snakemake(root, "-n", "evidence_wrong_priors", "--configfile", "config/smoke.yaml")
    plan = out.stdout
    for prior in ("lag2", "delay1"):  # fleet_data/priors, at the smoke variants' 80 samples
        assert f"output: results/models/network_consistent-{prior}_n80.pt" in plan
        assert f"output: results/simulated/consistent-{prior}_n80/shard3.npz" in plan
        assert f"output: results/models/param_network-{prior}.pt" in plan
        assert f"output: results/hotstart/param_network-{prior}/sys1/task01.json" in plan
    assert "output: results/hotstart/burner_consistent_n80/sys1/task01.json" in plan
    assert "output: results/predictions/param_network.json" in plan
    assert "param_network-lag5" not in plan
    # the delay of the prior: the parameter network under delay1 controls with one tick
    block = plan.split("output: results/predictions/param_network-delay1.json")[0]
    assert "results/solvers/drive_control_step_d1_rk" in block.rsplit("rule ", 1)[1]
