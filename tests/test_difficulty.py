"""How hard the machines are: the mismatch scales, the trial-to-trial variation, and the
benchmark summary per difficulty setting."""

import copy
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, copy_workflow, load_config, snakemake
from hotstart.control.plant import Plant, PlantParams
from hotstart.study.along import along_difficulty, along_markdown, benchmark_row, savings_figure
from hotstart.study.config import ConfigError, validate
from hotstart.study.difficulty import (
    benchmark_difficulty,
    calibrated_setting,
    calibration_markdown,
    calibration_table,
    check_chosen,
    difficulty_markdown,
    setting_config,
)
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
    settings = load_config("smoke.yaml")["evidence"]["difficulty"]["benchmark"]
    assert len(settings) == 3 and "base" in settings
    for name in settings:
        if name != "base":
            assert f"results/evidence/difficulty/{name}/benchmark/dataset.csv" in plan
    # the table's settings only: another setting's machines are not run
    assert "results/evidence/difficulty/lag_x2/" not in plan
    # the neutral setting's runs are the study's own, not run a second time
    assert "results/evidence/difficulty/base/" not in plan
    assert "results/benchmark/dataset.csv" in plan
    assert "hotstart_ilc" not in plan  # benchmark runs only
    # a setting with a torque disturbance has a rollout of its own
    assert "rollout_d2_k10_play_lag_enc_dist.so" in plan


def test_snakemake_names_the_setting_a_machine_cannot_take(tmp_path):
    root = copy_workflow(tmp_path)
    bad = tmp_path / "bad.yaml"
    # a setting is checked on the machines where the evidence uses it: here in the table
    bad.write_text("evidence:\n  difficulty:\n    benchmark: [base, lag_short]\n    settings:\n"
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


def calibration_candidates(example: list[float]) -> pd.DataFrame:
    return pd.DataFrame({"setting": [f"c{i}" for i in range(len(example))],
                         "example_iterations": example})


def test_the_calibration_takes_the_first_exact_match_else_the_first_at_least_as_hard():
    pick, why = calibrated_setting(calibration_candidates([5, 6, 8, 8, 7, 11]), 7, 10)
    assert pick == "c4" and "exactly 7" in why  # not c2, the first at least as hard
    pick, why = calibrated_setting(calibration_candidates([5, 6, 11, 8]), 7, 10)
    assert pick == "c3" and "at least 7" in why  # not c2: its example never converges
    with pytest.raises(ValueError, match="add candidates"):
        calibrated_setting(calibration_candidates([5, 6, 11]), 7, 10)
    check_chosen(None, "c2", why)  # not chosen yet: fine
    check_chosen("c2", "c2", why)
    with pytest.raises(ValueError, match="'evidence/calibration/chosen'"):
        check_chosen("c1", "c2", why)


def test_the_calibration_table_reads_the_example_and_the_means_per_candidate():
    table = pd.DataFrame({
        "system": [1, 1, 2, 2], "task": [1, 2, 1, 2],
        "iterations_to_converge": pd.array([3, 7, 2, None], dtype="Int64"),
        "converged": [True, True, True, False], "failed": [False] * 4,
        "first_max_nu": [0.1] * 4,
    })
    summary = benchmark_difficulty({"a": table, "b": table},
                                   budget=10, example_system=1, example_task=2)
    out = calibration_table(summary, ["b", "a"], example_system=1)
    assert list(out["setting"]) == ["b", "a"]  # the config's order
    row = out.iloc[1]
    assert (row["example_iterations"], row["system_mean_iterations"]) == (7, 5)
    assert row["mean_iterations"] == pytest.approx((3 + 7 + 2 + 11) / 4)
    assert (row["not_converged"], row["pairs"]) == (1, 4)
    md = calibration_markdown(out, 7, "a", "why", None, "system 1, task 02", 1)
    assert "| a (pick) | 7 | 5.00 | 5.75 | 1 of 4 |" in md and "not set yet" in md


@pytest.mark.parametrize(
    "mutate, key",
    [
        (lambda c: c["evidence"]["calibration"].update(target_iterations=11),
         "'evidence/calibration/target_iterations'"),
        (lambda c: c["evidence"]["calibration"].update(target_iterations=0),
         "'evidence/calibration/target_iterations'"),
        (lambda c: c["evidence"]["calibration"]["candidates"].append("no_such_setting"),
         "'evidence/calibration/candidates/"),
        (lambda c: c["evidence"]["calibration"].update(chosen="lag_x2"),
         "'evidence/calibration/chosen'"),
        (lambda c: c["evidence"]["difficulty"].update(benchmark=["base", "no_such_setting"]),
         "'evidence/difficulty/benchmark/1'"),
        (lambda c: c["evidence"]["difficulty"].update(benchmark=[]),
         "evidence/difficulty/benchmark"),
    ],
)
def test_a_calibration_the_config_cannot_hold_is_refused_naming_the_key(config_copy, mutate,
                                                                        key):
    mutate(config_copy)
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_the_calibration_rule_picks_from_benchmark_runs_and_refuses_another_choice(smoke,
                                                                                  tmp_path):
    root = tmp_path / "calibration"
    shutil.copytree(smoke, root, symlinks=True)  # the smoke study's compiled solvers
    override = root / "calibration.yaml"
    text = "evidence:\n  calibration:\n    candidates: [base, lag_x1.2]\n    chosen: {}\n"
    override.write_text(text.format("null"))
    args = ["evidence_calibration", "--cores", "2", "--configfile", "config/smoke.yaml",
            str(override)]
    snakemake(root, *args)
    table = pd.read_csv(root / "results" / "evidence" / "calibration.csv")
    assert list(table["setting"]) == ["base", "lag_x1.2"]
    # a longer drive lag: at least as many iterations on the example as the study's machines
    assert table.loc[1, "example_iterations"] >= table.loc[0, "example_iterations"]
    pick, _ = calibrated_setting(table, 7, 10)
    assert list(table.loc[table["pick"], "setting"]) == [pick]
    md = (root / "results" / "evidence" / "calibration.md").read_text()
    assert f"Pick: `{pick}`" in md and "not set yet" in md
    other = "base" if pick == "lag_x1.2" else "lag_x1.2"
    override.write_text(text.format(other))
    out = subprocess.run(["snakemake", *args], cwd=root, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode != 0
    log = (root / "results" / "logs" / "calibration.log").read_text()
    assert "evidence/calibration/chosen" in log and f"{pick!r}" in log


def level_rows() -> tuple[pd.DataFrame, pd.DataFrame]:
    """Table I rows of two levels, each with the study's machines and two fleets."""
    rows, bench = [], []
    for level, shift in (("easy", 0.0), ("hard", 20.0)):
        for unit, value in (("study", 30.0), ("1", 10.0), ("2", 20.0)):
            for metric in ("iterations_saved", "initial_motion"):
                for system in ("1", "average"):
                    rows.append({"level": level, "unit": unit, "method": "burner",
                                 "fidelity": "consistent", "metric": metric, "system": system,
                                 "value": value + shift, "n_not_converged": 1,
                                 "paper": 44.0 if metric == "iterations_saved" else np.nan})
            bench.append({"level": level, "unit": unit, "mean_iterations": 3.0 + shift / 10
                          + (unit == "2"), "not_converged": int(unit == "2"), "pairs": 72})
    return pd.DataFrame(rows), pd.DataFrame(bench)


def test_table1_along_the_difficulty_is_over_fleets_with_the_study_beside():
    rows, bench = level_rows()
    out = along_difficulty(rows, bench, 0.95)
    hard = out[(out["level"] == "hard") & (out["metric"] == "iterations_saved")].iloc[0]
    assert hard["fleets_mean"] == pytest.approx(35.0) and hard["study"] == 50.0
    assert hard["fleets_ci_low"] < 35.0 < hard["fleets_ci_high"] and hard["n_fleets"] == 2
    assert hard["not_converged_fleets"] == 2  # the average column's rows of the two fleets
    assert hard["benchmark_iterations_fleets"] == pytest.approx(5.5)
    assert hard["benchmark_iterations_study"] == pytest.approx(5.0)
    assert (hard["benchmark_not_converged_fleets"], hard["benchmark_pairs_fleets"]) == (1, 144)
    md = along_markdown(out, "iterations_saved", {"burner/consistent": "Burner-run (c)"})
    assert "| level | benchmark iterations: fleets (study) |" in md
    assert "| Burner-run (c) (paper 44) |" in md
    assert "| hard | 5.50 (5.00) | 1 of 144 (0) | 35 [" in md and "(50) |" in md
    assert "(paper" not in along_markdown(out, "initial_motion", {})
    fig = savings_figure(out, "hard")
    assert len(fig.axes) == 2 and fig.axes[0].get_xlabel().startswith("benchmark")
    dotted = [line for line in fig.axes[0].get_lines() if line.get_linestyle() == ":"]
    assert [line.get_ydata()[0] for line in dotted] == [44.0]
    assert [t.get_text() for t in fig.axes[0].texts] == ["paper: burner-run 44%"]
    assert not [line for line in fig.axes[1].get_lines() if line.get_linestyle() == ":"]


def test_a_benchmark_row_charges_a_run_that_never_converges_as_budget_plus_one():
    table = pd.DataFrame({"iterations_to_converge": pd.array([3, None], dtype="Int64"),
                          "converged": [True, False]})
    assert benchmark_row(table, 10) == {"mean_iterations": 7.0, "not_converged": 1, "pairs": 2}


def test_dry_run_of_table1_at_other_difficulties_plans_each_root_once(tmp_path):
    root = copy_workflow(tmp_path)
    unset = tmp_path / "unset.yaml"
    unset.write_text("evidence:\n  calibration: {chosen: null}\n")
    out = subprocess.run(["snakemake", "-n", "evidence_calibrated", "--configfile",
                          "config/smoke.yaml", str(unset)], cwd=root, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode != 0  # nothing to run until the calibration's pick is written
    assert "evidence/calibration/chosen" in out.stdout + out.stderr
    hard = tmp_path / "hard.yaml"
    hard.write_text("evidence:\n  calibration: {chosen: all_x1.3, fleet_seeds: [101, 102, 104]}\n"
                    "  difficulty: {levels: [base, all_x1.3], fleet_seeds: [101, 103]}\n")
    plan = snakemake(root, "-n", "evidence_calibrated", "evidence_difficulty", "--configfile",
                     "config/smoke.yaml", str(hard)).stdout
    cal = "results/evidence/difficulty/all_x1.3"
    # the study's machines at the calibrated setting: every method of Table I over splits
    assert f"{cal}/hotstart/burner_plant/sys1/task01.json" in plan
    assert f"{cal}/hotstart/true_model/sys2/task03.json" in plan
    # its fleets (calibration/fleet_seeds, and level fleet 103), the generated fleets' methods
    for seed in (101, 102, 103, 104):
        assert f"{cal}/fleets/fleet{seed}/benchmark/dataset.csv" in plan
    assert f"{cal}/fleets/fleet101/hotstart/burner_plant" not in plan
    # a neutral level is results/ and evidence/fleets themselves; fleet 103 is not among those
    assert "results/evidence/difficulty/base/hotstart" not in plan
    assert "results/evidence/difficulty/base/fleets/fleet101" not in plan
    assert "results/evidence/difficulty/base/fleets/fleet103/table1_evidence.csv" in plan
    # a level other than the calibrated one runs the methods of Table I along the difficulty
    other = "results/evidence/difficulty/base/fleets/fleet103/hotstart"
    assert f"{other}/true_model/" in plan and f"{other}/burner_consistent/" in plan
    assert f"{other}/copy/" not in plan and f"{other}/transfer/" not in plan
    assert "results/evidence/fleets/fleet101/table1_evidence.csv" in plan
