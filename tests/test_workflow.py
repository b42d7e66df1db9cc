"""The Snakemake workflow: the plan of the paper study and the smoke study end to end."""

import json
import re
import shutil
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import pytest

from conftest import ROOT, chromium, copy_workflow, load_config, snakemake

RUN_SCHEMA = json.loads((ROOT / "workflow" / "schemas" / "run.schema.json").read_text())


def job_counts(text: str) -> dict[str, int]:
    """Job counts from the 'Job stats' table Snakemake prints."""
    table = text.split("Job stats:", 1)[1]
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}


def test_dry_run_plans_one_job_per_pair(tmp_path):
    root = copy_workflow(tmp_path)
    plan = snakemake(root, "-n", "--cores", "2").stdout
    counts = job_counts(plan)
    assert counts["benchmark_ilc"] == 72
    # An ILC job runs under the interpreter that runs Snakemake (as a script: job would).
    python = re.search(r"Shell command: (\S+) workflow/scripts/benchmark_ilc\.py --pair", plan)
    assert python and Path(python[1]).is_absolute() and Path(python[1]).exists(), plan[-2000:]
    # direct, burner, mean, copy, oracle, identified and twin
    assert counts["hotstart_ilc"] == 58 * 7
    # control (RK4 x1 and x2), correction, and the drive-aware step of each delay the fit tries
    assert counts["build_solver"] == 3 + 5
    assert counts["simulate"] == 4 and counts["predict"] == 5 + 1  # and the twin's start
    # the fleet's structure and the simulator's, and the fit's at each of its 5 delays
    assert counts["build_rollout"] == 2 + 5 and counts["build_sensitivity"] == 5
    assert counts["identify"] == 3 and counts["predict_identified"] == 1
    assert counts["twin_ilc"] == 72  # every pair's twin: the starts are shared by the splits
    for rule in ("benchmark_dataset", "split", "train_forest", "train_network", "table1"):
        assert counts[rule] == 1


def test_smoke_study_outputs(smoke):
    config = load_config("smoke.yaml")
    runs = sorted((smoke / "results" / "benchmark").glob("sys*/task*.json"))
    assert len(runs) == 3 * 4
    records = [json.loads(p.read_text()) for p in runs]
    for rec in records:
        jsonschema.validate(rec, RUN_SCHEMA)
        assert rec["n_iterations"] == config["ilc"]["iterations"] and not rec["failed"]
    first_nu = np.array([max(r["nu"][0]) for r in records])
    assert (first_nu > config["ilc"]["nu_tolerance"]).mean() > 0.5  # the benchmark violates
    table = pd.read_csv(smoke / "results" / "benchmark" / "dataset.csv")
    assert len(table) == 12 and set(table["system"]) == {1, 2, 3}
    assert list(table["task"].unique()) == [1, 2, 3, 4]
    assert table["converged"].all()  # reported, not targeted: a failure here is a finding
    assert table["iterations_to_converge"].between(1, config["ilc"]["iterations"]).all()
    assert np.isfinite(table[["p1", "p2", "p3", "p4", "initial_motion"]].to_numpy()).all()
    refs = np.load(smoke / "results" / "benchmark" / "theta_ref.npz")
    keys = [f"sys{s}_task{t:02d}" for s in (1, 2, 3) for t in (1, 2, 3, 4)]
    assert sorted(refs.files) == sorted(keys)
    assert refs["sys1_task02"].shape == (150,)
    for name in ("fig3_input_parametrization", "fig5_tasks", "fig6_benchmark_ilc",
                 "fig7_network", "fig8_hotstart", "network_loss"):
        for ext in ("png", "pdf"):
            assert (smoke / "results" / "figures" / f"{name}.{ext}").stat().st_size > 10_000
    assert list((smoke / "results" / "logs" / "benchmark_ilc").glob("*.log"))
    assert list((smoke / "results" / "benchmarks" / "benchmark_ilc").glob("*.tsv"))


def test_smoke_table1_and_diagnostics(smoke):
    split = json.loads((smoke / "results" / "split.json").read_text())
    assert len(split["train"]) == 4 and len(split["validation"]) == 8
    table = pd.read_csv(smoke / "results" / "table1.csv", dtype={"system": str})
    assert set(table["method"]) == {"direct", "burner", "mean", "copy", "oracle", "identified",
                                    "twin"}
    assert set(table["metric"]) == {"iterations_saved", "initial_motion"}
    assert set(table["system"]) == {"1", "2", "3", "average", "pooled"}
    assert len(table) == 7 * 2 * 5
    assert np.isfinite(table["value"]).all()
    assert table.loc[table["system"] == "pooled", "n_pairs"].eq(8).all()
    assert table.loc[table["system"] == "1", "n_pairs"].eq(4).all()  # system 1 is all validation
    paper = table[table["method"].isin(["direct", "burner"])
                  & table["system"].isin(["1", "2", "3", "average"])]
    assert paper["paper"].notna().all()
    assert "Burner-run" in (smoke / "results" / "table1.md").read_text()
    diag = pd.read_csv(smoke / "results" / "predictions.csv")
    assert len(diag) == 8 * 8  # the benchmark initialization and the seven methods
    assert set(diag["method"]) == {"benchmark", "direct", "burner", "mean", "copy", "oracle",
                                   "identified", "twin"}
    assert np.isfinite(diag[["p_error", "theta_ref_rmse", "first_max_nu"]].to_numpy()).all()
    for method in ("direct", "burner", "mean", "copy", "oracle", "identified", "twin"):
        runs = sorted((smoke / "results" / "hotstart" / method).glob("sys*/task*.json"))
        assert len(runs) == 8
        rec = json.loads(runs[0].read_text())
        jsonschema.validate(rec, RUN_SCHEMA)
        assert rec["method"] == method
    metrics = json.loads((smoke / "results" / "models" / "network_approximate.json").read_text())
    assert metrics["real_train"] == 4 and metrics["simulated_holdout"] == 4


def test_rerunning_one_pair_gives_identical_bytes(smoke):
    target = "results/benchmark/sys2/task03.json"
    before = (smoke / target).read_bytes()
    out = snakemake(smoke, "--cores", "1", "--configfile", "config/smoke.yaml", "--force", target)
    assert job_counts(out.stdout + out.stderr) == {"benchmark_ilc": 1, "total": 1}
    assert (smoke / target).read_bytes() == before


def test_a_local_run_schedules_once_per_finished_job(smoke, tmp_path):
    """Locally the workflow runs without Snakemake's job rate limiter (rules/scheduling.smk):
    one scheduling round per finished job, where the limiter's re-evaluation timers add rounds
    that grow with the jobs finished (benchmarks/scheduler_rounds.py)."""
    root = tmp_path / "study"
    shutil.copytree(smoke, root, symlinks=True)
    targets = [str(p.relative_to(root)) for p in sorted((root / "results" / "benchmark").glob(
        "sys*/task*.json"))]
    out = snakemake(root, *targets, "--cores", "2", "--verbose", "--configfile",
                    "config/smoke.yaml", "--forcerun", "benchmark_ilc")
    jobs = job_counts(out.stdout + out.stderr)["total"]
    rounds = (out.stdout + out.stderr).count("Ready jobs")
    assert jobs == len(targets) == 12
    assert rounds <= jobs + 2, f"{rounds} scheduling rounds for {jobs} jobs"


FIGURE_RULES = {"fig3_input_parametrization", "fig5_tasks", "fig6_benchmark_ilc", "fig7_network",
                "fig8_hotstart", "network_loss"}


def planned_jobs(root: Path) -> dict[str, int]:
    out = snakemake(root, "-n", "--configfile", "config/smoke.yaml")
    text = out.stdout + out.stderr
    return {} if "Nothing to be done" in text else job_counts(text)


def test_a_copied_study_plans_no_job(smoke, tmp_path):
    copy = tmp_path / "moved"
    shutil.copytree(smoke, copy, symlinks=True)  # copy2: the times are kept, as `cp -a` does
    assert planned_jobs(copy) == {}


def test_restyling_a_figure_plans_figure_jobs_only(smoke, tmp_path):
    copy = tmp_path / "restyled"
    shutil.copytree(smoke, copy, symlinks=True)
    figures = copy / "workflow" / "scripts" / "hotstart" / "study" / "figures.py"
    figures.write_text(figures.read_text() + "\n# a restyle\n")
    jobs = planned_jobs(copy)
    assert set(jobs) - {"all", "total"} == FIGURE_RULES, jobs


def test_the_sweeps_default_split_is_table1(smoke):
    """The evidence table of the default split holds the same Table I rows as table1."""
    main = pd.read_csv(smoke / "results" / "table1.csv", dtype={"system": str})
    sweep = pd.read_csv(smoke / "results" / "table1_evidence.csv", dtype={"system": str})
    # the three simulator fidelities, and the consistent network trained on its simulated set alone
    assert set(sweep["fidelity"].dropna()) == {
        "approximate", "plant", "consistent", "consistent_sim_only"}
    assert set(sweep.loc[sweep["fidelity"] == "consistent_sim_only", "method"]) == {"burner"}
    keys = ["method", "metric", "system"]
    for method in ("direct", "copy", "oracle"):
        mine = sweep[sweep["method"] == method].set_index(keys)
        theirs = main[main["method"] == method].set_index(keys)
        pd.testing.assert_frame_equal(mine[theirs.columns], theirs, check_like=True)
    burner = sweep[(sweep["method"] == "burner") & (sweep["fidelity"] == "approximate")]
    pd.testing.assert_series_equal(burner.set_index(keys)["value"],
                                   main[main["method"] == "burner"].set_index(keys)["value"])


def test_oracle_repeats_the_benchmarks_last_experiment(smoke):
    bench = json.loads((smoke / "results/benchmark/sys1/task02.json").read_text())
    oracle = json.loads((smoke / "results/hotstart/oracle/sys1/task02.json").read_text())
    for key in ("theta", "x_slider", "tau", "tau_ff", "theta_ref"):
        assert oracle[key][0] == bench[key][-1], key
    assert oracle["nu"][0] == bench["nu"][-1]


def test_copy_predictions_name_their_donors(smoke):
    doc = json.loads((smoke / "results" / "predictions" / "copy.json").read_text())
    split = json.loads((smoke / "results" / "split.json").read_text())
    train = {(d["system"], d["task"]) for d in split["train"]}
    for entry in doc["pairs"]:
        assert (entry["donor"]["system"], entry["donor"]["task"]) in train


FLEETS = 2  # the smoke config's generated fleets: study roots of their own, solvers shared
# the benchmark-difficulty table's settings (the smoke config's evidence/difficulty/benchmark:
# base, all_x1.3, rig_variation): study roots, benchmark runs only
SETTINGS = 3
NEUTRAL = 1  # of them, base leaves the machines as they are: its root is results/ itself
# Table I at other difficulties (the smoke config): the calibrated setting all_x1.3 is a study
# of the config's machines (HARD) with generated fleets 101 and 102 (HARD_FLEETS); its levels
# base (results/ and evidence/fleets themselves) and all_x1.3 add nothing more.
HARD, HARD_FLEETS = 1, 2
# the machines the simulator cannot be (the smoke config's evidence/unmodelled/candidates): two
# strengths of each of 4 kinds, benchmark runs only, each kind a rollout of its own
UNMODELLED = 8
# the starts of the unmodelled table (smoke: identified and twin) on the study's machines at each
# chosen level (smoke: all 8 candidates; no fleets)
UNMODELLED_STARTS = 2
# repeated burner runs (the smoke config's evidence/reading/repeats: k = 2 at rig_variation): the
# setting's study of the config's machines (benchmark runs already a SETTINGS root) and its
# generated fleet 101; five starts (true_model, identified, identified_k2, twin, oracle)
REPEAT_ROOTS, REPEAT_STARTS = 2, 5
# the conditions table (smoke: today, all_x1.3 and the level stribeck_2 without fleets): its
# starts burner_consistent, burner_sim_only and true_model are new at stribeck_2 (identified and
# twin run there for the unmodelled table; every start runs at the other roots already)
CONDITION_LEVEL_STARTS = 3
EVIDENCE_JOBS = {  # the smoke config: 2 split seeds, fractions 1, 2, 3 tasks, lam 0 and 0.5
    "study_table": 6 + FLEETS + HARD + HARD_FLEETS,
    "train_forest": 6 + FLEETS + HARD + HARD_FLEETS,
    # 10 methods of Table I over splits on the hard study, 9 on each fleet
    # 5 on the virtual set; the fleet's data: 2 starts per split and fleet, 3 per prior
    # and the consistent network of each fraction study
    # + the twin starts (twin, twin_no_alpha, oracle_alpha) of each root: the study's, each
    # fleet's, the virtual set's and the twin setting's (all_x1.3: HARD and its fleets)
    # + the twin at each level; the wrong-prior table's 80-sample networks at 3 priors
    "predict": 38 + 9 * FLEETS + 10 * HARD + 9 * HARD_FLEETS + 5 + 2 * (2 + FLEETS) + 3 * 2 + 4
    + 3 * (1 + FLEETS + 1 + HARD + HARD_FLEETS) + UNMODELLED + 3 + 3 * REPEAT_ROOTS
    + CONDITION_LEVEL_STARTS,
    # 6 priors, each fleet's two fidelities, the hard study's three
    # + 80 samples, and 80 under each of fleet_data's 2 priors (the wrong-prior table)
    "simulate": 6 + 6 * 2 + 2 * 2 * (FLEETS + HARD_FLEETS) + 3 * 2 * HARD + 4 + 2 * 4,
    # + the consistent network of each fraction study (2 splits x fractions 1 and 3)
    # + the 80-sample network under each of fleet_data's 2 priors
    # + the conditions table's consistent network at stribeck_2
    "train_network": 10 + 6 + 2 * (FLEETS + HARD_FLEETS) + 3 * HARD + 1 + 4 + 2 + 1,
    # + 2 priors of fleet_data, the conditions table's at stribeck_2
    "train_network_sim_only": 1 + FLEETS + HARD + HARD_FLEETS + 2 + 1,
    "benchmark_ilc": 12 * (1 + FLEETS + SETTINGS - NEUTRAL + HARD_FLEETS + UNMODELLED) + 6 + 12,
    "burner_run": 3 * (1 + FLEETS + HARD + HARD_FLEETS + UNMODELLED) + 3 + 3 * REPEAT_ROOTS,
    "burner_repeat": 3 * REPEAT_ROOTS, "repeats_table": 1,
    # the fleet file of each setting's root: results/fleet.yaml for base
    "benchmark_dataset": 1 + FLEETS + SETTINGS - NEUTRAL + HARD_FLEETS + UNMODELLED + 1,
    "fleet": SETTINGS + UNMODELLED, "unmodelled_levels": 1,
    "benchmark_difficulty": 1, "calibration": 1, "calibrated_summary": 1,
    "difficulty_summary": 1, "fig_difficulty": 1,
    "table1_splits": 1, "precision_curve": 1, "training_fraction": 1, "fidelity_labels": 1,
    "fig_table1_intervals": 1, "fig_precision_curve": 1, "fig_training_fraction": 1,
    # drive solvers and rollouts of delays 1, 2, 3; the difficulty's rollout of a disturbed
    # machine (rig_variation); the identification's drive solvers of delays 0 and 4 and its 5
    # rollouts without the encoder (delays 0-4); a rollout of each unmodelled kind
    "build_solver": 3 + 3 + 2, "build_rollout": 2 + 2 + 1 + 5 + 4,
    "build_sensitivity": 5,  # the identification's exact sensitivities, a delay each (0-4)
    "hybrid_predict": 6, "hybrid_table": 1,
    "consistency": 1, "rule_sensitivity": 1, "burner_use": 1, "credit_splits": 1,
    "prior_shift": 1, "fig_prior_shift": 1, "fleets_summary": 1, "credit_fleets": 1,
    "fig_fleets": 1,
    # the reading evidence: a fit per machine of the study, of each fleet and of the 3 virtual
    # machines (their root), the gap tables' studies (the splits' and the fleets'), the virtual
    # validation set's 3 burner runs and benchmark runs of its 3 x 2 pairs
    # machines' fits at the twin setting all_x1.3 (evidence/reading/twin_settings: HARD and its
    # fleets); the twin's runs on every pair of each root (the virtual set's 6 validation pairs)
    # + the repeats' roots: identified and identified_k2 on each machine
    "identify": 3 * (1 + FLEETS) + 3 + 3 * 2 + 3 * (HARD + HARD_FLEETS + UNMODELLED)
    + 2 * 3 * REPEAT_ROOTS,
    "predict_identified": 1 + FLEETS + 1 + 2 + HARD + HARD_FLEETS + UNMODELLED + 2 * REPEAT_ROOTS,
    # + the twin of the parameter network's reading on the virtual set's 6 validation pairs
    "twin_ilc": 12 * (1 + FLEETS + HARD + HARD_FLEETS + UNMODELLED + REPEAT_ROOTS) + 6 + 6,
    "twin_table": 1,
    "param_network_reading": 3, "predict_twin_reading": 1,
    "unmodelled_table": 1, "unmodelled_misfit": 1, "conditions_table": 1, "fig_conditions": 1,
    "identification_summary": 1, "reading_study_table": 2 + FLEETS, "gap_table": 2,
    "virtual_validation": 1, "variant_choice": 1,
    # the network variants of the virtual validation (smoke: 80 samples, an ensemble of 2)
    "train_network_member": 1, "predict_ensemble": 1,
    # the fleet's data: the network at weight 100 and fine-tuned in each split and fleet, and
    # under each of the 2 priors of fleet_data/priors on the default split (also identified
    # under them, on the study's 3 machines); weight 0 and today's 10 are networks already
    "train_network_weighted": 2 + FLEETS + 2, "fine_tune_network": 2 + FLEETS + 2,
    "fleet_data": 1, "consistent_fraction": 1, "wrong_priors": 1,
    # the physics-aware variants on the virtual validation set (the default split's; not chosen
    # in smoke): the physics head, the informed network with a fit of each simulated machine;
    # the physics head under each of fleet_data's 2 priors, on the study's machines at all 3
    "train_param_network": 1 + 2, "predict_param_network": 1 + 3, "identify_simulated": 2,
    "train_network_informed": 1, "predict_informed": 1, "fig_gap": 1,
}


def test_dry_run_of_evidence_plans_every_piece(tmp_path):
    root = copy_workflow(tmp_path)
    out = snakemake(root, "-n", "evidence", "--configfile", "config/smoke.yaml")
    counts = job_counts(out.stdout)
    for rule, n in EVIDENCE_JOBS.items():
        assert counts[rule] == n, (rule, counts)
    # 2 splits x 8 validation pairs x 6 split methods (direct, copy, 3 burner-run fidelities,
    # transfer), the fraction studies' direct and burner runs (2 splits x (10 + 6) pairs x 2),
    # the segment and the mean (8 each), the 4 shared methods (oracle, drive_model, true_model,
    # burner_sim_only) on the 10 pairs validated in some split, the hybrid starts of the
    # diagnosis (3 methods x 2 parts x 8 pairs), the prior sweep (6 priors x 2 starts x 8) and
    # each fleet's 8 validation pairs x 9 methods; the hard study's and its fleets' 8 pairs;
    # identified on the 10 pairs validated in some split and on each fleet's 8; 13 starts on
    # the virtual validation set's 6 pairs; the fleet's data: weight 100 and fine-tuned on
    # each split's and fleet's 8, and under each of 2 priors 4 starts (weights 0 and 100,
    # fine-tuned, identified) on the default split's 8; the consistent network on the fraction
    # studies' (2 splits x (10 + 6)), and burner_sim_only then on all 12 pairs.
    # The twin table: twin, twin_no_alpha and oracle_alpha on the 10 pairs validated in some
    # split, each fleet's 8 and the virtual set's 6 (a part of its 13 starts), and with
    # identified on the twin setting's 8 pairs of the study's machines and of each of its fleets;
    # the unmodelled table's starts on the 8 pairs of the study's machines at each level; the
    # wrong-prior table's 80-sample network and the physics head at 3 priors on the default 8.
    # The repeats table: its 5 starts on the 8 validation pairs of each of its 2 roots. The
    # conditions table: 3 starts new on the 8 pairs of the study's machines at stribeck_2.
    assert counts["hotstart_ilc"] == (96 + 64 + 16 + 40 + 48 + 96 + 72 * FLEETS
                                      + 8 * (10 * HARD + 9 * HARD_FLEETS) + 10 + 8 * FLEETS
                                      + 13 * 6 + 2 * 8 * (2 + FLEETS) + 2 * 4 * 8 + 32 + 2
                                      + 3 * (10 + 8 * FLEETS) + 4 * 8 * (HARD + HARD_FLEETS)
                                      + UNMODELLED_STARTS * 8 * UNMODELLED + 6 * 8
                                      + REPEAT_STARTS * 8 * REPEAT_ROOTS
                                      + CONDITION_LEVEL_STARTS * 8)
    plan = out.stdout
    assert "results/evidence/fleets/fleet101/benchmark/sys1/task01.json" in plan
    assert "results/evidence/fleets/fleet102/solvers" not in plan  # the fleets share the solvers


@pytest.mark.browser
def test_report_shows_table1_in_headless_chromium(smoke, tmp_path):
    """The HTML report opens on the study's description with Table I's values and every
    result's caption on the page, and shows Table I itself, not only a file to download."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as ec
    from selenium.webdriver.support.ui import WebDriverWait

    report = tmp_path / "report.html"
    snakemake(smoke, "--report", str(report), "--configfile", "config/smoke.yaml")
    table = pd.read_csv(smoke / "results" / "table1.csv", dtype={"system": str})
    cell = table[(table.method == "direct") & (table.metric == "iterations_saved")
                 & (table.system == "1")].iloc[0]
    expected = f"{cell['value']:.0f}% ({cell['paper']:.0f}%)"
    captions = {path.stem: " ".join(path.read_text().split()[:6])
                for path in (ROOT / "workflow" / "report").glob("fig*.rst")}
    with chromium(tmp_path / "chrome") as driver:
        driver.get(report.as_uri())
        wait = WebDriverWait(driver, 30)
        wait.until(ec.presence_of_element_located(
            (By.XPATH, "//td[text()='Direct: iterations saved']")))
        opening = driver.find_element(By.TAG_NAME, "body").text
        wait.until(ec.element_to_be_clickable((By.XPATH, "//span[text()='Table I']"))).click()
        row = wait.until(ec.presence_of_element_located(
            (By.XPATH, "//td[text()='results/table1.html']/..")))
        row.find_element(By.XPATH, ".//a[@iconname='eye']").click()
        frame = wait.until(ec.presence_of_element_located((By.TAG_NAME, "iframe")))
        driver.switch_to.frame(frame)
        text = wait.until(ec.presence_of_element_located((By.TAG_NAME, "table"))).text
    assert "Direct: iterations saved" in text and expected in text, text
    assert "Direct: iterations saved" in opening and expected in opening, opening[:2000]
    for name in ("fig3_input_parametrization", "fig5_tasks", "fig6_benchmark_ilc",
                 "fig7_network", "fig8_hotstart", "network_loss"):
        assert f"{name}.png" in opening, name
    for stem, words in captions.items():
        assert words in " ".join(opening.split()), (stem, words)
