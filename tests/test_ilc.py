"""The ILC loop, its cost (Eq. 7-8), the convergence rule and the run records."""

import copy
import json

import jsonschema
import numpy as np
import pytest

from conftest import ROOT
from hotstart.control.ilc import ILCSettings, constraint_violation, cost, iterations_to_converge
from hotstart.control.tasks import Task
from hotstart.study.dataset import build_dataset
from hotstart.study.pairs import example_task_number, make_steps, pair_config, pair_record, run_pair
from hotstart.study.runfile import dumps

RUN_SCHEMA = json.loads((ROOT / "workflow" / "schemas" / "run.schema.json").read_text())
OK = np.zeros(4)


def test_constraint_violation_eq8():
    task = Task(0.0745, 48, 48)
    theta = np.full(150, 3 * np.pi)
    theta[-1] += 0.01
    theta[-2] -= 0.02
    x = np.full(150, 0.09)
    x[47] = 0.0735  # 1 mm below x_min at sample k_left
    nu = constraint_violation(theta, x, task)
    np.testing.assert_allclose(nu, [0.01, 0.02, 10 * np.pi * 1e-3, 0.0], atol=1e-12)
    e, j = cost(np.ones(150), nu, 1e3)
    assert e == 150.0 and j == pytest.approx(150.0 + 1e3 * nu.sum())


@pytest.mark.parametrize(
    ("J", "nu", "expected"),
    [
        ([10.0, 5.0, 5.1, 5.0], [OK] * 4, 2),
        ([5.0, 5.0, 8.0, 5.0], [OK] * 4, 4),  # a late excursion resets the count
        ([5.0, 5.0, 5.0], [OK, OK, np.array([0, 0, 0.03, 0])], None),  # violated at the end
        ([5.0, 5.0, 5.0], [np.full(4, 0.02), OK, OK], 2),  # the tolerance is strict
        ([5.0, 5.2, 5.0], [OK] * 3, 1),  # 4% off the final value is within 5%
        ([5.0, 5.25, 5.0], [OK] * 3, 3),  # exactly 5% off is not "less than 5%"
        ([5.0, 5.3, 5.0], [OK] * 3, 3),
        ([], [], None),
    ],
)
def test_convergence_rule(J, nu, expected):
    assert iterations_to_converge(J, nu, 0.05, 0.02) == expected


@pytest.fixture(scope="module")
def example_benchmark(config, steps):
    pc = pair_config(config, 1, example_task_number(config))
    return pc, run_pair(pc, *steps)


def test_benchmark_ilc_learns_away_the_mismatch(example_benchmark):
    pc, run = example_benchmark
    settings = ILCSettings.from_config(pc["ilc"])
    assert len(run.iterations) == settings.iterations and not run.failed
    first, last = run.iterations[0], run.iterations[-1]
    assert first.nu.max() > 5 * settings.nu_tolerance  # the benchmark violates visibly
    assert last.nu.max() < settings.nu_tolerance
    conv = iterations_to_converge(run.J(), run.nu())
    assert conv is not None and 2 <= conv <= settings.iterations
    assert np.all(first.alpha == 0) and np.abs(last.alpha).max() > 0.1
    assert all(s["success"] for s in run.solves)


def test_hot_start_with_converged_parameters(example_benchmark, steps):
    pc, run = example_benchmark
    last = run.iterations[-1]
    hot = run_pair(pc, *steps, init=(last.p, last.theta_ref))
    assert hot.iterations[0].nu.max() < 0.5 * run.iterations[0].nu.max()
    conv = iterations_to_converge(hot.J(), hot.nu())
    assert conv is not None and conv <= 2


def test_run_record_matches_schema_and_is_deterministic(example_benchmark, steps):
    pc, run = example_benchmark
    rec = pair_record(pc, run)
    jsonschema.validate(rec, RUN_SCHEMA)
    assert rec["n_iterations"] == 10 and len(rec["x_slider"][0]) == 150
    again = pair_record(pc, run_pair(pc, *steps))
    assert dumps(rec) == dumps(again)


def test_a_noisy_machine_runs_from_its_pair_seeded_stream(config, steps, example_benchmark):
    pc, quiet = example_benchmark
    noisy = copy.deepcopy(pc)
    noisy["machine"]["encoder"]["noise_std"] = 1e-4
    first, again = (pair_record(noisy, run_pair(noisy, *steps)) for _ in range(2))
    assert dumps(first) == dumps(again)  # the stream is seeded from the pair
    assert first["theta"][0] != pair_record(pc, quiet)["theta"][0]


def test_failed_solve_is_recorded_and_counted(config):
    bad = copy.deepcopy(config)
    bad["ilc"]["ipopt_max_iter"] = 1
    pc = pair_config(bad, 2, 1)
    run = run_pair(pc, *make_steps(pc))
    assert run.failed and not run.iterations
    rec = pair_record(pc, run)
    jsonschema.validate(rec, RUN_SCHEMA)
    assert rec["converged"] is False and rec["iterations_to_converge"] is None
    (solve,) = rec["solves"]
    assert solve == {"iteration": 1, "step": "control", "status": "Maximum_Iterations_Exceeded",
                     "success": False, "iterations": 1, "attempts": 2}
    table, refs = build_dataset([rec])
    row = table.iloc[0]
    assert row["failed"] and not row["converged"] and table["iterations_to_converge"].isna().all()
    assert refs == {}


def test_burner_run_is_the_benchmark_first_iteration_of_the_reference_task(
        config, steps, example_benchmark):
    from hotstart.control.model import ModelParams
    from hotstart.learning.burner import burner_run, default_parameters
    from hotstart.study.pairs import make_plant

    pc, run = example_benchmark
    task = Task.from_dict(config["example_task"])
    p, theta_ref = default_parameters(steps[0], ModelParams.from_dict(config["model"]), task)
    runs = {s: burner_run(make_plant(pair_config(config, s, 1)), p, theta_ref, task)
            for s in (1, 2, 3)}
    np.testing.assert_allclose(runs[1], run.iterations[0].experiment.x_slider, atol=1e-12)
    assert runs[1].shape == (150,)
    # Similar but not identical machines: the burner runs differ by a fraction of a millimetre
    # to a few millimetres.
    for a, b in ((1, 2), (1, 3), (2, 3)):
        gap = np.abs(runs[a] - runs[b]).max()
        assert 1e-4 < gap < 2e-2
