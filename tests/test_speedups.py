"""The speed-ups move no benchmark verdict: compiled rollouts, dual warm starts and the step's
built derivatives.

Run on the benchmark runs only (never on hot-started validation runs): every one of the 72 pairs
with the reference settings (IPOPT's own dual initialization, the rollout in CasADi's virtual
machine, the solvers with CasADi's own AD of the step) and with the study's (duals from the
previous iteration, the compiled rollout, the step's built derivatives; model.STEP_DERIVATIVES).
"""

import copy

import numpy as np
import pytest

import hotstart.control.model as model
from hotstart.control.ilc import ILCSettings
from hotstart.control.ocp import ControlStep, CorrectionStep, compile_solver
from hotstart.control.plant import compile_rollout
from hotstart.study.pairs import (
    converged_at,
    make_plant,
    make_steps,
    pair_config,
    plant_structure,
    system_ids,
    task_numbers,
)


@pytest.fixture(scope="module")
def libraries(tmp_path_factory, config):
    root = tmp_path_factory.mktemp("solvers")
    n, dt = int(config["N"]), float(config["dt"])
    libs = {}
    for derivatives in ("built", "ad"):
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(model, "STEP_DERIVATIVES", derivatives)
            for step in (ControlStep, CorrectionStep):
                libs[step.name, derivatives] = str(root / f"{step.name}_{derivatives}.so")
                compile_solver(step, libs[step.name, derivatives], n, dt,
                               int(config["ilc"]["model_substeps"]))
    tps = int(config["simulation"]["ticks_per_sample"])
    for s in system_ids(config):
        structure = plant_structure(pair_config(config, s, 1))
        libs.setdefault(structure.key, str(root / f"rollout_{structure.key}.so"))
        compile_rollout(structure, libs[structure.key], dt / tps, n * tps)
    return libs


def test_speedups_move_no_benchmark_verdict(config, libraries):
    from hotstart.study.pairs import run_pair

    reference = copy.deepcopy(config)
    reference["ilc"]["warm_start"] = "primal"
    assert config["ilc"]["warm_start"] == "primal_dual"
    settings = ILCSettings.from_config(config["ilc"])
    fast = make_steps(pair_config(config, 1, 1), libraries["control_step", "built"],
                      libraries["correction_step", "built"])
    slow = make_steps(pair_config(reference, 1, 1), libraries["control_step", "ad"],
                      libraries["correction_step", "ad"])
    changed, worst = [], {"p": 0.0, "nu": 0.0, "J": 0.0}
    for s in system_ids(config):
        for t in task_numbers(config):
            pc, pc_ref = pair_config(config, s, t), pair_config(reference, s, t)
            new = run_pair(pc, *fast, plant=make_plant(pc, libraries[plant_structure(pc).key]))
            old = run_pair(pc_ref, *slow, plant=make_plant(pc_ref))
            if converged_at(new, settings) != converged_at(old, settings):
                changed.append((s, t, converged_at(old, settings), converged_at(new, settings)))
            for key, get in (("p", lambda r: [it.p for it in r.iterations]),
                             ("nu", lambda r: r.nu())):
                worst[key] = max(worst[key], float(np.abs(np.subtract(get(new), get(old))).max()))
            worst["J"] = max(worst["J"], float(np.max(np.abs(np.subtract(new.J(), old.J()))
                                                      / np.abs(old.J()))))
    report = (f"72 benchmark runs: largest change of p {worst['p']:.2e} N m, of nu "
              f"{worst['nu']:.2e}, of J {worst['J']:.2e} (relative)")
    print(report)
    assert not changed, f"verdicts moved (system, task, before, after): {changed}; {report}"
    assert worst["p"] < 1e-5 and worst["nu"] < 1e-5 and worst["J"] < 1e-6, report


def test_a_drive_step_built_at_O0_solves_to_the_same_bits(config, tmp_path):
    """The drive steps of the delays other than the prior's are built at -O0 (solver_flags):
    their solutions must be those of the -O1 build, bit for bit."""
    from hotstart.control.drive_ocp import DriveControlStep
    from hotstart.control.plant import PlantParams
    from hotstart.control.tasks import Task

    machine = copy.deepcopy(config["systems"][0])
    machine["drive"]["delay_ticks"] = 3  # two inputs per sample: the larger NLP
    params = PlantParams.from_config(machine)
    solutions = {}
    for flags in ("-O1", "-O0"):
        library = str(tmp_path / f"drive{flags}.so")
        compile_solver(DriveControlStep, library, int(config["N"]), float(config["dt"]), 2,
                       flags=flags, delay_ticks=3)
        step = DriveControlStep(int(config["N"]), float(config["dt"]), 2, library=library,
                                delay_ticks=3)
        sols = [step.solve(Task.from_dict(t), params) for t in config["tasks"][::6]]
        assert all(s.info.success for s in sols)
        solutions[flags] = np.concatenate([np.r_[s.p, s.theta_ref] for s in sols])
    assert solutions["-O1"].tobytes() == solutions["-O0"].tobytes()
