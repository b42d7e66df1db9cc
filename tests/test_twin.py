"""The twin start: the machine's digital twin, the starts read from a run's last iteration, the
outcome table, and the twin's rules on the smoke study."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from conftest import snakemake
from hotstart.control.model import ModelParams
from hotstart.control.plant import Plant, PlantParams
from hotstart.control.tasks import Task, tau_from_p
from hotstart.learning.identify import CANDIDATES, truth
from hotstart.learning.simulator import with_prior
from hotstart.study.outcome import outcome_markdown, outcome_rows, outcome_summary
from hotstart.study.pairs import pair_config
from hotstart.study.twin import predict_last_iteration, twin_plant


def consistent(config: dict) -> dict:
    return with_prior(config["simulator"], "consistent", config["evidence"]["priors"])


def fit_of(machine: PlantParams, system: int) -> dict:
    """A fit document that reads ``machine`` exactly (its true values of every fitted name)."""
    values = truth(machine, CANDIDATES)
    return {"system": system, "delay_ticks": values.pop("delay_ticks"), "parameters": values}


def test_the_twin_of_an_exact_fit_is_the_machine_without_encoder_or_variation(config):
    """System 1 read exactly: its twin runs a trial as the machine itself does with a perfect
    encoder (cpr 0); the twin never rounds the angle or varies, though the machine does."""
    pc = pair_config(config, 1, 1)
    machine = PlantParams.from_config(pc["machine"])
    twin = twin_plant(pc, fit_of(machine, 1), consistent(config))
    assert twin.params.cpr == 0 and not twin.params.varies
    nominal = ModelParams.from_dict(config["model"])
    exact = Plant(dataclasses.replace(machine, cpr=0), int(config["N"]), float(config["dt"]), 2,
                  10, "linear", (nominal.l1, nominal.l2))
    task = Task.from_dict(pc["task"])
    tau = tau_from_p(np.array([0.4, -0.2, 0.3, 0.1]), task, int(config["N"]))
    theta_ref = np.linspace(0.0, 2 * np.pi, int(config["N"]))
    a, b = twin.run(tau, theta_ref), exact.run(tau, theta_ref)
    np.testing.assert_allclose(a.x_slider, b.x_slider, rtol=0, atol=1e-12)
    rounded = Plant(machine, int(config["N"]), float(config["dt"]), 2, 10, "linear",
                    (nominal.l1, nominal.l2)).run(tau, theta_ref)
    assert np.max(np.abs(rounded.theta - a.theta)) > 0  # the machine's encoder rounds


def test_a_twin_without_the_rollout_of_its_structure_is_refused(config):
    pc = pair_config(config, 1, 1)
    fit = fit_of(PlantParams.from_config(pc["machine"]), 1)
    with pytest.raises(ValueError, match="d2_k10_play_lag"):
        twin_plant(pc, fit, consistent(config), ["results/solvers/rollout_d3_k10_play_lag.so"])


def run(system: int, task: int, n: int = 2, method: str = "twin") -> dict:
    """A run record by hand: iteration i has p = [i, ...], theta_ref = i, alpha = -i."""
    return {"system": system, "task": task, "method": method, "n_iterations": n, "budget": n,
            "p": [[float(i)] * 4 for i in range(1, n + 1)],
            "theta_ref": [[float(i)] * 3 for i in range(1, n + 1)],
            "alpha": [[-float(i)] * 3 for i in range(1, n + 1)],
            "converged": n > 0, "failed": n == 0, "J": [10.0 * i for i in range(1, n + 1)]}


def test_the_last_iteration_starts_carry_alpha_where_they_say():
    runs = [run(1, 3), run(2, 5, n=3)]
    twin = predict_last_iteration("twin", runs, [(1, 3), (2, 5)])
    assert [e["p"] for e in twin["pairs"]] == [[2.0] * 4, [3.0] * 4]
    assert twin["pairs"][1]["theta_ref"] == [3.0] * 3 and twin["pairs"][1]["alpha"] == [-3.0] * 3
    assert twin["pairs"][0]["source"] == {"method": "twin", "n_iterations": 2, "converged": True,
                                          "failed": False, "J": 20.0}
    bare = predict_last_iteration("twin_no_alpha", runs, [(1, 3), (2, 5)])
    assert "alpha" not in bare["pairs"][0] and bare["pairs"][0]["p"] == [2.0] * 4
    assert "alpha" in predict_last_iteration("oracle_alpha", runs, [(1, 3), (2, 5)])["pairs"][0]


@pytest.mark.parametrize(("method", "runs", "pairs", "message"), [
    ("twin", [run(1, 3), run(2, 5)], [(2, 5), (1, 3)], "not the pairs"),
    ("twin", [run(1, 3, n=0)], [(1, 3)], "system 1 task 03"),
    ("oracle", [run(1, 3)], [(1, 3)], "not a last-iteration start"),
])
def test_a_start_without_its_runs_is_refused(method, runs, pairs, message):
    with pytest.raises(ValueError, match=message):
        predict_last_iteration(method, runs, pairs)


def record(its: int, j: list[float], nu_last: float, budget: int = 4) -> dict:
    return {"iterations_to_converge": its, "converged": its is not None, "failed": False,
            "budget": budget, "n_iterations": len(j), "J": j, "nu": [[0.0], [nu_last]]}


def test_outcome_table_by_hand():
    """Two pairs: the benchmark converges at 3 and 5 (8 trials); the start at 1 and 1 (2): 75%
    saved, both at the first trial; its last J is 2% above and 1% below the benchmark's."""
    bench = {(1, 1): record(3, [120, 110, 100, 100], 0.01),
             (1, 2): record(5, [300, 250, 210, 200], 0.0)}
    hot = {"twin": {(1, 1): record(1, [101, 101, 102, 102], 0.005),
                    (1, 2): record(1, [199, 198, 198, 198], 0.03)}}
    rows = outcome_rows("s", bench, hot).assign(study=0)
    assert rows["last_J_change"].tolist() == pytest.approx([2.0, -1.0])
    assert rows["first_J_change"].tolist() == pytest.approx([1.0, -0.5])
    r = outcome_summary(rows).iloc[0]
    assert r["iterations_saved"] == pytest.approx(75.0) and r["first_trial"] == 2
    assert r["last_J_change_median"] == pytest.approx(0.5)
    assert (r["last_nu_max"], r["benchmark_last_nu_max"]) == (0.03, 0.01)
    md = outcome_markdown(outcome_summary(rows), {"s": "Scope"})
    assert ("| twin | 2 | 75.0% |  | 2 | 0 | +0.25% | +0.50% [-1.00%, +2.00%] | 0.0300 (0.0100) |"
            in md)  # one study: no mean over studies
    # as two studies of one pair each: 2 of 3 trials saved (67%) and 4 of 5 (80%)
    two = outcome_summary(rows.assign(study=[0, 1])).iloc[0]
    assert two["studies"] == 2 and two["saved_mean"] == pytest.approx((200 / 3 + 80) / 2)
    assert two["saved_low"] < two["saved_mean"] < two["saved_high"]
    assert two["iterations_saved"] == pytest.approx(75.0)  # pooled as before


def test_the_twin_start_of_the_smoke_study_goes_on_from_the_twins_alpha(smoke):
    """Rules twin_ilc, predict and hotstart_ilc: the twin's run is the benchmark ILC on the
    fitted machine; the machine's run starts from its last iteration, alpha included."""
    snakemake(smoke, "results/hotstart/twin/sys1/task01.json",
              "results/hotstart/twin_no_alpha/sys1/task01.json", "--cores", "2",
              "--configfile", "config/smoke.yaml")
    results = smoke / "results"
    twin = json.loads((results / "twin" / "sys1" / "task01.json").read_text())
    assert twin["method"] == "twin" and twin["n_iterations"] == twin["budget"]
    assert twin["alpha"][0] == [0.0] * len(twin["alpha"][0])  # the benchmark: alpha from zero
    hot = json.loads((results / "hotstart" / "twin" / "sys1" / "task01.json").read_text())
    assert hot["p"][0] == twin["p"][-1] and hot["theta_ref"][0] == twin["theta_ref"][-1]
    assert hot["alpha"][0] == twin["alpha"][-1]  # the first trial planned with the twin's alpha
    bare = json.loads((results / "hotstart" / "twin_no_alpha" / "sys1" / "task01.json")
                      .read_text())
    assert bare["p"][0] == twin["p"][-1] and not any(bare["alpha"][0])
    assert bare["x_slider"][0] == hot["x_slider"][0]  # the same first trial
    assert bare["alpha"][1] != hot["alpha"][1]  # ... and then different corrections
