"""Repeated burner runs and each fleet's own trial noise: the average and its error by hand, the
noise seeds, the fits' table, and what the workflow plans for them."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from conftest import copy_workflow, load_config, snakemake
from hotstart.learning.repeats import averaged, repeat_seed
from hotstart.study.noise import varies, with_fleet_noise
from hotstart.study.repeats import fit_markdown, fit_rows, fit_summary


def test_the_average_of_repeated_runs_and_its_error_by_hand():
    runs = np.array([[1.0, 2.0], [3.0, 4.0]])
    mean, noise, spread = averaged(runs, rounding_std=0.0)
    assert mean.tolist() == [2.0, 3.0]
    # spread: deviations +-1 at each of 2 samples, 1 degree of freedom each: sqrt(4 / 2)
    assert spread == pytest.approx(np.sqrt(2.0))
    assert noise == pytest.approx(1.0)  # sqrt(2 / 2): the mean of 2 runs
    _, noise, _ = averaged(runs, rounding_std=1.0)
    assert noise == pytest.approx(np.sqrt(2.0))  # the rounding does not average out
    four = np.array([[0.0], [2.0], [0.0], [2.0]])
    _, noise, spread = averaged(four, rounding_std=0.0)
    assert spread == pytest.approx(np.sqrt(4 / 3)) and noise == pytest.approx(np.sqrt(1 / 3))


def test_one_run_keeps_the_assumed_rounding_and_bad_runs_are_refused():
    mean, noise, spread = averaged(np.array([5.0, 6.0]), rounding_std=0.25)
    assert mean.tolist() == [5.0, 6.0] and noise == 0.25 and spread == 0.0
    with pytest.raises(ValueError, match="NaN"):
        averaged(np.array([[1.0, np.nan], [1.0, 2.0]]), 0.1)
    assert repeat_seed(2022, 3, 0) == [2022, 3, 0, 0]  # repeat 0 is the burner run's trial
    assert repeat_seed(2022, 3, 2) == [2022, 3, 0, 2]


def test_each_varying_fleet_meets_its_own_noise_and_a_steady_one_is_left_alone():
    config = load_config()
    assert not varies(config)
    assert with_fleet_noise(config, 101) is config
    noisy = {**config, "fleet": {**config["fleet"],
                                 "variation": {**config["fleet"]["variation"], "load_std": 0.1}}}
    assert varies(noisy)
    assert [with_fleet_noise(noisy, f)["seed"] for f in (101, 102)] == [101, 102]
    # a trial's stream has five words; the fleet's machine draws [fleet, id, part, key] four,
    # which SeedSequence pads with zeros: a first trial's first kind is not machine 1's draws
    draw = [np.random.default_rng(np.random.SeedSequence(e)).random() for e in
            ([101, 1, 5, 0, 0], [101, 1, 5, 0], [101, 1, 5])]
    assert draw[0] != draw[1] and draw[1] == draw[2]


def test_the_fits_table_by_hand():
    truth = {"k_t": 1.0, "T_lag": 0.003, "delay_ticks": 2}

    def fit(k_t, t_lag, delay, **extra):
        return {"system": 1, "parameters": {"k_t": k_t, "T_lag": t_lag},
                "prior_mean": {"k_t": 1.0, "T_lag": 0.003},
                "prior_std": {"k_t": 0.1, "T_lag": 0.001},
                "posterior_std": {"k_t": 0.05, "T_lag": 0.0005}, "delay_ticks": delay,
                "success": True, **extra}

    fits = [fit(1.1, 0.003, 2), fit(1.0, 0.002, 1, repeats=2, noise_std=3e-6, spread_std=4e-6)]
    rows = fit_rows(fits, [truth, truth], ["s", "s"], ["identified", "identified_k2"],
                    ["m1", "m1"], rounding_std=1e-6)
    # errors in prior standard deviations: (1.1 - 1) / 0.1 = 1 and 0 -> rms sqrt(1/2)
    assert rows["fit_rms"].tolist() == pytest.approx([np.sqrt(0.5), np.sqrt(0.5)])
    assert rows["noise_std"].tolist() == pytest.approx([1e-6, 3e-6])
    assert rows["repeats"].tolist() == [1, 2] and rows["delay_found"].tolist() == [True, False]
    summary = fit_summary(rows)
    assert summary["fit"].tolist() == ["identified", "identified_k2"]
    md = fit_markdown(summary)
    assert "| s | `identified_k2` | 1 | 2 | 3.00 | 4.00 | 0.707 | 0% | 0 |" in md


def pair_seeds(plan: str) -> dict[str, int]:
    """The trial-noise seed in each planned benchmark run's pair JSON, by its output."""
    out = {}
    for block in plan.split("\nrule ")[1:]:
        m = re.search(r"output: (\S+/benchmark/sys1/task01\.json)", block)
        s = re.search(r"--pair '?(\{.*?\})'? ", block)
        if m and s:
            out[m[1]] = json.loads(s[1])["seed"]
    return out


def test_the_plan_gives_varying_fleets_their_noise_and_k_runs_to_a_fit(tmp_path):
    root = copy_workflow(tmp_path)
    level = "results/evidence/difficulty/rig_variation"
    out = snakemake(root, "-n", "-p", "evidence_repeats", f"{level}/fleets/fleet101/benchmark"
                    "/sys1/task01.json", "results/evidence/difficulty/all_x1.3/fleets/fleet101/"
                    "benchmark/sys1/task01.json", "--configfile", "config/smoke.yaml")
    plan = out.stdout
    seeds = pair_seeds(plan)
    config = load_config("smoke.yaml")
    assert seeds[f"{level}/fleets/fleet101/benchmark/sys1/task01.json"] == 101
    # the study's machines at the setting and a fleet without variation: the config's seed
    assert seeds[f"{level}/benchmark/sys1/task01.json"] == config["seed"]
    assert seeds["results/evidence/difficulty/all_x1.3/fleets/fleet101/benchmark/sys1/"
                  "task01.json"] == config["seed"]
    for where in (level, f"{level}/fleets/fleet101"):
        assert f"output: {where}/burner_repeats/sys2_r1.csv" in plan
        assert f"output: {where}/hotstart/identified_k2/sys1/task01.json" in plan
        block = plan.split(f"output: {where}/identified_k2/sys2.json")[0].rsplit("rule ", 1)[1]
        assert f"{where}/burner/sys2.csv" in block
        assert f"{where}/burner_repeats/sys2_r1.csv" in block
    assert "_r2.csv" not in plan  # the smoke config's k = 2: one repeat
