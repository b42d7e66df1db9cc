"""The finding in one table: each start's saving under each condition, over fleets and on the
study's machines, with its paired differences, worked out by hand; the plan runs every start at
every condition's roots."""

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from conftest import copy_workflow, load_config, snakemake
from hotstart.study.conditions import condition_summary, conditions_figure, conditions_markdown


def rows_of(scope: str, method: str, study: int, iterations, benchmark, converged=None):
    n = len(iterations)
    return pd.DataFrame({
        "scope": scope, "method": method, "system": 1, "task": range(1, n + 1),
        "iterations": iterations, "benchmark_iterations": benchmark,
        "converged": converged if converged is not None else [True] * n,
        "failed": False, "study": study})


@pytest.fixture()
def rows() -> pd.DataFrame:
    return pd.concat([
        rows_of("c: machines", "a", 0, [1, 2], [4, 4]),        # 1 - 3/8: 62.5%
        rows_of("c: machines", "b", 0, [2, 2], [4, 4]),        # 50%
        rows_of("c: fleets", "a", 0, [1, 1], [2, 2]),          # 50%
        rows_of("c: fleets", "a", 1, [1, 2], [4, 4]),          # 62.5%
        rows_of("c: fleets", "b", 0, [2, 2], [2, 2]),          # 0%
        rows_of("c: fleets", "b", 1, [2, 11], [4, 4], [True, False]),  # -62.5%
    ], ignore_index=True)


def test_the_summary_pairs_the_fleets_and_pools_the_machines(rows):
    s = condition_summary(rows, ["c"], ["b"], level=0.95).set_index("method")
    a, b = s.loc["a"], s.loc["b"]
    assert a["machines_saved"] == pytest.approx(62.5) and b["machines_saved"] == pytest.approx(50)
    assert a["fleets"] == 2 and a["fleets_pairs"] == 4
    assert a["fleets_mean"] == pytest.approx(56.25)
    half = stats.t.ppf(0.975, 1) * 6.25  # two values 12.5 apart: sd / sqrt(2) = 6.25
    assert (a["fleets_low"], a["fleets_high"]) == pytest.approx((56.25 - half, 56.25 + half))
    assert a["fleets_pooled"] == pytest.approx(100 * (1 - 5 / 12))
    assert b["fleets_not_converged"] == 1 and a["fleets_not_converged"] == 0
    # paired fleet by fleet: 50 - 0 and 62.5 - (-62.5)
    assert a["minus_b_mean"] == pytest.approx(87.5)
    assert (a["minus_b_low"], a["minus_b_high"]) == pytest.approx(
        (87.5 - stats.t.ppf(0.975, 1) * 37.5, 87.5 + stats.t.ppf(0.975, 1) * 37.5))
    assert a["minus_b_machines"] == pytest.approx(12.5)
    assert b["minus_b_mean"] == 0 and b["minus_b_machines"] == 0


def test_a_condition_without_fleets_has_the_machines_alone(rows):
    mine = rows[rows["scope"] == "c: machines"]
    s = condition_summary(mine, ["c"], ["b"]).set_index("method")
    assert s.loc["a", "fleets"] == 0 and math.isnan(s.loc["a", "fleets_mean"])
    assert s.loc["a", "minus_b_machines"] == pytest.approx(12.5)
    md = conditions_markdown(s.reset_index(), ["c"], ["b"], {"c": "C"})
    assert "| a | (62) |" in md and "| a | (+12) |" in md and "| start | C |" in md
    assert "| a | (0 of 2) |" in md  # never converged: the machines' alone


def test_the_markdown_and_the_figure(rows):
    s = condition_summary(rows, ["c"], ["b"])
    md = conditions_markdown(s, ["c"], ["b"], {})
    hi = 56.25 + stats.t.ppf(0.975, 1) * 6.25
    assert f"| a | 56 [{56.25 - stats.t.ppf(0.975, 1) * 6.25:.0f}, {hi:.0f}] (62) |" in md
    assert "| b | 1 of 4 (0 of 2) |" in md  # never converged: fleets' (machines')
    fig = conditions_figure(s, ["c"], {})
    assert len(fig.axes) == 1 and np.isfinite(fig.axes[0].get_ylim()).all()


def test_the_plan_runs_every_start_at_every_condition(tmp_path):
    root = copy_workflow(tmp_path)
    out = snakemake(root, "-n", "evidence_conditions", "--configfile", "config/smoke.yaml")
    block = out.stdout.split("rule conditions_table:")[1].split("output:")[0]
    spec = load_config("smoke.yaml")["evidence"]
    fleets = [f"results/evidence/fleets/fleet{s}" for s in spec["fleets"]["seeds"]]
    calibrated = "results/evidence/difficulty/all_x1.3"
    roots = ["results", *fleets, calibrated,
             *[f"{calibrated}/fleets/fleet{s}" for s in spec["calibration"]["fleet_seeds"]],
             "results/evidence/difficulty/stribeck_2"]
    for where in roots:
        for method in spec["reading"]["conditions"]["methods"]:
            assert f"{where}/hotstart/{method}/" in block, (where, method)
    assert "results/evidence/difficulty/stribeck_2/fleets" not in block  # no fleets there
    assert "results/evidence/calibration.csv" in block  # the checks of the written picks
    assert "results/evidence/unmodelled_levels.csv" in block
