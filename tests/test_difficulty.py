"""How hard the machines are: the mismatch scales, the trial-to-trial variation, and the
benchmark summary per difficulty setting."""

import copy
import subprocess

import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, copy_workflow, load_config, snakemake
from hotstart.control.plant import Plant, PlantParams
from hotstart.study.config import ConfigError, validate
from hotstart.study.difficulty import benchmark_difficulty, difficulty_markdown, setting_config
from hotstart.study.fleet import (
    NO_MISMATCH,
    NO_VARIATION,
    fleet_document,
    hardened_systems,
    mismatched_machine,
)
from hotstart.study.pairs import make_plant, pair_config

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
N = 150


def resolved(mismatch=None, variation=None, config=None) -> dict:
    config = copy.deepcopy(config or load_config())
    config["fleet"]["mismatch"] = {**NO_MISMATCH, **(mismatch or {})}
    config["fleet"]["variation"] = {**NO_VARIATION, **(variation or {})}
    validate(config, SCHEMA)
    return config


def test_neutral_settings_leave_the_machines_and_their_document_as_written():
    written = load_config()
    config = resolved()
    assert config["systems"] == written["systems"]
    assert set(fleet_document(config)) == {"source", "systems"}  # nothing new in fleet.yaml
    # the same pair config, hence the same config hash in every run file
    assert pair_config(config, 1, 11) == pair_config(written, 1, 11)


def test_each_scale_stretches_one_distance_from_p_hat():
    written, model = load_config()["systems"], load_config()["model"]
    for scale in (0.5, 2.0, 3.0):
        for key, part, name, centre in [("T_lag", "drive", "T_lag", 0.0),
                                        ("play", "play", "width", 0.0),
                                        ("friction", "friction", "tau_c", model["tau_c"]),
                                        ("friction", "friction", "f_c", model["f_c"]),
                                        ("k_t", "drive", "k_t", model["k_t"]),
                                        ("mechanics", "mechanics", "m3", model["m3"]),
                                        ("mechanics", "mechanics", "Jm", model["Jm"])]:
            for entry in written:
                out = mismatched_machine(entry, model, {key: scale})
                want = centre + scale * (entry[part][name] - centre)
                assert out[part][name] == pytest.approx(want, rel=1e-4), (key, name)
                # nothing else moves
                rest = {k: v for k, v in out[part].items() if k != name}
                if key != "mechanics" and key != "friction":
                    assert rest == {k: v for k, v in entry[part].items() if k != name}
                assert out["pid"] == entry["pid"] and out["encoder"] == entry["encoder"]
    out = mismatched_machine(written[0], model, {"extra_delay_ticks": 2})
    assert out["drive"]["delay_ticks"] == written[0]["drive"]["delay_ticks"] + 2
    assert written == load_config()["systems"]  # the written entries are not touched


def test_the_fleets_variation_reaches_every_machine_and_its_plant():
    config = resolved(variation={"encoder_std": 1e-4, "load_std": 0.1})
    for entry in config["systems"]:
        assert entry["encoder"]["noise_std"] == 1e-4
        assert entry["variation"] == {"current_std": 0.0, "load_std": 0.1, "friction_std": 0.0}
    plant = make_plant(pair_config(config, 2, 3))
    assert plant.params.varies and plant.params.load_std == 0.1
    assert plant.structure.key.endswith("_dist")
    doc = fleet_document(config)
    assert doc["variation"]["load_std"] == 0.1 and "mismatch" not in doc


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda c: c["fleet"]["mismatch"].update(T_lag=0), "'fleet/mismatch/T_lag'"),
        (lambda c: c["fleet"]["mismatch"].update(play=-1.0), "'fleet/mismatch/play'"),
        (lambda c: c["fleet"]["variation"].update(current_std=-0.1),
         "'fleet/variation/current_std'"),
        (lambda c: c["fleet"]["mismatch"].update(extra_delay_ticks=-3),
         "'fleet/mismatch/extra_delay_ticks'"),
        (lambda c: c["fleet"]["mismatch"].update(T_lag=0.01),  # 40 us: too short for RK4
         "'systems/0/drive/T_lag'"),
        (lambda c: (c["fleet"]["variation"].update(encoder_std=1e-4),
                    c["systems"][1]["encoder"].update(noise_std=1e-4)),
         "'systems/1/encoder/noise_std'"),
        (lambda c: c["evidence"]["difficulty"]["settings"].update(
            bad={"variation": {"load_std": -1}}),
         "'evidence/difficulty/settings/bad/variation/load_std'"),
        (lambda c: c["evidence"]["difficulty"]["settings"].update(bad={"mismatch": {"mass": 2}}),
         "'evidence/difficulty/settings/bad/mismatch'"),
        (lambda c: c["evidence"]["difficulty"]["settings"].update({"Bad/name": {}}),
         "'evidence/difficulty/settings'"),
    ],
)
def test_a_setting_the_machines_cannot_take_is_refused_naming_the_key(config_copy, mutate, key):
    mutate(config_copy)
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


@pytest.fixture(scope="module")
def varying() -> Plant:
    config = resolved(variation={"encoder_std": 2e-4, "current_std": 0.1, "load_std": 0.1,
                                 "friction_std": 0.2})
    return make_plant(pair_config(config, 1, 11))


def signals(plant: Plant, seed) -> np.ndarray:
    tau = 2.0 * np.sin(np.linspace(0.0, 2 * np.pi, N))
    return plant.run(tau, np.linspace(np.pi, 3 * np.pi, N), seed).theta_crank


def test_a_trial_is_its_seeds_and_trials_differ(varying):
    a, b = signals(varying, [1, 2, 3, 4]), signals(varying, [1, 2, 3, 4])
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - signals(varying, [1, 2, 3, 5])).max() > 1e-4
    with pytest.raises(ValueError, match="trial seed"):
        signals(varying, None)


def test_each_kind_of_variation_draws_from_its_own_stream(varying):
    alone = dict(vars(varying.params))
    alone.update(current_std=0.0, load_std=0.0, friction_std=0.0)
    encoder_only = Plant(PlantParams(**alone), N)
    seed = [2022, 1, 11, 3]
    np.testing.assert_array_equal(encoder_only.trial_inputs(seed)["noise_ticks"],
                                  varying.trial_inputs(seed)["noise_ticks"])
    inputs = varying.trial_inputs(seed)
    torque = inputs["torque_ticks"]
    assert torque.shape == (2 * N,) and 0.05 < torque.std() < 0.2  # current noise around a load
    trial = inputs["params"]
    assert not np.array_equal(trial, varying.params.vector())  # the friction of this trial


def test_a_quiet_disturbed_structure_is_the_undisturbed_one_to_the_bit():
    config = resolved(variation={"load_std": 0.1})
    quiet = make_plant(pair_config(load_config(), 3, 5))
    disturbed = make_plant(pair_config(config, 3, 5))
    tau = 2.0 * np.sin(np.linspace(0.0, 2 * np.pi, N * 2))
    ref = np.linspace(np.pi, 3 * np.pi, N * 2)
    a, b = quiet.run_ticks(tau, ref), disturbed.run_ticks(tau, ref)  # no torque drawn
    for key in Plant.OUTPUTS:
        np.testing.assert_array_equal(a[key], b[key])
    pushed = disturbed.run_ticks(tau, ref, torque_ticks=np.full(N * 2, 0.3))
    assert np.abs(pushed["theta_crank"] - a["theta_crank"]).max() > 1e-3
    with pytest.raises(ValueError, match="disturbed"):
        quiet.run_ticks(tau, ref, torque_ticks=np.zeros(N * 2))


def test_a_setting_starts_from_neutral_not_from_the_configs_own_hardness():
    config = load_config()
    config["fleet"]["mismatch"]["T_lag"] = 2.0
    out = setting_config(config, {"mismatch": {"play": 2.0}})
    assert out["fleet"]["mismatch"] == {**NO_MISMATCH, "play": 2.0}
    assert out["fleet"]["variation"] == NO_VARIATION
    assert config["fleet"]["mismatch"]["T_lag"] == 2.0  # the given config is left alone
    validate(out, SCHEMA)
    assert out["systems"] == hardened_systems({**load_config(), "fleet": out["fleet"]})


def test_benchmark_difficulty_counts_a_non_converged_run_as_budget_plus_one():
    table = pd.DataFrame({
        "system": [1, 1, 2, 2], "task": [1, 2, 1, 2],
        "iterations_to_converge": pd.array([3, None, 2, 4], dtype="Int64"),
        "converged": [True, False, True, True], "failed": [False, False, False, True],
        "first_max_nu": [0.1, 0.3, 0.2, 0.4],
    })
    out = benchmark_difficulty({"a": table}, budget=10, example_system=1, example_task=2)
    by = out.set_index("system")
    assert by.loc["1", "mean_iterations"] == pytest.approx((3 + 11) / 2)
    assert by.loc["1", "example_iterations"] == 11 and np.isnan(by.loc["2", "example_iterations"])
    assert by.loc["all", "not_converged"] == 1 and by.loc["all", "failed"] == 1
    assert by.loc["all", "mean_iterations"] == pytest.approx((3 + 11 + 2 + 4) / 4)
    assert by.loc["all", "first_max_nu_mean"] == pytest.approx(0.25)
    md = difficulty_markdown(out, 10, "system 1, task 02")
    assert "| a | 7.00 (3-11) | 3.00 (2-4) | 5.00 | 1 of 4 (1 failed) | 0.250 | 11 |" in md


def test_dry_run_of_the_difficulty_benchmark_plans_each_setting(tmp_path):
    root = copy_workflow(tmp_path)
    out = snakemake(root, "-n", "evidence_benchmark_difficulty", "--configfile",
                    "config/smoke.yaml")
    plan = out.stdout
    settings = load_config()["evidence"]["difficulty"]["settings"]
    for name in settings:
        assert f"results/evidence/difficulty/{name}/benchmark/dataset.csv" in plan
    assert "hotstart_ilc" not in plan  # benchmark runs only
    # a setting with a torque disturbance has a rollout of its own
    assert "rollout_d2_k10_play_lag_enc_dist.so" in plan


def test_snakemake_names_the_setting_a_machine_cannot_take(tmp_path):
    root = copy_workflow(tmp_path)
    bad = tmp_path / "bad.yaml"
    bad.write_text("evidence:\n  difficulty:\n    settings:\n"
                   "      lag_short: {mismatch: {T_lag: 0.01}}\n")
    out = subprocess.run(["snakemake", "-n", "evidence_benchmark_difficulty", "--configfile",
                          "config/smoke.yaml", str(bad)], cwd=root, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode != 0
    assert "evidence/difficulty/settings/lag_short" in out.stdout + out.stderr
    assert "T_lag" in out.stdout + out.stderr


def test_a_settings_simulator_follows_the_products_spread_not_each_machine():
    config = load_config()
    sim = config["simulator"]
    out = setting_config(config, {"mismatch": {"T_lag": 2.0, "friction": 1.5, "mechanics": 3.0,
                                               "extra_delay_ticks": 1}})["simulator"]
    assert out["consistent"]["T_lag"] == pytest.approx([2 * x for x in sim["consistent"]["T_lag"]])
    assert out["plant_extras"]["T_lag"] == pytest.approx(
        [2 * x for x in sim["plant_extras"]["T_lag"]])
    assert out["consistent"]["play"] == sim["consistent"]["play"]
    assert out["consistent"]["delay_ticks"] == sim["consistent"]["delay_ticks"] + 1
    assert out["consistent"]["friction_mean"]["tau_c"] == pytest.approx(
        1.5 * sim["consistent"]["friction_mean"]["tau_c"])
    assert out["friction_std"]["f_c"] == pytest.approx(1.5 * sim["friction_std"]["f_c"])
    assert out["relative_std"]["m3"] == pytest.approx(3 * sim["relative_std"]["m3"])
    assert out["relative_std"]["k_t"] == sim["relative_std"]["k_t"]
    assert (out["pid"], out["task_ranges"], out["seed"]) == (sim["pid"], sim["task_ranges"],
                                                             sim["seed"])
    # the priors' centre is the scaled machines' mean, as today's is today's machines' mean
    machines = setting_config(config, {"mismatch": {"T_lag": 2.0}})
    validate(machines, SCHEMA)
    lags = [m["drive"]["T_lag"] for m in machines["systems"]]
    assert machines["simulator"]["consistent"]["T_lag"][0] == pytest.approx(np.mean(lags))
    # neutral: the simulator as written
    assert setting_config(config, {})["simulator"] == sim
