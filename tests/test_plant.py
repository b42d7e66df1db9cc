"""The simulated machines: each non-ideality acts, and nothing else differs from P-hat."""

import dataclasses

import numpy as np
import pytest

from hotstart.control.model import ModelParams, simulate
from hotstart.control.ocp import ControlStep
from hotstart.control.plant import Plant, PlantParams, Structure, compile_rollout
from hotstart.control.tasks import Task
from hotstart.study.pairs import make_plant, pair_config, plant_structure, system_config

N = 150


@pytest.fixture(scope="module")
def machine(config) -> PlantParams:
    return PlantParams.from_config(system_config(config, 1))


def open_loop(params: PlantParams) -> PlantParams:
    return dataclasses.replace(params, Kp=0.0, Ki=0.0, Kd=0.0)


def step_ticks(plant: Plant, start: int, level: float = 1.0) -> dict:
    nt = N * plant.tps
    tau = np.zeros(nt)
    tau[start:] = level
    return plant.run_ticks(tau, np.full(nt, np.pi))


def test_encoder_reads_on_its_grid(machine, steps):
    control, _ = steps
    sol = control.solve(Task(0.0745, 48, 48), ModelParams())
    exp = Plant(machine, N).run(sol.tau_ff, sol.theta_ref)
    counts = exp.theta / (2 * np.pi / machine.cpr)
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-9)
    assert np.unique(np.round(counts)).size > 100  # it moved over many counts
    assert np.abs(exp.theta - exp.theta_crank).max() > 0  # the encoder is not the true angle


def test_delay_is_exactly_delay_ticks(machine):
    plant = Plant(open_loop(machine), N)
    start = 10
    tau_m = step_ticks(plant, start)["tau_m"]
    d = machine.delay_ticks
    assert d == 2  # one 1 ms sample at 2 kHz
    assert np.all(tau_m[: start + d + 1] == 0.0)  # value at the start of each tick
    assert tau_m[start + d + 1] > 0.0


def test_torque_lag_reaches_63_percent_after_its_time_constant(machine):
    plant = Plant(open_loop(machine), N)
    start, tick = 10, 1e-3 / plant.tps
    tau_m = step_ticks(plant, start)["tau_m"]
    lag_ticks = machine.T_lag / tick
    assert lag_ticks == pytest.approx(round(lag_ticks))
    first = start + machine.delay_ticks  # the tick in which the drive starts to act
    reached = tau_m[first + round(lag_ticks)] / machine.model.k_t
    assert reached == pytest.approx(1 - np.exp(-1), rel=1e-6)
    assert tau_m[-1] / machine.model.k_t == pytest.approx(1.0, rel=1e-3)


def test_torque_reversal_crosses_the_play(machine):
    plant = Plant(open_loop(machine), N)
    nt = N * plant.tps
    tau = np.where(np.arange(nt) < 80, 2.0, -2.0)
    gap = plant.run_ticks(tau, np.full(nt, np.pi))["gap"]
    half = machine.play / 2
    assert gap[70:80].min() >= half  # driving forward: motor pushes on one flank
    after = gap[80:]
    assert after[-40:].max() <= -half  # braking: on the other flank
    crossing = np.flatnonzero(np.abs(after) < half)
    assert crossing.size > 0  # ticks in free flight across the play (the impact may bounce)
    assert crossing.max() < after.size - 40


def test_only_the_non_idealities_separate_plant_and_model(config):
    """With every non-ideality switched off the plant reproduces P-hat."""
    nominal = ModelParams.from_dict(config["model"])
    ideal = PlantParams(model=nominal, play=0.0, k_play=1e4, c_play=1.0, T_lag=0.0,
                        delay_ticks=0, Kp=0.0, Ki=0.0, Kd=0.0, cpr=0)
    control = ControlStep(N, 1e-3)
    sol = control.solve(Task(0.0745, 48, 48), nominal)
    exp = Plant(ideal, N, substeps=1).run(sol.tau_ff, sol.theta_ref)
    model = simulate(sol.tau_ff, nominal)[0]
    # Two RK4 steps of 0.5 ms against one of 1 ms: the same trajectory to integration error.
    assert np.abs(exp.theta - model).max() < 1e-5
    real = Plant(PlantParams.from_config(system_config(config, 1)), N)
    mismatch = real.run(sol.tau_ff, sol.theta_ref)
    assert np.abs(mismatch.theta - model).max() > 10 * np.abs(exp.theta - model).max()


def test_noise_needs_a_trial_seed(machine):
    noisy = dataclasses.replace(machine, noise_std=1e-3)
    plant = Plant(noisy, N)
    tau, ref = np.zeros(N), np.full(N, np.pi)
    with pytest.raises(ValueError, match="trial seed"):
        plant.run(tau, ref)
    a = plant.run(tau, ref, [1, 1, 1, 1]).theta
    b = plant.run(tau, ref, [1, 1, 1, 1]).theta
    c = plant.run(tau, ref, [1, 1, 1, 2]).theta
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_structure_key_round_trips():
    for s in (Structure(2, 10, True, True, True), Structure(0, 1, False, False, False),
              Structure(1, 4, False, True, False)):
        assert Structure.from_key(s.key) == s
    assert Structure(0, 1, False, False, False).key == "d0_k1_rigid"
    with pytest.raises(ValueError, match="d2_k10_foo"):
        Structure.from_key("d2_k10_foo")


def test_compiled_rollout_gives_the_same_encoder_counts(config, steps, tmp_path):
    """On every machine of the fleet: compiled C and CasADi's virtual machine agree exactly."""
    control, _ = steps
    sol = control.solve(Task(0.0745, 48, 48), ModelParams.from_dict(config["model"]))
    tps = int(config["simulation"]["ticks_per_sample"])
    libraries = {}
    for entry in config["systems"]:
        pc = pair_config(config, entry["id"], 11)
        key = plant_structure(pc).key
        if key not in libraries:
            libraries[key] = str(tmp_path / f"rollout_{key}.so")
            compile_rollout(plant_structure(pc), libraries[key], config["dt"] / tps, N * tps)
        compiled = make_plant(pc, libraries[key]).run(sol.tau_ff, sol.theta_ref)
        reference = make_plant(pc).run(sol.tau_ff, sol.theta_ref)
        counts = np.round(compiled.theta / (2 * np.pi / entry["encoder"]["cpr"]))
        np.testing.assert_array_equal(
            counts, np.round(reference.theta / (2 * np.pi / entry["encoder"]["cpr"])))
        for name, signal in reference.ticks.items():
            np.testing.assert_array_equal(compiled.ticks[name], signal, err_msg=name)
    other = dataclasses.replace(PlantParams.from_config(system_config(config, 1)), play=0.0)
    with pytest.raises(ValueError, match="another plant structure"):
        Plant(other, N, library=next(iter(libraries.values())))
