"""Machines the simulator cannot be: each unmodelled kind acts as its equation says, and a
machine without them is today's machine."""

import copy
import dataclasses
import math

import casadi as ca
import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, copy_workflow, load_config, snakemake
from hotstart.control.model import ModelParams
from hotstart.control.plant import (
    DRIVE_KEYS,
    UNMODELLED,
    Plant,
    PlantParams,
    Structure,
    _continuous,
)
from hotstart.study.config import ConfigError, validate
from hotstart.study.difficulty import (
    check_levels,
    setting_config,
    structure_levels,
    structure_pick,
)
from hotstart.study.fleet import NO_UNMODELLED, hardened_systems, unmodelled_machine
from hotstart.study.pairs import system_config

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
N = 150


@pytest.fixture(scope="module")
def entry() -> dict:
    return system_config(load_config(), 1)


def machine(entry: dict, **unmodelled) -> PlantParams:
    return PlantParams.from_config(unmodelled_machine(entry, unmodelled, 2022))


def smooth_run(params: PlantParams):
    t = np.linspace(0.0, 1.0, N)
    theta_ref = np.pi + 2 * np.pi * (t - np.sin(2 * np.pi * t) / (2 * np.pi))  # a revolution
    return Plant(params, N).run(np.zeros(N), theta_ref)


def test_no_unmodelled_dynamics_is_todays_machine(entry):
    config = load_config()
    assert {**NO_UNMODELLED, **config["fleet"]["unmodelled"]} == NO_UNMODELLED  # neutral default
    validate(config, SCHEMA)
    assert all("unmodelled" not in e for e in config["systems"])
    assert unmodelled_machine(entry, {}, 2022) is entry
    params = PlantParams.from_config(entry)
    assert not params.unmodelled
    assert Structure.of(params, 10).key == "d2_k10_play_lag_enc"
    assert params.vector().size == len(ModelParams.names()) + len(DRIVE_KEYS)
    assert "stribeck_torque" not in params.to_dict()


def test_a_kind_gets_a_structure_of_its_own_and_its_key_round_trips(entry):
    keys = {Structure.of(machine(entry, **{k: v}), 10).key
            for k, v in [("stribeck", 1.0), ("shaft_hz", 200.0), ("cogging", 0.05),
                         ("delay_fraction", 0.5)]}
    assert keys == {"d2_k10_play_lag_enc_strib", "d2_k10_play_lag_enc_shaft",
                    "d2_k10_play_lag_enc_cog", "d2_k10_play_lag_enc_frac"}
    both = Structure.from_key("d2_k10_play_lag_enc_shaft_frac")
    assert both.shaft and both.frac and not both.cogging
    assert both.key == "d2_k10_play_lag_enc_shaft_frac"
    assert both.state_size == 4 + 2 + 1 + 2 + 2 + 1  # crank and motor, hub, lag, PID, line
    params = machine(entry, cogging=0.05)
    assert params.vector().size == len(ModelParams.names()) + len(DRIVE_KEYS) + len(UNMODELLED)


def test_the_fractional_delay_mixes_the_commands_of_two_ticks(entry):
    # no lag: the drive's torque is k_t times the command it sees
    params = dataclasses.replace(machine(entry, delay_fraction=0.3), T_lag=0.0)
    plant = Plant(params, N)
    nt = N * plant.tps
    rng = np.random.default_rng(5)
    sig = plant.run_ticks(rng.normal(0.0, 1.0, nt), np.full(nt, np.pi))
    u = np.concatenate([np.zeros(3), sig["u_cmd"]])  # u[k + 3] is the command at tick k
    d, f = params.delay_ticks, 0.3
    k = np.arange(nt)
    expected = params.model.k_t * ((1 - f) * u[k + 3 - d] + f * u[k + 3 - d - 1])
    np.testing.assert_allclose(sig["tau_m"], expected, rtol=1e-12, atol=1e-12)


def test_a_delay_fraction_near_one_is_one_whole_tick_more(entry):
    almost = dataclasses.replace(PlantParams.from_config(entry), delay_fraction=1 - 1e-12)
    whole = dataclasses.replace(PlantParams.from_config(entry), delay_ticks=3)
    a, b = smooth_run(almost), smooth_run(whole)
    np.testing.assert_array_equal(a.theta, b.theta)  # the same encoder counts
    np.testing.assert_allclose(a.tau, b.tau, atol=1e-6)


def motor_rates(params: PlantParams, state: list[float], **flags) -> np.ndarray:
    """The ODE's rates at ``state`` (play structure, no lag) with zero drive command."""
    ode = _continuous(True, False, extras=params.unmodelled, **flags)
    return np.array(ode(ca.DM(state), 0.0, params.vector())[0]).ravel()


@pytest.mark.parametrize("omega", [0.02, 0.5, 2.0, 20.0])
def test_stribeck_friction_is_the_coulomb_level_plus_a_peak_near_rest(entry, omega):
    params = machine(entry, stribeck=1.0, stribeck_speed=1.0)
    plain = dataclasses.replace(params, stribeck_torque=0.0)
    state = [math.pi, omega, math.pi, omega]  # motor and crank together, mid-play
    diff = motor_rates(params, state, stribeck=True)[1] - motor_rates(plain, state)[1]
    m = params.model
    excess = m.tau_c * 1.0  # stribeck 1: static friction twice the Coulomb level
    expected = -excess * math.exp(-omega ** 2) * math.tanh(omega / m.eps_omega) / m.Jm
    assert diff == pytest.approx(expected, rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("theta", [0.0, 0.3, 2.0, 4.5])
def test_cogging_is_a_torque_periodic_in_the_motor_angle(entry, theta):
    params = machine(entry, cogging=0.05, cogging_periods=24)
    plain = dataclasses.replace(params, cogging_torque=0.0)
    state = [theta, 0.0, theta, 0.0]
    diff = motor_rates(params, state, cogging=True)[1] - motor_rates(plain, state)[1]
    phase = params.cogging_phase
    assert 0 <= phase < 2 * math.pi
    assert diff == pytest.approx(-0.05 * math.sin(24 * theta + phase) / params.model.Jm,
                                 rel=1e-9, abs=1e-9)


def test_each_machine_draws_its_own_cogging_phase_from_the_fleet_seed():
    config = load_config()
    config["fleet"]["unmodelled"] = {**NO_UNMODELLED, "cogging": 0.05}
    phases = [e["unmodelled"]["cogging_phase"] for e in hardened_systems(config)]
    assert len(set(phases)) == 3
    assert phases == [e["unmodelled"]["cogging_phase"] for e in hardened_systems(config)]
    config["fleet"]["seed"] = 7
    assert phases != [e["unmodelled"]["cogging_phase"] for e in hardened_systems(config)]


@pytest.mark.parametrize("hz", [100.0, 400.0])
def test_the_shaft_rings_at_its_frequency_when_the_play_is_open(entry, hz):
    params = machine(entry, shaft_hz=hz, shaft_damping_ratio=0.05, hub_fraction=0.25)
    # total inertia kept: the hub's share is taken from the rotor
    assert params.model.Jm + params.hub_inertia == pytest.approx(entry["mechanics"]["Jm"])
    ode = _continuous(True, False, shaft=True, extras=True)
    z = ca.SX.sym("z", 6)
    jac = ca.Function("j", [z], [ca.jacobian(ode(z, 0.0, params.vector())[0], z)])
    # motor and hub at 10 rad/s (the Coulomb friction's tanh flat), the crank mid-play
    a = np.array(jac(ca.DM([math.pi, 10.0, math.pi + 0.0, 10.0, math.pi, 10.0])))
    block = a[np.ix_([0, 1, 4, 5], [0, 1, 4, 5])]  # motor and hub, decoupled from the crank
    ring = np.abs(np.linalg.eigvals(block).imag).max()
    zeta = 0.05
    assert ring == pytest.approx(2 * math.pi * hz * math.sqrt(1 - zeta ** 2), rel=0.01)


def test_a_stiffer_shaft_comes_closer_to_the_rigid_one_as_one_over_its_stiffness(entry):
    rigid = smooth_run(PlantParams.from_config(entry)).theta_crank
    errors = [np.abs(smooth_run(machine(entry, shaft_hz=hz)).theta_crank - rigid).max()
              for hz in (1000.0, 2000.0, 4000.0)]
    assert errors[0] > 2.5 * errors[1] > 2.5 ** 2 * errors[2] > 0


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda c: c["fleet"]["unmodelled"].update(delay_fraction=1.0),
         "'fleet/unmodelled/delay_fraction'"),
        (lambda c: c["fleet"]["unmodelled"].update(shaft_hz=-1.0), "'fleet/unmodelled/shaft_hz'"),
        (lambda c: c["fleet"]["unmodelled"].update(coging=0.1), "'fleet/unmodelled'"),
        (lambda c: (c["fleet"]["unmodelled"].update(cogging=0.1),
                    c["systems"][2].update(unmodelled={"cogging_torque": 0.1,
                                                       "cogging_periods": 24})),
         "'systems/2/unmodelled'"),
        (lambda c: (c["fleet"]["unmodelled"].update(shaft_hz=100.0),
                    c["systems"][0]["play"].update(width=0.0)),
         "'fleet/unmodelled/shaft_hz'"),
        (lambda c: c["evidence"]["difficulty"]["settings"].update(
            bad={"unmodelled": {"stribeck": -1}}),
         "'evidence/difficulty/settings/bad/unmodelled/stribeck'"),
        (lambda c: c["evidence"]["unmodelled"]["candidates"]["shaft"].append("shaft_1hz"),
         "'evidence/unmodelled/candidates/shaft/3'"),
        (lambda c: c["evidence"]["unmodelled"]["candidates"].update(cogging=["cogging_0.1"]),
         "'evidence/unmodelled/candidates/cogging'"),
        (lambda c: c["evidence"]["unmodelled"].update(chosen=["stribeck_1", "lag_x2"]),
         "'evidence/unmodelled/chosen/1'"),
    ],
)
def test_unmodelled_dynamics_the_machines_cannot_take_are_refused_naming_the_key(mutate, key):
    config = copy.deepcopy(load_config())
    mutate(config)
    with pytest.raises(ConfigError, match=key):
        validate(config, SCHEMA)


def test_a_setting_sets_the_unmodelled_dynamics_and_leaves_the_simulator_alone():
    config = load_config()
    out = setting_config(config, {"unmodelled": {"shaft_hz": 200.0}})
    assert out["fleet"]["unmodelled"] == {**NO_UNMODELLED, "shaft_hz": 200.0}
    assert out["simulator"] == config["simulator"]
    assert out["fleet"]["mismatch"] == config["fleet"]["mismatch"]
    # a setting without them is neutral in them, whatever the config's fleet has
    config["fleet"]["unmodelled"] = {**NO_UNMODELLED, "cogging": 0.1}
    assert setting_config(config, {})["fleet"]["unmodelled"] == NO_UNMODELLED


def planned_simulated_sets(tmp_path, *targets: str) -> set[str]:
    """The folders of the simulated shards a dry run of ``targets`` (the paper's config) makes."""
    out = snakemake(copy_workflow(tmp_path), "-n", *targets, timeout=600)
    lines = [line.split("output:")[1].strip() for line in out.stdout.splitlines()
             if "output:" in line and "/simulated/" in line]
    return {line.rsplit("/", 1)[0] for line in lines}


# The unmodelled levels: their machines differ, their simulator does not. Their networks read
# results/'s sets, and a fleet's those of the fleet of its seed (evidence/fleets): the same
# shards, byte for byte, made once. all_x1.3 scales the simulator's priors with the machines:
# its root and its fleets (of another prior than evidence/fleets') each make their own.
D = "results/evidence/difficulty"


@pytest.mark.parametrize(
    ("targets", "folders"),
    [
        ((f"{D}/stribeck_1/models/network_consistent.pt",
          f"{D}/shaft_200hz/fleets/fleet102/models/network_approximate.pt"),
         {"results/simulated/consistent",
          "results/evidence/fleets/fleet102/simulated/approximate"}),
        ((f"{D}/all_x1.3/models/network_consistent.pt",
          f"{D}/all_x1.3/fleets/fleet101/models/network_consistent.pt"),
         {f"{D}/all_x1.3/simulated/consistent",
          f"{D}/all_x1.3/fleets/fleet101/simulated/consistent"}),
    ],
    ids=["simulator_alone_shares", "simulator_changed_makes_its_own"],
)
def test_a_root_reads_the_simulated_set_of_its_simulator_settings(tmp_path, targets, folders):
    assert planned_simulated_sets(tmp_path, *targets) == folders


@pytest.mark.parametrize(
    ("converged", "pick"),
    [
        ([True, True, True], (1, 2)),  # every candidate converges: the two strongest
        ([True, True, False], (0, 1)),  # the strongest fails: the two below it
        ([True, False, False], (0, 1)),  # only the weakest converges: the two weakest
        ([False, False, False], (0, 1)),  # none converges on every pair: the two weakest
        ([False, True, False], (0, 1)),  # the strongest converging is the second
        ([True, False, True], (1, 2)),  # the strongest converging, whatever lies between
    ],
)
def test_the_levels_rule_takes_the_strongest_converging_candidate_and_the_one_below(converged,
                                                                                     pick):
    assert structure_pick(converged) == pick


def test_the_levels_table_marks_the_pick_and_a_choice_that_is_not_it_is_refused():
    def block(setting, not_converged):  # a benchmark_difficulty summary's "all" row
        return {"setting": setting, "system": "all", "pairs": 72, "mean_iterations": 4.0,
                "not_converged": not_converged}
    summary = pd.DataFrame([block("a1", 0), block("a2", 0), block("a3", 3),
                            block("b1", 1), block("b2", 5),
                            {**block("a1", 9), "system": "1"}])  # a system's row is not read
    table = structure_levels(summary, {"a": ["a1", "a2", "a3"], "b": ["b1", "b2"]})
    assert list(table["kind"]) == ["a", "a", "a", "b", "b"]
    assert list(table.loc[table["pick"], "setting"]) == ["a1", "a2", "b1", "b2"]
    check_levels(None, ["a1", "a2", "b1", "b2"])  # not chosen yet
    check_levels(["a1", "a2", "b1", "b2"], ["a1", "a2", "b1", "b2"])
    with pytest.raises(ValueError, match="evidence/unmodelled/chosen"):
        check_levels(["a2", "a3", "b1", "b2"], ["a1", "a2", "b1", "b2"])


def test_the_misfit_table_sets_each_machines_misfit_beside_its_savings_by_hand():
    from hotstart.study.misfit import misfit_markdown, misfit_rows

    def run(method: str, system: int, task: int, it: int, bench: int) -> dict:
        return {"scope": "L: machines", "study": 0, "method": method, "system": system,
                "task": task, "iterations": it, "benchmark_iterations": bench,
                "converged": it < 10}

    rows = pd.DataFrame([run("identified", 1, 1, 2, 4), run("identified", 1, 2, 10, 10),
                         run("oracle", 1, 1, 1, 4), run("oracle", 1, 2, 5, 10),
                         run("identified", 2, 1, 1, 4), run("oracle", 2, 1, 1, 4)])
    sigma = 1e-5
    fits = [{"delay_ticks": 3, "rms": {"2": 9e-5, "3": 3e-5}},  # 3 sd at its delay: warned
            {"delay_ticks": 2, "rms": {"2": 1e-5, "3": 4e-5}}]  # 1 sd: not
    table = misfit_rows(rows, fits, [("L: machines", 0, 1), ("L: machines", 0, 2)], sigma)
    one, two = table.to_dict("records")
    assert math.isclose(one["misfit_sigmas"], 3.0) and one["warned"] and one["delay_ticks"] == 3
    assert math.isclose(two["misfit_sigmas"], 1.0) and not two["warned"]
    assert math.isclose(one["saved"], 100 * (1 - 12 / 14)) and one["not_converged"] == 1
    assert one["lost_per_pair"] == (12 - 6) / 2 and two["lost_per_pair"] == 0
    md = misfit_markdown(table)
    assert "| L: machines | 1 of 2 | 1.00-3.00 | 14.3% | 75.0% | +3.00 | +0.00 |" in md
    # without the reference's runs, the savings alone
    alone = misfit_rows(rows[rows["method"] == "identified"], fits,
                        [("L: machines", 0, 1), ("L: machines", 0, 2)], sigma)
    assert "lost_per_pair" not in alone and "lost to" not in misfit_markdown(alone)
