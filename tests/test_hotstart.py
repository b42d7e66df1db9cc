"""The hot-start half: split, forests, simulator, network, Table I and the hot-start jobs."""

import copy
import subprocess
import sys

import numpy as np
import pytest
import torch

from conftest import ROOT, load_config
from hotstart.control.model import ModelParams
from hotstart.control.plant import PlantParams
from hotstart.learning.forest import fit_forest, forest_inputs, train_direct
from hotstart.learning.network import TrainedNetwork, TwoLeggedNet, train_network, weighted_loss
from hotstart.learning.simulator import PERTURBED, draw_machine, shard_indices
from hotstart.study.split import split_pairs
from hotstart.study.table1 import iterations, table1


def test_split_draws_seven_tasks_of_systems_2_and_3(config):
    train, validation = split_pairs(config)
    assert len(train) == 14 and len(validation) == 58
    assert {s for s, _ in train} == {2, 3}
    assert sum(s == 2 for s, _ in train) == 7 and sum(s == 3 for s, _ in train) == 7
    assert not set(train) & set(validation)
    assert set(train) | set(validation) == {(s, t) for s in (1, 2, 3) for t in range(1, 25)}
    assert split_pairs(copy.deepcopy(config)) == (train, validation)  # a pure function
    other = copy.deepcopy(config)
    other["split"]["seed"] += 1
    assert split_pairs(other)[0] != train


def test_split_draws_each_system_independently(config):
    one = copy.deepcopy(config)
    one["split"]["train_systems"] = [3]
    train, _ = split_pairs(config)
    assert split_pairs(one)[0] == [p for p in train if p[0] == 3]


def test_forest_keeps_the_restart_with_lowest_oob_mse():
    rng = np.random.default_rng(0)
    x = rng.uniform(size=(14, 4))
    y = np.column_stack([x @ rng.normal(size=4) for _ in range(4)]) + 0.1 * rng.normal(size=(14, 4))
    fit = fit_forest(x, y, n_estimators=20, max_depth=5, min_samples_split=2,
                     features_per_tree=3, restarts=6, seed=3)
    assert len(fit.restart_oob_mse) == 6
    assert fit.oob_mse == min(fit.restart_oob_mse)
    assert len(set(fit.restart_oob_mse)) > 1  # restarts really differ
    # The kept forest's OOB MSE is recomputed from its own trees.
    assert np.mean((fit.oob_prediction - y) ** 2) == pytest.approx(fit.oob_mse)
    # Every tree sees 3 of the 4 features, drawn per tree.
    feats = [tuple(sorted(f)) for f in fit.model.estimators_features_]
    assert all(len(f) == 3 for f in feats) and len(set(feats)) > 1


def test_forest_on_an_unseen_system_id_predicts_a_seen_one(config):
    rng = np.random.default_rng(1)
    tasks = [config["tasks"][i] for i in rng.choice(24, 14, replace=False)]
    systems = [2] * 7 + [3] * 7
    x = forest_inputs(tasks, systems)
    p = rng.normal(size=(14, 4)) + 3.0 * (np.array(systems) == 3)[:, None]
    theta = rng.normal(size=(14, 150))
    model = train_direct(x, p, theta, {**config["forest"], "restarts": 2})
    probe = forest_inputs([config["tasks"][0]] * 3, [1, 2, 3])
    p_hat, theta_hat = model.predict(probe)
    assert theta_hat.shape == (3, 150)
    # s = 1 falls below every threshold between 2 and 3: it is predicted as system 2.
    np.testing.assert_allclose(p_hat[0], p_hat[1])
    assert not np.allclose(p_hat[1], p_hat[2])


def test_real_machines_lie_inside_the_simulator_distribution(config):
    sim = config["simulator"]
    nominal = ModelParams.from_dict(config["model"])
    for entry in config["systems"]:
        machine = PlantParams.from_config(entry).model
        for key in PERTURBED:
            rel = getattr(machine, key) / getattr(nominal, key) - 1
            std = sim["relative_std"][key]
            assert abs(rel) <= 2.5 * std + 1e-12, (entry["id"], key, rel)
        for key in ("tau_c", "f_c"):
            z = (getattr(machine, key) - sim["friction_mean"][key]) / sim["friction_std"][key]
            assert abs(z) <= 2.5, (entry["id"], key, z)


def test_simulator_draws_differ_and_repeat(config):
    sim = config["simulator"]
    nominal = ModelParams.from_dict(config["model"])
    a = draw_machine(sim, nominal, np.random.default_rng(np.random.SeedSequence([1, 0])))
    b = draw_machine(sim, nominal, np.random.default_rng(np.random.SeedSequence([1, 0])))
    c = draw_machine(sim, nominal, np.random.default_rng(np.random.SeedSequence([1, 1])))
    assert a == b and a != c
    assert a.tau_c > 0 or a.f_c > 0  # friction, which P-hat lacks
    shards = [shard_indices(10, 3, k) for k in range(3)]
    assert np.array_equal(np.concatenate(shards), np.arange(10))


def test_network_shapes_and_a_training_step_lowers_the_loss():
    torch.manual_seed(0)
    net = TwoLeggedNet(n=150, burner_hidden=32, burner_features=16, trunk_hidden=32, bottleneck=16)
    burner, task = torch.randn(8, 150), torch.randn(8, 3)
    p, theta = net(burner, task)
    assert p.shape == (8, 4) and theta.shape == (8, 150)
    assert net.burner_leg[-2].out_features == 16 and net.theta_head[0].out_features == 16
    target_p, target_theta, w = torch.randn(8, 4), torch.randn(8, 150), torch.ones(8)
    opt = torch.optim.Adam(net.parameters(), lr=1e-2)
    before = weighted_loss(net, burner, task, target_p, target_theta, w)
    opt.zero_grad()
    before.backward()
    opt.step()
    after = weighted_loss(net, burner, task, target_p, target_theta, w)
    assert after.item() < before.item()


def _toy_data(rng, n):
    task = np.column_stack([rng.uniform(0.07, 0.08, n), rng.integers(40, 53, n),
                            rng.integers(40, 53, n)]).astype(float)
    gain = rng.uniform(0.8, 1.2, n)
    k = np.linspace(0, 1, 150)
    burner = gain[:, None] * np.sin(np.pi * k)[None, :]
    p = np.column_stack([gain * 10, -gain * 5, task[:, 0] * 100, task[:, 1] / 10])
    theta = np.pi + 2 * np.pi * k[None, :] * gain[:, None]
    return {"burner": burner, "task": task, "p": p, "theta": theta, "weight": np.ones(n)}


def test_network_learns_from_the_burner_run_and_round_trips():
    rng = np.random.default_rng(0)
    train, held = _toy_data(rng, 200), _toy_data(rng, 40)
    settings = {"burner_hidden": 32, "burner_features": 16, "trunk_hidden": 32, "bottleneck": 16,
                "epochs": 150, "batch_size": 32, "learning_rate": 3e-3, "seed": 0, "threads": 1}
    net = train_network(train, held, settings, n=150)
    assert net.curves["holdout_loss"][-1] < 0.5 * net.curves["holdout_loss"][0]
    shuffled = rng.permutation(40)
    loss = net.loss(held["burner"], held["task"], held["p"], held["theta"])
    loss_shuffled = net.loss(held["burner"][shuffled], held["task"], held["p"], held["theta"])
    assert loss_shuffled > 2 * loss  # the gain is only visible in the burner run
    again = TrainedNetwork.from_state(net.state())
    np.testing.assert_allclose(again.predict(held["burner"], held["task"])[0],
                               net.predict(held["burner"], held["task"])[0], rtol=1e-6)


def _record(system, task, iterations_to_converge, motion, budget=10):
    x_last = np.zeros(150)
    x_first = np.zeros(150)
    x_first[0] = motion
    return {"system": system, "task": task, "iterations_to_converge": iterations_to_converge,
            "converged": iterations_to_converge is not None, "budget": budget,
            "n_iterations": budget, "x_slider": [list(x_first), list(x_last)]}


def test_table1_formulas_on_hand_made_runs():
    bench = {(1, 1): _record(1, 1, 4, 2.0), (1, 2): _record(1, 2, 6, 2.0),
             (2, 1): _record(2, 1, 5, 1.0), (2, 2): _record(2, 2, None, 3.0)}
    hot = {(1, 1): _record(1, 1, 2, 1.0), (1, 2): _record(1, 2, 3, 1.0),
           (2, 1): _record(2, 1, None, 0.5), (2, 2): _record(2, 2, 5, 3.0)}
    assert iterations(bench[(2, 2)]) == 11  # budget + 1
    t = table1(bench, {"burner": hot}).set_index(["metric", "system"])
    it = t.loc["iterations_saved", "value"]
    assert it["1"] == pytest.approx(100 * (1 - 5 / 10))
    assert it["2"] == pytest.approx(100 * (1 - 16 / 16))
    assert it["average"] == pytest.approx((50 + 0) / 2)
    assert it["pooled"] == pytest.approx(100 * (1 - 21 / 26))
    motion = t.loc["initial_motion", "value"]
    assert motion["1"] == pytest.approx(50.0)
    assert motion["2"] == pytest.approx(100 * (1 - 3.5 / 4.0))
    assert t.loc[("iterations_saved", "2"), "n_not_converged"] == 1
    assert t.loc[("iterations_saved", "1"), "paper"] == 42
    assert np.isnan(t.loc[("iterations_saved", "pooled"), "paper"])


def test_hotstart_jobs_import_neither_torch_nor_sklearn():
    code = ("import sys; sys.path.insert(0, 'workflow/scripts');"
            "import hotstart.study.runfile, hotstart.study.pairs;"
            "bad = [m for m in ('torch', 'sklearn', 'joblib') if m in sys.modules];"
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True)


RULE_DRIVER = """
import json, runpy, sys, types
sys.path.insert(0, 'workflow/scripts')
class Files(types.SimpleNamespace):
    def __getitem__(self, i):
        return list(vars(self).values())[i]
spec = json.loads(sys.argv[1])
snakemake = types.SimpleNamespace(
    **{k: Files(**v) for k, v in spec.items() if k in ('input', 'output', 'params', 'wildcards')},
    log=spec['log'], threads=1)
runpy.run_path(spec['script'], init_globals={'snakemake': snakemake})
bad = [m for m in ('torch', 'sklearn', 'joblib') if m in sys.modules]
assert not bad, f'imported {bad}'
"""


def run_rule_script(script: str, **spec) -> None:
    """Run a rule script as Snakemake would, with a stand-in ``snakemake`` object, and check
    that it imported neither torch nor scikit-learn."""
    import json

    out = subprocess.run([sys.executable, "-c", RULE_DRIVER, json.dumps({"script": script,
                                                                           **spec})],
                         cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]


def test_predict_without_a_network_imports_neither_torch_nor_sklearn(tmp_path, config):
    import pandas as pd

    train = [(2, 1), (3, 2)]
    rows = [{"system": s, "task": t, "converged": True, "p1": 1.0, "p2": 2.0, "p3": 3.0,
             "p4": 4.0} for s, t in train]
    pd.DataFrame(rows).to_csv(tmp_path / "dataset.csv", index=False)
    np.savez(tmp_path / "theta_ref.npz", **{f"sys{s}_task{t:02d}": np.linspace(np.pi, 3 * np.pi,
                                                                               150)
                                            for s, t in train})
    split = {"train": [{"system": s, "task": t} for s, t in train],
             "validation": [{"system": 1, "task": 1}]}
    out = tmp_path / "mean.json"
    run_rule_script(
        "workflow/scripts/predict.py",
        input={"dataset": str(tmp_path / "dataset.csv"),
               "theta_ref": str(tmp_path / "theta_ref.npz")},
        output={"out": str(out)}, log=[str(tmp_path / "predict.log")],
        params={"split": split, "pairs": [[1, 1]], "tasks": config["tasks"],
                "systems": [1, 2, 3]},
        wildcards={"method": "mean"})
    doc = __import__("json").loads(out.read_text())
    assert doc["pairs"][0]["p"] == [1.0, 2.0, 3.0, 4.0]


@pytest.mark.parametrize("method", ["mean", "copy"])
def test_a_training_pair_that_never_converged_is_left_out_and_named(tmp_path, config, method):
    import json

    import pandas as pd

    rows = [{"system": 2, "task": 1, "converged": True, "p1": 1.0, "p2": 2.0, "p3": 3.0,
             "p4": 4.0},
            {"system": 3, "task": 1, "converged": False, "p1": 9.0, "p2": 9.0, "p3": 9.0,
             "p4": 9.0}]
    pd.DataFrame(rows).to_csv(tmp_path / "dataset.csv", index=False)
    np.savez(tmp_path / "theta_ref.npz",
             sys2_task01=np.linspace(np.pi, 3 * np.pi, 150), sys3_task01=np.zeros(150))
    split = {"train": [{"system": 2, "task": 1}, {"system": 3, "task": 1}],
             "validation": [{"system": 3, "task": 2}]}
    out = tmp_path / f"{method}.json"
    run_rule_script(
        "workflow/scripts/predict.py",
        input={"dataset": str(tmp_path / "dataset.csv"),
               "theta_ref": str(tmp_path / "theta_ref.npz")},
        output={"out": str(out)}, log=[str(tmp_path / "predict.log")],
        params={"split": split, "pairs": [[3, 2]], "tasks": config["tasks"],
                "systems": [1, 2, 3]},
        wildcards={"method": method})
    doc = json.loads(out.read_text())
    # system 3's own (unconverged) pair would be the copy donor of a system-3 pair
    assert doc["pairs"][0]["p"] == [1.0, 2.0, 3.0, 4.0]
    assert doc["training_pairs_not_converged"] == [{"system": 3, "task": 1}]


def test_the_network_leaves_out_a_real_pair_that_never_converged(tmp_path, config):
    import pandas as pd

    from hotstart.learning.burner_data import network_datasets

    n, k = 150, 10
    rng = np.random.default_rng(0)
    np.savez(tmp_path / "shard.npz", index=np.arange(k), burner=rng.normal(size=(k, n)),
             task=np.tile([0.07, 48, 48], (k, 1)), p=rng.normal(size=(k, 4)),
             theta_ref=rng.normal(size=(k, n)), params=rng.normal(size=(k, 2)),
             success=np.ones(k, bool), status=np.zeros(k), param_names=np.array(["a", "b"]))
    for system in (2, 3):
        pd.DataFrame({"x_slider": rng.normal(size=n)}).to_csv(tmp_path / f"b{system}.csv",
                                                              index=False)
    rows = [{"system": s, "task": t, "converged": c, "p1": v, "p2": v, "p3": v, "p4": v}
            for s, t, c, v in ((2, 1, True, 1.0), (3, 4, False, 9.0), (3, 5, True, 2.0))]
    pd.DataFrame(rows).to_csv(tmp_path / "dataset.csv", index=False)
    np.savez(tmp_path / "theta_ref.npz", **{f"sys{r['system']}_task{r['task']:02d}":
                                            np.full(n, r["p1"]) for r in rows})
    split = {"train": [{"system": r["system"], "task": r["task"]} for r in rows]}
    real, train, _, counts = network_datasets(
        [str(tmp_path / "shard.npz")], [str(tmp_path / "b2.csv"), str(tmp_path / "b3.csv")],
        [2, 3], split, config["tasks"], str(tmp_path / "dataset.csv"),
        str(tmp_path / "theta_ref.npz"),
        {"holdout_fraction": 0.2, "seed": 1, "real_weight": 10.0})
    assert real["p"][:, 0].tolist() == [1.0, 2.0]
    assert counts["real_train"] == 2
    assert counts["real_not_converged"] == [{"system": 3, "task": 4}]
    assert train["weight"][-2:].tolist() == [10.0, 10.0]


def test_usable_training_pairs_keeps_order_and_refuses_an_empty_set():
    from hotstart.learning.training import usable_training_pairs

    flags = {(2, 1): True, (2, 5): False, (3, 4): True}
    assert usable_training_pairs(flags, [(3, 4), (2, 5), (2, 1)]) == ([(3, 4), (2, 1)], [(2, 5)])
    assert usable_training_pairs(flags, []) == ([], [])
    with pytest.raises(ValueError, match="none of the 1 training pairs"):
        usable_training_pairs(flags, [(2, 5)])
    with pytest.raises(ValueError, match="system 3 task 09: no benchmark run"):
        usable_training_pairs(flags, [(3, 9)])


def test_smoke_config_keeps_the_papers_split_shape():
    train, validation = split_pairs(load_config("smoke.yaml"))
    assert len(train) == 4 and {s for s, _ in train} == {2, 3} and len(validation) == 8




def test_table1_measures_a_cut_short_run_against_its_benchmark():
    from hotstart.study.table1 import motion

    bench = _record(1, 1, 4, 2.0, budget=2)
    short = _record(1, 1, None, 1.0, budget=2)
    short["n_iterations"] = 1
    short["x_slider"] = short["x_slider"][:1]
    bench["x_slider"][-1][0] = 0.5
    assert motion(short, bench) == pytest.approx(0.5)  # against the benchmark's last, not 0
    empty = {**short, "n_iterations": 0, "x_slider": []}
    assert np.isnan(motion(empty, bench))


def test_table1_paper_values_follow_the_system_ids():
    bench = {(3, 1): _record(3, 1, 4, 2.0), (1, 1): _record(1, 1, 4, 2.0)}
    hot = {(3, 1): _record(3, 1, 2, 1.0), (1, 1): _record(1, 1, 2, 1.0)}
    t = table1(bench, {"direct": hot}).set_index(["metric", "system"])
    assert t.loc[("iterations_saved", "3"), "paper"] == 37
    assert t.loc[("iterations_saved", "1"), "paper"] == 25


def test_simulator_fidelity_changes_the_burner_runs_not_the_labels(config):
    from hotstart.control.ocp import ControlStep
    from hotstart.control.tasks import Task
    from hotstart.learning.burner import default_parameters
    from hotstart.learning.simulator import simulate_samples

    label = ControlStep(150, 1e-3, substeps=int(config["simulator"]["ocp_substeps"]))
    default = default_parameters(ControlStep(150, 1e-3), ModelParams.from_dict(config["model"]),
                                 Task.from_dict(config["example_task"]))
    approx = simulate_samples(config, np.arange(2), label, default)
    high = copy.deepcopy(config)
    high["simulator"]["fidelity"] = "plant"
    plant = simulate_samples(high, np.arange(2), label, default)
    assert approx["success"].all() and plant["success"].all()
    assert approx["burner"].shape == (2, 150)
    np.testing.assert_allclose(approx["p"], plant["p"])  # one OCP on the same virtual model
    assert np.abs(approx["burner"] - plant["burner"]).max() > 1e-3  # lag, delay, play act
