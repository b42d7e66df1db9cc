"""The control step with the drive's delay and lag (drive_ocp): "consistent" simulator labels."""

import copy
import dataclasses

import casadi as ca
import numpy as np
import pytest

from hotstart.control.drive_ocp import DriveControlStep, drive_inputs, simulate
from hotstart.control.ilc import constraint_violation
from hotstart.control.model import ModelParams, x_slider_np
from hotstart.control.ocp import ControlStep
from hotstart.control.plant import Plant, PlantParams
from hotstart.control.tasks import Task
from hotstart.learning.simulator import draw_machine, draw_task, virtual_plant

N, DT, TPS = 150, 1e-3, 2


@pytest.fixture(scope="module")
def sim(config) -> dict:
    out = copy.deepcopy(config["simulator"])
    out["fidelity"] = "plant"
    return out


@pytest.fixture(scope="module")
def nominal(config) -> ModelParams:
    return ModelParams.from_dict(config["model"])


@pytest.fixture(scope="module")
def drive_step() -> DriveControlStep:
    return DriveControlStep(N, DT, substeps=2)


@pytest.fixture(scope="module")
def label_step(config) -> ControlStep:
    return ControlStep(N, DT, substeps=int(config["simulator"]["ocp_substeps"]))


def virtual_machines(sim: dict, nominal: ModelParams, count: int, tick: float, substeps: int):
    """(task, machine) of samples 0..count-1, drawn as simulator.simulate_samples draws them."""
    out = []
    for i in range(count):
        rng = np.random.default_rng(np.random.SeedSequence([int(sim["seed"]), i]))
        model = draw_machine(sim, nominal, rng)
        task = draw_task(sim, rng)
        out.append((task, virtual_plant(sim, model, rng, tick, substeps)))
    return out


def first_nu(machine, sol, task: Task, geometry: tuple[float, float]) -> float:
    """max nu of the first iteration: the label (p, theta_ref) in the machine's closed loop."""
    substeps = 10 if machine.play > 0 else 1  # as simulator.simulate_samples builds its plants
    exp = Plant(machine, N, DT, TPS, substeps, "linear", geometry).run(sol.tau_ff, sol.theta_ref)
    return float(constraint_violation(exp.theta, exp.x_slider, task).max())


@pytest.mark.parametrize("delay_ticks", [0, 1, 2, 3])
def test_open_loop_model_matches_the_plant(config, delay_ticks):
    """Without PID, play and encoder the drive model is the plant (10 RK4 steps a tick).

    Measured with 2 RK4 steps a sample: 0.9e-5 to 2.3e-5 rad over the 150 samples (4 steps: 1e-6).
    """
    system = config["systems"][0]
    model = ModelParams.from_dict({**system["mechanics"], **system["friction"],
                                   "k_t": system["drive"]["k_t"]})
    machine = PlantParams(model=model, play=0.0, k_play=1.0, c_play=0.0,
                          T_lag=float(system["drive"]["T_lag"]), delay_ticks=delay_ticks,
                          Kp=0.0, Ki=0.0, Kd=0.0, cpr=0)
    k = np.arange(N)
    u = 4.0 * np.sin(2 * np.pi * k / N) + 1.5 * (k % 20 < 10)  # steps: the delay must line up
    exp = Plant(machine, N, DT, TPS, 10).run(u, np.full(N, np.pi))
    x = simulate(u, machine, DT, substeps=2, ticks_per_sample=TPS)
    assert np.abs(exp.theta - x[0]).max() < 5e-5
    tau_m = exp.ticks["tau_m"][::TPS]
    assert np.abs(tau_m - x[2]).max() < 1e-3 * np.abs(u).max()


def test_delay_line_starts_empty():
    u = np.arange(1.0, N + 1.0)
    np.testing.assert_array_equal(drive_inputs(u, 2, 2)[0], np.concatenate([[0.0], u[:-2]]))
    np.testing.assert_array_equal(drive_inputs(u, 0, 2)[0], u[:-1])
    odd = drive_inputs(u, 1, 2)  # first tick of sample k: u[k-1], second tick: u[k]
    np.testing.assert_array_equal(odd[0], np.concatenate([[0.0], u[:-2]]))
    np.testing.assert_array_equal(odd[1], u[:-1])


def test_solution_meets_the_task_on_its_own_model(drive_step, sim, nominal):
    task, machine = virtual_machines(sim, nominal, 1, DT / TPS, 10)[0]
    geometry = (nominal.l1, nominal.l2)
    sol = drive_step.solve(task, machine, geometry=geometry)
    assert sol.info.success, sol.info
    x = simulate(sol.tau_ff, machine, DT, 2, TPS)
    np.testing.assert_allclose(x[0], sol.theta_ref, atol=1e-6)
    assert x[2, 0] == 0.0 and abs(x[0, -1] - 3 * np.pi) < 1e-6 and abs(x[1, -1]) < 1e-5
    xs = x_slider_np(x[0], *geometry)
    assert min(xs[i] for i in task.constraint_indices(N)) >= task.x_min - 1e-7
    assert sol.tau_ff[-1] == 0.0


def test_consistent_labels_meet_the_task_on_their_machines(drive_step, label_step, sim, nominal):
    """Three virtual machines of fidelity 'plant': the label in the machine's closed loop.

    Measured (samples 0-2): max nu 0.0029-0.0046 without play and encoder, 0.0048-0.0081 with
    them; the ControlStep label on the machine's model without the drive: 0.16-0.23.
    """
    geometry = (nominal.l1, nominal.l2)
    for task, machine in virtual_machines(sim, nominal, 3, DT / TPS, 10):
        bare = dataclasses.replace(machine, play=0.0, cpr=0)
        new = drive_step.solve(task, machine, geometry=geometry)
        old = label_step.solve(task, machine.model)
        assert new.info.success and old.info.success
        nu_new, nu_old = first_nu(bare, new, task, geometry), first_nu(bare, old, task, geometry)
        nu_full = first_nu(machine, new, task, geometry)
        assert nu_new < 0.008, (task, nu_new)
        assert nu_full < 0.015, (task, nu_full)
        assert nu_old > 0.1 and nu_new < nu_old / 10, (nu_new, nu_old)


def test_odd_delay_is_a_structural_choice(sim, nominal):
    """delay_ticks = 1 (half a sample): the command changes within the sample; still consistent."""
    task, machine = virtual_machines(sim, nominal, 1, DT / TPS, 10)[0]
    machine = dataclasses.replace(machine, delay_ticks=1, play=0.0, cpr=0)
    geometry = (nominal.l1, nominal.l2)
    step = DriveControlStep(N, DT, substeps=2, delay_ticks=1)
    sol = step.solve(task, machine, geometry=geometry)
    assert sol.info.success
    assert first_nu(machine, sol, task, geometry) < 0.008
    with pytest.raises(ValueError, match="delay_ticks"):
        step.solve(task, dataclasses.replace(machine, delay_ticks=2))
    with pytest.raises(ValueError, match="multiple"):
        DriveControlStep(N, DT, substeps=1, delay_ticks=1)


def test_warm_start_and_compile_convention(drive_step, sim, nominal):
    """warm_start gives a guess the solver takes; compile_solver's calls build the same NLP."""
    task, machine = virtual_machines(sim, nominal, 1, DT / TPS, 10)[0]
    cold = drive_step.solve(task, machine)
    warm = drive_step.warm_start(task, cold.p, cold.theta_ref, machine)
    again = drive_step.solve(task, machine, warm=warm)
    assert again.info.success and again.info.iterations <= cold.info.iterations
    np.testing.assert_allclose(again.p, cold.p, atol=1e-5)
    dual = drive_step.solve(task, machine, warm=cold.warm)  # primal and dual warm start
    assert dual.info.success and dual.info.iterations <= cold.info.iterations
    np.testing.assert_allclose(dual.p, cold.p, atol=1e-5)
    nlp = DriveControlStep(N, DT, 2, library=None).nlp()  # what ocp.compile_solver calls
    solver = ca.nlpsol(DriveControlStep.name, "ipopt", nlp)
    assert solver.size1_in("x0") == 3 * N + 4 + N
