"""The credit evidence: drive solvers of other delays, the drive_model, true_model and transfer
starts, the consistency measure, the rule recomputation and the priors' check."""

import copy
import dataclasses
import json

import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, load_config
from hotstart.control.drive_ocp import DriveControlStep
from hotstart.control.ilc import constraint_violation
from hotstart.control.model import ModelParams
from hotstart.control.ocp import compile_solver
from hotstart.control.plant import Plant, PlantParams
from hotstart.control.tasks import Task
from hotstart.learning.simulator import (
    draw_machine,
    draw_task,
    plant_substeps,
    priors,
    virtual_plant,
    with_prior,
)
from hotstart.study.baselines import copy_donor, prior_machine
from hotstart.study.config import ConfigError, validate
from hotstart.study.credit import (
    paired_differences,
    pid_share,
    rank_correlations,
    rule_table,
    spearman,
)
from hotstart.study.predict import predict_drive_model, predict_transfer, predict_true_model

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
TASKS = [{"x_min": 0.0745, "k_left": 48, "k_right": 48},
         {"x_min": 0.07, "k_left": 40, "k_right": 44}]


@pytest.mark.parametrize("prior", ["delay1", "delay3"])
def test_compiled_drive_solvers_of_other_delays_meet_the_task(config, prior, tmp_path):
    """The plan's drive solvers for delays 1 and 3: their label meets the task on a virtual
    machine of that delay at the first iteration (max nu below the tolerance)."""
    sim = with_prior(config["simulator"], f"consistent-{prior}", config["evidence"]["priors"])
    delay = int(priors(sim)["delay_ticks"])
    assert delay in (1, 3)
    n, dt, tps = int(config["N"]), float(config["dt"]), 2
    library = str(tmp_path / f"drive_control_step_d{delay}_rk2.so")
    compile_solver(DriveControlStep, library, n, dt, 2, delay_ticks=delay, ticks_per_sample=tps)
    step = DriveControlStep(n, dt, 2, library=library, delay_ticks=delay, ticks_per_sample=tps)
    nominal = ModelParams.from_dict(config["model"])
    substeps = int(config["simulation"]["substeps_per_tick"])
    for i in range(2):
        rng = np.random.default_rng(np.random.SeedSequence([7, i]))
        model = draw_machine(sim, nominal, rng)
        task = draw_task(sim, rng)
        machine = virtual_plant(sim, model, rng, dt / tps, substeps)
        assert machine.delay_ticks == delay
        sol = step.solve(task, machine, geometry=(nominal.l1, nominal.l2))
        assert sol.info.success
        steps = plant_substeps(machine, substeps)
        plant = Plant(machine, n, dt, tps, steps, "linear", (nominal.l1, nominal.l2))
        exp = plant.run(sol.tau_ff, sol.theta_ref)
        nu = constraint_violation(exp.theta, exp.x_slider, task)
        assert nu.max() < config["ilc"]["nu_tolerance"], (prior, i, nu)
    with pytest.raises(ValueError, match="delay_ticks"):
        step.solve(task, dataclasses.replace(machine, delay_ticks=2))


def test_the_consistent_simulator_has_priors_of_its_own(config):
    sim = copy.deepcopy(config["simulator"])
    sim["fidelity"] = "consistent"
    sim["plant_extras"]["T_lag"] = [9e-3, 1e-4]  # the plant ablation's: not the consistent one's
    assert priors(sim) == sim["consistent"]
    shifted = with_prior(config["simulator"], "consistent-lag5", config["evidence"]["priors"])
    assert shifted["consistent"]["T_lag"] == [5.0e-3, 0.5e-3]
    assert shifted["consistent"]["delay_ticks"] == config["simulator"]["consistent"]["delay_ticks"]
    with pytest.raises(ValueError, match="unknown simulator fidelity"):
        with_prior(config["simulator"], "consistent-nosuch", config["evidence"]["priors"])


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda c: c["simulator"]["plant_extras"].update(T_lag=[-3.5e-3, 0.5e-3]),
         "'simulator/plant_extras/T_lag/0'"),
        (lambda c: c["simulator"]["consistent"].update(T_lag=[3.5e-3, -1e-3]),
         "'simulator/consistent/T_lag/1'"),
        (lambda c: c["simulator"]["consistent"].update(play=[-1e-3, 1e-3]),
         "'simulator/consistent/play/0'"),
        (lambda c: c["simulator"]["consistent"]["friction_mean"].update(tau_c=-0.1),
         "'simulator/consistent/friction_mean/tau_c'"),
        (lambda c: c["evidence"]["priors"]["lag2"].update(T_lag=[1e-4, 1e-4]),
         "'evidence/priors/lag2/T_lag'"),
        (lambda c: c["evidence"]["priors"].update(bad={"delay_ticks": -1}),
         "'evidence/priors/bad/delay_ticks'"),
    ],
)
def test_a_prior_without_physical_sense_is_refused(config_copy, mutate, key):
    mutate(config_copy)
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_real_machines_lie_inside_the_consistent_priors(config):
    """The consistent simulator's lag and play priors hold the real machines within 2.5
    standard deviations, and its delay is theirs: the priors are the fleet's own statistics."""
    prior = config["simulator"]["consistent"]
    for entry in config["systems"]:
        for value, (mean, std) in ((entry["drive"]["T_lag"], prior["T_lag"]),
                                   (entry["play"]["width"], prior["play"])):
            assert abs(value - mean) <= 2.5 * std, (entry["id"], value)
        assert entry["drive"]["delay_ticks"] == prior["delay_ticks"]
        for key in ("tau_c", "f_c"):
            z = (entry["friction"][key] - prior["friction_mean"][key]) / prior["friction_std"][key]
            assert abs(z) <= 2.5, (entry["id"], key, z)


def test_drive_model_and_true_model_documents_name_what_they_used(config, steps):
    n, dt = int(config["N"]), float(config["dt"])
    step = DriveControlStep(n, dt, 2)
    nominal = ModelParams.from_dict(config["model"])
    geometry = (nominal.l1, nominal.l2)
    prior = config["simulator"]["consistent"]
    pairs = [(1, 1), (2, 1), (3, 2)]
    doc = predict_drive_model(step, "drive_model", nominal, prior, pairs, TASKS, geometry)
    assert [(e["system"], e["task"]) for e in doc["pairs"]] == pairs
    assert doc["pairs"][0]["p"] == doc["pairs"][1]["p"]  # one start per task, any machine
    assert doc["pairs"][0]["prior"] == {"T_lag": 3.5e-3, "delay_ticks": 2, "tau_c": 0.25,
                                        "f_c": 5.0}
    machine = prior_machine(nominal, prior)
    assert machine.model.tau_c == 0.25 and machine.model.m1 == nominal.m1
    machines = {int(s["id"]): PlantParams.from_config(s) for s in config["systems"]}
    true = predict_true_model({2: step}, machines, pairs, TASKS, geometry)
    assert [e["machine"]["T_lag"] for e in true["pairs"]] == [4.0e-3, 3.5e-3, 3.0e-3]
    assert true["pairs"][0]["p"] != true["pairs"][1]["p"]  # each machine its own start
    # the true model's start meets the task on its own machine better than P-hat's benchmark
    plant = Plant(machines[1], n, dt, 2, 10, "linear", geometry)
    task = Task.from_dict(TASKS[0])
    nu_true = constraint_violation(*_run(plant, true["pairs"][0], task), task).max()
    bench = steps[0].solve(task, nominal)
    nu_bench = constraint_violation(*_run(plant, {"p": bench.p, "theta_ref": bench.theta_ref},
                                          task), task).max()
    assert nu_true < nu_bench


def _run(plant, entry, task):
    from hotstart.control.tasks import tau_from_p

    exp = plant.run(tau_from_p(np.asarray(entry["p"]), task, plant.n),
                    np.asarray(entry["theta_ref"]))
    return exp.theta, exp.x_slider


def test_transfer_starts_from_its_copy_donors_alpha(config, steps):
    control = steps[0]
    nominal = ModelParams.from_dict(config["model"])
    train = [(2, 1), (3, 2)]
    alpha = {(2, 1): np.full(150, 0.2), (3, 2): np.linspace(-0.3, 0.3, 150)}
    pairs = [(1, 1), (1, 2)]
    doc = predict_transfer(control, nominal, alpha, train, pairs, TASKS)
    for entry, pair in zip(doc["pairs"], pairs, strict=True):
        donor = copy_donor(pair, train, TASKS)
        assert (entry["donor"]["system"], entry["donor"]["task"]) == donor
        assert entry["alpha"] == pytest.approx(alpha[donor].tolist())
        plain = control.solve(Task.from_dict(TASKS[pair[1] - 1]), nominal, alpha[donor])
        assert entry["p"] == pytest.approx(plain.p.tolist())


def test_pid_share_of_a_fixture_run():
    record = {"n_iterations": 1, "tau": [[3.0, 4.0, 0.0]], "tau_ff": [[3.0, 3.0, 1.0]]}
    assert pid_share(record) == pytest.approx((0 + 1 + 1) / (9 + 16 + 0))
    assert np.isnan(pid_share({"n_iterations": 0, "tau": [], "tau_ff": []}))


def test_rank_correlation_and_its_bootstrap():
    x = np.arange(20.0)
    assert spearman(x, x**3) == pytest.approx(1.0)
    assert spearman(x, -x) == pytest.approx(-1.0)
    assert spearman([1, 2, 2, 3], [1, 2, 3, 4]) == pytest.approx(0.9486832980505138)
    rows = pd.DataFrame({"method": ["a"] * 20, "iterations": x, "noise": np.sin(x)})
    out = rank_correlations(rows, "iterations", ["noise"], 200, 1, 0.95)
    again = rank_correlations(rows, "iterations", ["noise"], 200, 1, 0.95)
    pd.testing.assert_frame_equal(out, again)  # seeded
    assert out["ci_low"].iloc[0] <= out["rho"].iloc[0] <= out["ci_high"].iloc[0]


def test_paired_differences_over_units():
    rows = pd.DataFrame([{"split": u, "method": m, "metric": "iterations_saved",
                          "system": "pooled", "value": v}
                         for u, (a, b) in enumerate([(30, 10), (34, 12), (32, 14)])
                         for m, v in (("net", a), ("drive", b))])
    out = paired_differences(rows, "split", [("net", "drive")], 0.95)
    assert out["mean"].iloc[0] == pytest.approx(20.0) and out["n"].iloc[0] == 3
    assert out["ci_low"].iloc[0] < 20 < out["ci_high"].iloc[0]


def test_fleet_and_smoke_configs_validate():
    validate(load_config("smoke.yaml"), SCHEMA)
    validate(load_config("fleet100.yaml"), SCHEMA)


def test_rule_recomputed_from_run_files_by_hand(smoke):
    """Table I's pooled iterations saved at other tolerances, computed here from the run files
    in a few lines, equals rule_table's; at the tolerances chosen some verdict flips."""
    split = json.loads((smoke / "results" / "split.json").read_text())
    pairs = [(d["system"], d["task"]) for d in split["validation"]]

    def runs(kind):
        return {(s, t): json.loads((smoke / "results" / kind / f"sys{s}" / f"task{t:02d}.json")
                                   .read_text()) for s, t in pairs}

    bench, hot = runs("benchmark"), runs("hotstart/burner")

    def by_hand(record, nu_tol, cost_tol):  # the rule, written again
        j_final = record["J"][-1]
        ok = [abs(j - j_final) < cost_tol * abs(j_final) and max(nu) < nu_tol
              for j, nu in zip(record["J"], record["nu"], strict=True)]
        first = None
        for i in range(len(ok), 0, -1):
            if not ok[i - 1]:
                break
            first = i
        return first if first is not None else record["budget"] + 1

    flipped = None
    for nu_tol, cost_tol in ((0.005, 0.05), (0.01, 0.02), (0.01, 0.05), (0.03, 0.10)):
        verdicts = {p: by_hand(r, nu_tol, cost_tol) for p, r in hot.items()}
        stored = {p: r["iterations_to_converge"] or r["budget"] + 1 for p, r in hot.items()}
        if verdicts != stored:
            flipped = (nu_tol, cost_tol)
            break
    assert flipped is not None, "no tolerance of the grid flips a verdict"
    nu_tol, cost_tol = flipped
    expected = 100 * (1 - sum(by_hand(r, nu_tol, cost_tol) for r in hot.values())
                      / sum(by_hand(r, nu_tol, cost_tol) for r in bench.values()))
    table = rule_table(bench, {"burner": hot}, [nu_tol], [cost_tol])
    cell = table[(table.metric == "iterations_saved") & (table.system == "pooled")]
    assert cell["value"].iloc[0] == pytest.approx(expected)


def test_the_transient_tells_a_swinging_run_from_a_settling_one():
    from hotstart.study.credit import transient, transient_summary

    swinging = {"J": [100.0, 90.0, 110.0, 90.0, 110.0, 92.0, 108.0, 94.0, 104.0, 100.0],
                "nu": [[0.3, 0.0, 0.0, 0.0], [0.05, 0.0, 0.0, 0.0], [0.019, 0.01, 0.0, 0.0],
                       *[[0.01] * 4] * 7]}
    settling = {"J": [100.0, 96.0, 98.0, 99.0, 99.5, 100.0, 100.0, 100.0, 100.0, 100.0],
                "nu": [[0.01] * 4] * 10}
    a, b = transient(swinging, 0.02), transient(settling, 0.02)
    assert a["cost_alternates"] is True and b["cost_alternates"] is False
    # |J_(i+1) - J_i| for i = 2..5: 20, 20, 20, 18; over J_final 100.
    assert a["cost_swing"] == pytest.approx(0.195)
    assert b["cost_swing"] == pytest.approx((2 + 1 + 0.5 + 0.5) / 4 / 100)
    assert (a["max_nu_1"], a["meets_nu_1"], a["meets_nu_3"]) == (0.3, False, True)
    short = transient({"J": [1.0, 2.0, 3.0], "nu": [[0.0]] * 3}, 0.02)
    assert np.isnan(short["cost_alternates"]) and np.isnan(short["max_nu_4"])
    rows = pd.DataFrame([{"method": "m", "iterations": 6, **a}, {"method": "m", "iterations": 1,
                                                                  **b}])
    s = transient_summary(rows).iloc[0]
    assert (s["runs"], s["iterations"], s["cost_alternates"], s["cost_alternates_of"]) == (
        2, 3.5, 1, 2)
    assert s["share_meets_nu_2"] == 0.5 and s["median_max_nu_1"] == pytest.approx(0.155)
