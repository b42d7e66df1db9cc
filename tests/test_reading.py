"""Reading a machine from its burner run: the identified start's fit, its prior and search range,
its held-out virtual machines, and the tables that hold it against the truth and true_model."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, copy_workflow, snakemake
from hotstart.control.identification import Prior, identify, measurement_std, with_parameters
from hotstart.control.model import ModelParams
from hotstart.control.plant import Plant, PlantParams
from hotstart.control.sensitivity import x_slider_sensitivity
from hotstart.control.tasks import Task, tau_from_p
from hotstart.learning.burner import default_parameters
from hotstart.learning.identify import (
    fitted_machine,
    identification_prior,
    identification_template,
    truth,
)
from hotstart.learning.simulator import draw_machine
from hotstart.learning.virtual import virtual_machine
from hotstart.study.config import ConfigError, validate
from hotstart.study.reading import (
    gap_markdown,
    gap_table,
    identification_markdown,
    identification_rows,
    identification_summary,
)

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def consistent(config: dict) -> dict:
    return {**config["simulator"], "fidelity": "consistent"}


def prior_of(config: dict, sigmas: float = 5.0) -> Prior:
    nominal = ModelParams.from_dict(config["model"])
    return identification_prior(consistent(config), nominal, 5e-4, 10, sigmas)


def test_the_prior_is_the_consistent_simulators_draws(config):
    prior = prior_of(config)
    sim = config["simulator"]
    i = prior.names.index("m3")
    assert prior.mean[i] == config["model"]["m3"]
    assert prior.std[i] == pytest.approx(config["model"]["m3"] * sim["relative_std"]["m3"])
    j = prior.names.index("T_lag")
    assert (prior.mean[j], prior.std[j]) == tuple(sim["consistent"]["T_lag"])
    assert prior.upper[j] == pytest.approx(prior.mean[j] + 5 * prior.std[j])
    assert prior.lower[j] == pytest.approx(max(prior.mean[j] - 5 * prior.std[j], 1.5e-4))
    # friction floored at zero: the prior's 5 sigma reach below it
    k = prior.names.index("tau_c")
    assert prior.lower[k] == 0.0
    # tau_c and f_c are the simulator's, eps_omega and eps_v are P-hat's and not fitted
    assert "eps_omega" not in prior.names and set(prior.names) >= {"k_t", "play", "f_c"}


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"lower": np.array([1.5])}, "does not contain the prior mean"),
        ({"std": np.array([0.0])}, "standard deviation"),
        ({"names": ("mass",)}, "not a fitted machine parameter: mass"),
    ],
)
def test_a_prior_that_cannot_be_searched_is_refused(kwargs, message):
    base = {"names": ("m3",), "mean": np.array([1.0]), "std": np.array([0.1]),
            "lower": np.array([0.5]), "upper": np.array([1.5])}
    with pytest.raises(ValueError, match=message):
        Prior(**{**base, **kwargs})


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda c: c["evidence"]["reading"]["identification"].update(delay_ticks=[3, 4]),
         "'evidence/reading/identification/delay_ticks'"),
        (lambda c: c["evidence"]["reading"]["identification"].update(delay_ticks=[2, 1]),
         "'evidence/reading/identification/delay_ticks'"),
        (lambda c: c["evidence"]["reading"]["identification"].update(sigmas=0),
         "'evidence/reading/identification/sigmas'"),
        (lambda c: c["evidence"]["reading"].update(virtual_machines=0),
         "'evidence/reading/virtual_machines'"),
        (lambda c: c["evidence"]["reading"].update(twin_settings=["all_x1.3", "lag_x2"]),
         "'evidence/reading/twin_settings/1'"),  # a setting, but not one the evidence tables
        (lambda c: c["evidence"]["reading"].update(twin_settings="all_x1.3"),
         "evidence/reading/twin_settings"),
    ],
)
def test_bad_reading_config_names_the_key(config_copy, mutate, key):
    mutate(config_copy)
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_a_delay_range_must_hold_the_swept_priors_delays_too(config_copy):
    config_copy["evidence"]["reading"]["identification"]["delay_ticks"] = [2, 4]
    with pytest.raises(ConfigError, match="evidence/priors/delay1"):
        validate(config_copy, SCHEMA)


def test_with_parameters_sets_mechanics_drive_and_delay(config):
    machine = PlantParams.from_config(config["systems"][0])
    out = with_parameters(machine, ("m3", "k_t", "T_lag", "play"), np.array([2.0, 0.5, 1e-3,
                                                                             1e-4]), 3)
    assert (out.model.m3, out.model.k_t, out.T_lag, out.play, out.delay_ticks) == (
        2.0, 0.5, 1e-3, 1e-4, 3)
    assert out.model.m1 == machine.model.m1 and out.Kp == machine.Kp


@pytest.fixture(scope="module")
def burner_inputs(config, steps):
    """The burner run's (tau_ff, theta_ref) and a simulator of it on any machine (CasADi's
    virtual machine: no compiled rollout)."""
    nominal = ModelParams.from_dict(config["model"])
    reference = Task.from_dict(config["example_task"])
    p, theta_ref = default_parameters(steps[0], nominal, reference)
    tau_ff = tau_from_p(p, reference, int(config["N"]))

    def plant(machine: PlantParams) -> Plant:
        return Plant(machine, int(config["N"]), float(config["dt"]), 2, 10, "linear",
                     (nominal.l1, nominal.l2))

    def simulate(machine: PlantParams) -> np.ndarray:
        return plant(machine).run(tau_ff, theta_ref).x_slider

    def sensitivity(machine: PlantParams) -> np.ndarray:
        return x_slider_sensitivity(plant(machine), tau_ff, theta_ref, prior_of(config).names)[1]

    return simulate, sensitivity


def test_identify_reads_a_machines_drive_from_its_burner_run(config, burner_inputs):
    """System 2 (delay 2 ticks, lag 3.5 ms, play 2.5 mrad) measured through its encoder: the fit
    finds the delay among 1..3, an objective no higher than the truth's, the lag and play within
    two of their posterior standard deviations, and says the run determines those (posterior
    below a fifth of the prior's) but not the crank inertia J1."""
    sim = consistent(config)
    nominal = ModelParams.from_dict(config["model"])
    machine = PlantParams.from_config(config["systems"][1])
    simulate, sensitivity = burner_inputs
    measured = simulate(machine)
    prior = prior_of(config)
    fit = identify(measured, identification_template(sim, nominal), prior, [1, 2, 3],
                   simulate, sensitivity, measurement_std(8192, nominal.l1),
                   max_evaluations=200)
    assert fit.delay_ticks == 2
    assert fit.objective[2] < min(fit.objective[1], fit.objective[3])
    true = truth(machine, fit.names)
    ratio = dict(zip(fit.names, fit.posterior_std / fit.prior_std, strict=True))
    z_true = (np.array([true[k] for k in fit.names]) - prior.mean) / prior.std
    at_truth = with_parameters(identification_template(sim, nominal), fit.names,
                               prior.values(z_true), 2)
    r = np.concatenate([(simulate(at_truth) - measured) / measurement_std(8192, nominal.l1),
                        z_true])
    assert fit.objective[2] <= 0.5 * r @ r
    for name in ("T_lag", "play"):
        i = fit.names.index(name)
        assert abs(fit.values[i] - true[name]) < 2 * fit.posterior_std[i], name
        assert ratio[name] < 0.2, name
    assert ratio["J1"] > 0.8
    assert fit.rms[2] < 2 * measurement_std(8192, nominal.l1)  # about the encoder's rounding
    doc = fit.to_dict()
    assert set(doc["parameters"]) == set(fit.names) and doc["delay_ticks"] == 2
    assert doc["jacobians"] >= 3 and doc["evaluations"] >= doc["jacobians"]  # one a delay at least
    # the document builds the machine the predictions plan on
    back = fitted_machine(sim, nominal, {**doc, "system": 2})
    assert back.delay_ticks == 2 and back.T_lag == pytest.approx(doc["parameters"]["T_lag"])


def test_the_virtual_machines_are_apart_from_the_simulated_set(config):
    sim = consistent(config)
    nominal = ModelParams.from_dict(config["model"])
    a, b = virtual_machine(config, 3), virtual_machine(config, 3)
    assert a == b  # from the config's seed alone
    for stream in ([int(sim["seed"]), 3], [int(sim["seed"]), 3, 1]):  # the set, the label check
        drawn = draw_machine(sim, nominal, np.random.default_rng(np.random.SeedSequence(stream)))
        assert drawn.m3 != a.model.m3
    assert a.delay_ticks == sim["consistent"]["delay_ticks"] and a.cpr > 0


def fake_fit(value: float, delay: int = 2) -> dict:
    return {"parameters": {"m3": value, "T_lag": 3.5e-3},
            "prior_mean": {"m3": 1.0, "T_lag": 3.5e-3}, "prior_std": {"m3": 0.1, "T_lag": 5e-4},
            "posterior_std": {"m3": 0.03, "T_lag": 4.5e-4}, "delay_ticks": delay}


def test_identification_rows_and_summary_by_hand():
    fits = [fake_fit(1.1), fake_fit(1.0, delay=3)]
    truths = [{"m3": 1.2, "T_lag": 3.5e-3, "delay_ticks": 2},
              {"m3": 1.0, "T_lag": 4.0e-3, "delay_ticks": 2}]
    rows = identification_rows(fits, truths, "machines", ["a", "b"])
    m3 = rows[rows["parameter"] == "m3"]
    assert m3["fit_error"].round(6).tolist() == [-1.0, 0.0]
    assert m3["prior_error"].round(6).tolist() == [-2.0, 0.0]
    summary = identification_summary(rows).set_index("parameter")
    assert summary.loc["m3", "fit_rms"] == pytest.approx(np.sqrt(0.5))
    assert summary.loc["m3", "prior_rms"] == pytest.approx(np.sqrt(2.0))
    assert summary.loc["m3", "removed"] == pytest.approx(0.5)
    assert bool(summary.loc["m3", "determined"]) and not bool(summary.loc["T_lag", "determined"])
    assert summary.loc["delay_ticks", "delay_found"] == 0.5
    md = identification_markdown(summary.reset_index())
    assert "| m3 | 0.71 | 1.41 | 0.30 | yes |" in md and "found on 1 of 2" in md


def test_gap_table_pairs_each_start_with_true_model_and_the_network():
    rows = []
    values = {"true_model": [60, 70], "identified": [50, 54], "burner/consistent": [30, 40]}
    for method, per_unit in values.items():
        for unit, v in zip((1, 2), per_unit, strict=True):
            rows.append({"split": unit, "method": method, "fidelity": "", "system": "average",
                         "metric": "iterations_saved", "value": float(v),
                         "n_not_converged": 0})
    table = gap_table(pd.DataFrame(rows), "split", list(values), "true_model",
                      "burner/consistent", 0.95)
    cell = table.set_index(["kind", "method"])["mean"]
    assert cell[("saving", "identified")] == 52
    assert cell[("minus reference", "identified")] == -13  # (-10 - 16) / 2
    assert cell[("minus network", "identified")] == 17  # (20 + 14) / 2
    assert ("minus reference", "true_model") not in cell.index
    md = gap_markdown(table, ["average"], "true_model", "burner/consistent", "Covers x.")
    assert "| identified | 52 [" in md and "paired by split" in md and "Covers x." in md


def test_dry_run_plans_a_fit_per_machine_and_virtual_machine(tmp_path):
    root = copy_workflow(tmp_path)
    out = snakemake(root, "-n", "evidence_reading", "--configfile", "config/smoke.yaml")
    plan = out.stdout
    from test_workflow import job_counts

    counts = job_counts(plan)
    # the study's 3 machines, each of the 2 smoke fleets' 3 and the smoke's 3 virtual machines;
    # the study's 3 under each of the fleet-data's 2 priors; the twin table's setting all_x1.3:
    # the study's 3 machines there and its 2 calibrated fleets' 3 each; the repeats table's
    # setting rig_variation: identified and identified_k2 on the study's 3 machines and fleet
    # 101's 3; the conditions table's level stribeck_2: the study's 3 machines there
    assert counts["identify"] == 3 * 3 + 3 + 2 * 3 + 3 * 3 + 2 * 3 * 2 + 3
    assert counts["predict_identified"] == 3 + 1 + 2 + 3 + 2 * 2 + 1 and counts["gap_table"] == 2
    assert "results/evidence/fleets/fleet101/identified/sys1.json" in plan
    # the virtual machines: benchmark and 8 starts on their 3 x 2 validation pairs (the twin
    # starts among them), from the default split's networks
    virtual = "results/evidence/reading/virtual"
    assert plan.count(f"output: {virtual}/benchmark/sys") == 6
    # and the 2 network variants, the 2 physics-aware ones and the twin of the parameter
    # network's reading, whose twin runs on the same 6 pairs
    assert plan.count(f"output: {virtual}/hotstart/") == 6 * 13
    assert plan.count(f"output: {virtual}/twin_param_network/sys") == 6
    assert plan.count(f"output: {virtual}/param_network/sys") == 3
    # the variants: a simulated set of 80 samples in 4 shards of the default set's 20, the
    # ensemble's second member; both from the default split, none at the virtual root
    assert "output: results/simulated/consistent_n80/shard3.npz" in plan
    assert "output: results/simulated/consistent_n80/shard4.npz" not in plan
    assert "output: results/models/network_consistent_n80.pt" in plan
    assert "output: results/models/network_consistent_seed1.pt" in plan
    assert f"output: {virtual}/predictions/burner_consistent_ensemble2.json" in plan
    assert f"{virtual}/models" not in plan and f"{virtual}/simulated" not in plan
    assert f"output: {virtual}/burner/sys3.csv" in plan
    # every delay of the range has its fit's rollout and its drive solver
    for d in range(5):
        assert f"rollout_d{d}_k10_play_lag.so" in plan
        assert f"drive_control_step_d{d}_rk2.so" in plan


def test_virtual_machines_are_a_valid_root_config(config):
    from hotstart.learning.virtual import machine_entry, virtual_root_config

    machine = PlantParams.from_config(config["systems"][2])
    assert PlantParams.from_config(machine_entry(machine, 3)) == machine
    cfg = virtual_root_config(config)
    validate(cfg, SCHEMA)
    n = config["evidence"]["reading"]["virtual_machines"]
    assert [m["id"] for m in cfg["systems"]] == list(range(1, n + 1))
    assert PlantParams.from_config(cfg["systems"][4]) == virtual_machine(config, 5)
    assert cfg["tasks"] == config["tasks"]


@pytest.mark.parametrize(
    ("tasks", "message"),
    [([1, 25], "'evidence/reading/virtual_tasks/1'"), ([1, 24], "the example task")],
)
def test_virtual_tasks_are_tasks_with_the_example_among_them(config_copy, tasks, message):
    config_copy["evidence"]["reading"]["virtual_tasks"] = tasks
    with pytest.raises(ConfigError, match=message):
        validate(config_copy, SCHEMA)


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda r: r["variants"].update(ensemble=0), "'evidence/reading/variants/ensemble'"),
        (lambda r: r["variants"].update(samples=[3100]), "'evidence/reading/variants/samples/0'"),
        (lambda r: r["variants"].update(samples=[500]), "'evidence/reading/variants/samples/0'"),
        (lambda r: r.update(chosen=["burner_consistent_n5000"]), "'evidence/reading/chosen/0'"),
    ],
)
def test_bad_variants_are_refused_naming_the_key(config_copy, mutate, key):
    mutate(config_copy["evidence"]["reading"])
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_the_ensemble_start_is_its_members_mean():
    from hotstart.study.reading import ensemble_document

    def doc(v: float) -> dict:
        return {"pairs": [{"system": 1, "task": 2, "p": [v, 2 * v], "theta_ref": [v]}]}

    out = ensemble_document([doc(1.0), doc(3.0)], "burner_consistent_ensemble2")
    assert out["pairs"][0]["p"] == [2.0, 4.0] and out["pairs"][0]["theta_ref"] == [2.0]
    assert out["members"] == 2 and out["method"] == "burner_consistent_ensemble2"
    other = {"pairs": [{"system": 1, "task": 3, "p": [0.0, 0.0], "theta_ref": [0.0]}]}
    with pytest.raises(ValueError, match="same pairs"):
        ensemble_document([doc(1.0), other], "x")


def test_virtual_summary_by_hand():
    from hotstart.study.reading import virtual_markdown, virtual_summary

    def run(iterations: int) -> dict:
        return {"converged": True, "iterations_to_converge": iterations, "budget": 10}

    pairs = [(1, 1), (2, 1)]
    benchmark = {p: run(4) for p in pairs}
    hot = {"true_model": {p: run(1) for p in pairs},
           "net": {(1, 1): run(2), (2, 1): run(4)}}

    def doc(p0: float) -> dict:
        return {"pairs": [{"system": s, "task": t, "p": [p0, 0, 0, 0], "theta_ref": [0.0, 0.0]}
                          for s, t in pairs]}

    predictions = {"true_model": doc(0.0), "net": doc(2.0)}
    summary = virtual_summary(benchmark, hot, predictions, "true_model", "net", 200, 1, 0.95)
    row = summary.set_index("method")
    assert row.loc["true_model", "saved"] == 75 and row.loc["net", "saved"] == 25
    assert row.loc["true_model", "minus_network"] == 50
    assert row.loc["net", "p_error"] == 1.0 and row.loc["true_model", "p_error"] == 0.0
    # a bootstrap over the two machines: the network saves 50% on one, 0% on the other
    assert row.loc["net", "saved_low"] == 0 and row.loc["net", "saved_high"] == 50
    assert "| net | 25 [0, 50] |  | 0 of 2 |" in virtual_markdown(summary, "net")


def virtual_rows(lows: dict[str, float]) -> pd.DataFrame:
    """A virtual validation table whose variants' paired differences have these lower ends."""
    return pd.DataFrame([{"method": m, "minus_network": low + 3, "minus_network_low": low,
                          "minus_network_high": low + 6, "interval": "bootstrap"}
                         for m, low in lows.items()])


def test_the_variant_rule_takes_every_candidate_whose_interval_is_above_zero():
    from hotstart.study.reading import variant_markdown, variant_pick

    summary = virtual_rows({"net": 0.0, "n3000": 18.0, "ensemble": 0.0, "param": 0.3,
                            "informed": -2.0})
    table = variant_pick(summary, ["param", "n3000", "ensemble", "informed"], "net")
    assert list(table["method"]) == ["param", "n3000", "ensemble", "informed"]  # their order
    assert list(table["pick"]) == [True, True, False, False]  # 0 is not above 0
    md = variant_markdown(table)
    assert "| param | 3.3 [0.3, 6.3] | yes |" in md and "| ensemble | 3.0 [0.0, 6.0] | no |" in md
    with pytest.raises(ValueError, match=r"no row for the candidates \['n10000'\]"):
        variant_pick(summary, ["n3000", "n10000"], "net")


def test_a_chosen_variant_list_that_is_not_the_pick_is_refused_naming_the_key():
    from hotstart.study.reading import check_variants

    check_variants(["a", "b"], ["a", "b"])
    for chosen in (["a"], ["a", "b", "c"], ["b", "a"], []):
        with pytest.raises(ValueError, match="'evidence/reading/chosen'"):
            check_variants(chosen, ["a", "b"])


def test_every_table_of_the_chosen_variants_waits_for_the_choice_rule(tmp_path):
    out = snakemake(copy_workflow(tmp_path), "-n", "results/table1_reading.csv", timeout=600)
    assert "rule variant_choice:" in out.stdout and "rule virtual_validation:" in out.stdout


def test_identify_job_writes_a_fit_of_the_smoke_study(smoke):
    out = snakemake(smoke, "results/identified/sys1.json", "--cores", "2", "--configfile",
                    "config/smoke.yaml")
    assert out.returncode == 0
    doc = json.loads((smoke / "results" / "identified" / "sys1.json").read_text())
    assert doc["system"] == 1 and doc["delay_ticks"] in range(5)
    assert set(doc["objective"]) == {str(d) for d in range(5)}
