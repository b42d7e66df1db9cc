"""The evidence: the copy baseline's donors, the precision segment, intervals over splits."""

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from hotstart.study.baselines import copy_donor, segment_start
from hotstart.study.evidence import summarize, t_interval
from hotstart.study.table1 import table1

TASKS = [{"x_min": 0.070, "k_left": 40, "k_right": 40},   # 1
         {"x_min": 0.070, "k_left": 48, "k_right": 48},   # 2
         {"x_min": 0.080, "k_left": 40, "k_right": 40},   # 3
         {"x_min": 0.080, "k_left": 48, "k_right": 40}]   # 4


def test_copy_takes_the_same_task_on_a_training_machine():
    train = [(3, 2), (2, 1), (3, 1)]
    assert copy_donor((1, 1), train, TASKS) == (2, 1)  # same task; tie: lowest system id
    assert copy_donor((3, 4), [(2, 4), (3, 3)], TASKS) == (2, 4)  # same task beats own machine


def test_copy_takes_the_nearest_task_when_the_task_was_not_trained():
    # Task 4 (0.080, 48, 40) is nearest to task 3 (one k step) among tasks 1-3 once scaled.
    assert copy_donor((1, 4), [(2, 1), (2, 3), (3, 2)], TASKS) == (2, 3)
    # Equally near on two machines: the pair's own machine first.
    assert copy_donor((3, 4), [(2, 3), (3, 3)], TASKS) == (3, 3)
    with pytest.raises(ValueError, match="training pair"):
        copy_donor((1, 1), [], TASKS)


def test_segment_moves_from_the_converged_solution_to_the_benchmark():
    first = (np.array([1.0, 2.0]), np.array([0.0, 0.0, 0.0]))
    last = (np.array([3.0, 4.0]), np.array([1.0, 1.0, 1.0]))
    p, theta = segment_start(first, last, 0.25)
    np.testing.assert_allclose(p, [2.5, 3.5])
    np.testing.assert_allclose(theta, [0.75, 0.75, 0.75])
    np.testing.assert_array_equal(segment_start(first, last, 0.0)[0], last[0])


def test_t_interval_on_hand_made_values():
    mean, sd, lo, hi = t_interval([10.0, 20.0, 30.0])
    assert mean == 20.0 and sd == pytest.approx(10.0)
    half = stats.t.ppf(0.975, 2) * 10.0 / np.sqrt(3)
    assert (lo, hi) == pytest.approx((20.0 - half, 20.0 + half))
    assert np.isnan(t_interval([5.0])[2]) and t_interval([5.0])[0] == 5.0
    assert t_interval([1.0, np.nan, 3.0])[0] == 2.0


def _record(system, task, it, d, budget=10):
    xs = [[0.0] * 3 for _ in range(budget)]
    xs[0] = [d, 0.0, 0.0]
    return {"system": system, "task": task, "iterations_to_converge": it,
            "converged": it is not None, "budget": budget, "n_iterations": budget,
            "x_slider": xs}


def test_summary_over_splits_counts_a_non_converged_run_as_budget_plus_one():
    bench = {(1, 1): _record(1, 1, 4, 2.0), (1, 2): _record(1, 2, 6, 2.0)}
    split_a = {(1, 1): _record(1, 1, 2, 1.0), (1, 2): _record(1, 2, None, 1.0)}  # 11
    split_b = {(1, 1): _record(1, 1, 1, 1.0), (1, 2): _record(1, 2, 4, 2.0)}
    rows = []
    for seed, hot in ((1, split_a), (2, split_b)):
        t = table1(bench, {"direct": hot})
        t.insert(0, "split_seed", seed)
        t.insert(3, "fidelity", "")
        rows.append(t)
    summary = summarize(pd.concat(rows)).set_index(["metric", "system"])
    saved_a, saved_b = 100 * (1 - 13 / 10), 100 * (1 - 5 / 10)  # -30% and +50%
    cell = summary.loc[("iterations_saved", "1")]
    assert cell["mean"] == pytest.approx((saved_a + saved_b) / 2)
    assert cell["std"] == pytest.approx(np.std([saved_a, saved_b], ddof=1))
    assert cell["n_splits"] == 2 and cell["n_not_converged"] == 1
    assert cell["paper"] == 25
    half = stats.t.ppf(0.975, 1) * cell["std"] / np.sqrt(2)
    assert cell["ci_low"] == pytest.approx(cell["mean"] - half)


def test_the_summary_prints_the_level_and_the_unit_it_was_computed_at():
    from hotstart.study.evidence import level_label, summary_markdown

    rows = pd.DataFrame([{"split_seed": k, "method": "direct", "fidelity": "", "metric": m,
                          "system": "1", "value": v, "paper": np.nan, "n_pairs": 4,
                          "n_not_converged": 0}
                         for k, v in enumerate([10.0, 20.0, 35.0])
                         for m in ("iterations_saved", "initial_motion")])
    wide, narrow = summarize(rows, 0.95), summarize(rows, 0.8)
    assert (narrow["ci_high"] - narrow["ci_low"] < wide["ci_high"] - wide["ci_low"]).all()
    assert set(narrow["interval"]) == {"t, 80%"} and level_label(0.975) == "97.5%"
    md = summary_markdown(narrow, ["1"], "fleet", 0.8)
    assert "| Sys. 1 | fleets |" in md and "mean over fleets [Student-t 80% interval" in md
    assert "95%" not in md and "split" not in md
    assert "Student-t 95% interval" in summary_markdown(wide, ["1"])
