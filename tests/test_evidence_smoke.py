"""The study and the whole evidence at smoke scale, in one call from an empty results/: every part
runs from empty, and each writes the rows and columns its axes of the config ask for."""

from __future__ import annotations

import itertools
import json

import pandas as pd
import pytest

from conftest import ROOT, chromium, copy_workflow, load_config, snakemake

pytestmark = pytest.mark.slow  # the study and its whole evidence, end to end

SMOKE = load_config("smoke.yaml")
EV = SMOKE["evidence"]
METRICS = {"iterations_saved", "initial_motion"}


@pytest.fixture(scope="module")
def evidence(tmp_path_factory):
    """``snakemake --cores 2 all evidence`` of the smoke config, from an empty results/."""
    root = copy_workflow(tmp_path_factory.mktemp("evidence"))
    snakemake(root, "all", "evidence", "--cores", "2", "--configfile", "config/smoke.yaml",
              timeout=3600)
    out = snakemake(root, "-n", "all", "evidence", "--configfile", "config/smoke.yaml")
    assert "Nothing to be done" in out.stdout + out.stderr  # one call made all of it
    return root / "results" / "evidence"


def csv(evidence, name: str) -> pd.DataFrame:
    table = pd.read_csv(evidence / name)
    assert len(table) > 0, name
    return table


def test_table1_over_the_splits(evidence):
    t = csv(evidence, "table1_splits.csv")
    assert set(t["split_seed"]) == set(EV["split_seeds"])
    assert {"direct", "burner", "oracle", "copy", "transfer"} <= set(t["method"])
    assert set(t["metric"]) == METRICS
    assert set(EV["fidelities"]) <= set(t.loc[t["method"] == "burner", "fidelity"])
    summary = (evidence / "table1_summary.md").read_text()
    assert "| Direct: iterations saved |" in summary


def test_the_precision_curve_the_fidelity_check_and_the_fraction_curve(evidence):
    curve = csv(evidence, "precision_curve.csv")
    segments = curve[curve["kind"] == "segment"]
    assert set(segments["lam"]) == set(EV["precision_lams"])
    fidelity = csv(evidence, "fidelity_summary.csv")
    assert set(fidelity["label"]) >= set(EV["fidelities"])
    assert set(fidelity["machines"]) == {EV["fidelity_machines"]}
    fraction = csv(evidence, "training_fraction.csv")
    assert set(fraction["tasks_per_system"]) == set(EV["fraction_tasks"])
    assert set(fraction["n_splits"]) == {EV["fraction_splits"]}
    hybrid = csv(evidence, "hybrid.csv")
    assert set(hybrid["metric"]) == METRICS


def test_who_earns_the_saving_over_splits_and_over_fleets(evidence):
    for name, over, n in (("credit.csv", "split", len(EV["split_seeds"])),
                          ("fleets_credit.csv", "fleet", len(EV["fleets"]["seeds"]))):
        credit = csv(evidence, name)
        assert set(credit["over"]) == {over} and set(credit["n"]) == {n}, name
    fleets = csv(evidence, "fleets_summary.csv")
    assert set(fleets["n_splits"]) == {len(EV["fleets"]["seeds"])}
    shift = csv(evidence, "prior_shift.csv")
    assert set(shift["setting"]) == {"default", *EV["priors"]}
    rule = csv(evidence, "rule_sensitivity.csv")
    grid = set(itertools.product(EV["rule_grid"]["nu_tolerance"],
                                 EV["rule_grid"]["cost_tolerance"]))
    assert set(zip(rule["nu_tolerance"], rule["cost_tolerance"], strict=True)) == grid
    for name in ("consistency_summary.md", "transient_summary.md", "burner_use.md"):
        assert (evidence / name).read_text().count("|") > 10, name


def test_how_hard_the_benchmark_is_and_the_calibration(evidence):
    bench = csv(evidence, "benchmark_difficulty.csv")
    assert list(dict.fromkeys(bench["setting"])) == EV["difficulty"]["benchmark"]
    every = bench[bench["system"] == "all"]
    assert set(every["pairs"]) == {3 * len(SMOKE["tasks"])}  # the study's machines, each task
    calibration = csv(evidence, "calibration.csv")
    assert list(calibration["setting"]) == EV["calibration"]["candidates"]
    assert calibration["pick"].sum() == 1
    calibrated = csv(evidence, "calibrated_summary.csv")
    assert set(calibrated["n_fleets"]) == {len(EV["calibration"]["fleet_seeds"])}
    along = csv(evidence, "difficulty_summary.csv")
    assert list(dict.fromkeys(along["level"])) == EV["difficulty"]["levels"]
    assert set(along["n_fleets"]) == {len(EV["difficulty"]["fleet_seeds"])}
    levels = csv(evidence, "unmodelled_levels.csv")
    candidates = EV["unmodelled"]["candidates"]
    assert list(levels["setting"]) == [n for names in candidates.values() for n in names]
    assert set(levels["pairs"]) == {3 * len(SMOKE["tasks"])}
    assert (levels.groupby("kind")["pick"].sum() == 2).all()  # two levels of each kind
    table = csv(evidence, "unmodelled.csv")
    unmodelled = EV["unmodelled"]
    assert list(dict.fromkeys(table["scope"])) == [f"{n}: machines" for n in unmodelled["chosen"]]
    assert set(table["method"]) == set(unmodelled["methods"])
    assert set(table["pairs"]) == {8}  # the default split's validation pairs
    misfit = csv(evidence, "unmodelled_misfit.csv")  # a row per validated machine of a level
    assert list(dict.fromkeys(misfit["scope"])) == [f"{n}: machines" for n in unmodelled["chosen"]]
    assert set(misfit["system"]) <= {1, 2, 3} and not misfit.duplicated(["scope", "system"]).any()
    assert (misfit["misfit_sigmas"] > 0).all()
    assert (misfit.groupby("scope")["pairs"].sum() == 8).all()
    assert (misfit["warned"] == (misfit["misfit_sigmas"] > 2)).all()


def test_reading_the_machine(evidence):
    reading = evidence / "reading"
    fits = csv(reading, "identification_summary.csv")
    machines = fits[fits["group"] == "machines"]
    assert set(machines["machines"].dropna()) == {3 * (1 + len(EV["fleets"]["seeds"]))}
    assert {"T_lag", "play", "m3", "delay_ticks"} <= set(fits["parameter"])
    for name, over, n in (("gap_splits.csv", "split", len(EV["split_seeds"])),
                          ("gap_fleets.csv", "fleet", len(EV["fleets"]["seeds"]))):
        gap = csv(reading, name)
        assert {"identified", "twin", "twin_no_alpha", "oracle_alpha", "true_model", "oracle",
                "burner/consistent"} <= set(gap["method"])
        assert set(gap["over"]) == {over} and set(gap["n"]) == {n}, name
    virtual = csv(reading, "virtual_validation.csv")
    assert set(virtual["machines"]) == {EV["reading"]["virtual_machines"]}
    assert {"identified", "true_model", "param_network", "twin_param_network",
            "burner_consistent_informed"} <= set(virtual["method"])
    choice = csv(reading, "variant_choice.csv")  # the smoke config's chosen is its pick
    assert list(choice.loc[choice["pick"], "method"]) == EV["reading"]["chosen"]
    twin_reading = json.loads((evidence / "reading" / "virtual" / "param_network" / "sys1.json")
                              .read_text())
    assert twin_reading["source"] == "param_network" and twin_reading["parameters"]
    twin = csv(reading, "twin.csv")
    settings = [f"{name}: {part}" for name in EV["reading"]["twin_settings"]
                for part in ("machines", "fleets")]
    assert list(dict.fromkeys(twin["scope"])) == ["default split", "fleets", "virtual", "splits",
                                                   *settings]
    assert set(twin[twin["scope"] == "splits"]["studies"]) == {len(EV["split_seeds"])}
    assert set(twin[twin["scope"] == "virtual"]["method"]) == {
        "true_model", "identified", "twin", "twin_no_alpha", "oracle_alpha"}
    default = set(twin[twin["scope"] == "default split"]["pairs"])
    assert set(twin[twin["scope"] == "fleets"]["pairs"]) == {
        len(EV["fleets"]["seeds"]) * n for n in default}  # a fleet splits as the study does
    fleet_data = csv(reading, "fleet_data.csv")
    assert set(fleet_data["setting"]) == {"default", *EV["reading"]["fleet_data"]["priors"]}
    fraction = csv(reading, "consistent_fraction.csv")
    assert set(fraction["tasks_per_system"]) == set(EV["fraction_tasks"])
    wrong = csv(reading, "wrong_priors.csv")  # 4 starts at each of the default and 2 priors
    priors = EV["reading"]["fleet_data"]["priors"]
    assert list(wrong["setting"]) == [n for n in ("default", *priors) for _ in range(4)]
    assert set(wrong["method"]) >= {"param_network", *[f"param_network-{p}" for p in priors]}
    assert wrong["pairs"].eq(8).all() and wrong["saved"].between(-1000, 100).all()
    assert wrong.loc[wrong["setting"] == "delay1", "delay_ticks"].eq(1).all()
    own = wrong[wrong["method"] == wrong["identified"]]
    assert len(own) == 3 and own["minus_identified"].eq(0).all()
    repeats = csv(reading, "repeats.csv")  # every start in every scope of every setting
    rep = EV["reading"]["repeats"]
    ks = [f"identified_k{k}" for k in rep["k"]]
    assert list(dict.fromkeys(repeats["scope"])) == [
        f"{name}: {part}" for name in rep["settings"] for part in ("machines", "fleets")]
    for _, block in repeats.groupby("scope"):
        assert list(block["method"]) == ["true_model", "identified", *ks, "twin", "oracle"]
    fits = csv(reading, "repeats_fits.csv")  # one run weighs by the rounding, k by their spread
    one, more = fits[fits["fit"] == "identified"], fits[fits["fit"].isin(ks)]
    assert one["repeats"].eq(1).all() and one["spread_std"].eq(0).all()
    assert more["repeats"].isin(rep["k"]).all() and (more["spread_std"] > 0).all()
    assert (more["noise_std"] > one["noise_std"].iloc[0]).all()  # the machines vary
    cond = csv(reading, "conditions.csv")  # each start under each condition
    spec = EV["reading"]["conditions"]
    assert list(dict.fromkeys(cond["condition"])) == ["today", *spec["settings"]]
    for _, block in cond.groupby("condition"):
        assert list(block["method"]) == spec["methods"]
    fleets = cond.set_index("condition")["fleets"]
    assert fleets["today"].eq(len(EV["fleets"]["seeds"])).all()
    assert fleets["all_x1.3"].eq(len(EV["calibration"]["fleet_seeds"])).all()
    assert fleets["stribeck_2"].eq(0).all()  # the smoke config's levels have no fleets
    for ref in spec["references"]:
        assert cond.loc[cond["method"] == ref, f"minus_{ref}_machines"].eq(0).all()


def test_every_figure_of_the_evidence_is_drawn(evidence):
    for name in ("table1_intervals", "precision_curve", "training_fraction", "prior_shift",
                 "fleets_intervals", "difficulty_savings", "reading/gap", "reading/conditions"):
        assert (evidence / f"{name}.png").stat().st_size > 10_000, name


def test_the_findings_table(evidence):
    table = csv(evidence, "findings.csv")
    gap = csv(evidence, "reading/gap_splits.csv")
    row = gap[(gap["kind"] == "saving") & (gap["method"] == "identified")
              & (gap["metric"] == "iterations_saved") & (gap["system"] == "average")].iloc[0]
    mine = table[table["method"] == "identified"].iloc[0]
    assert mine["splits_mean"] == pytest.approx(row["mean"], abs=1e-4)
    assert mine["splits"] == len(EV["split_seeds"])
    conditions = csv(evidence, "reading/conditions.csv")
    today = conditions[(conditions["condition"] == "today")
                       & (conditions["method"] == "identified")].iloc[0]
    assert mine["fleets_mean"] == pytest.approx(today["fleets_mean"], abs=1e-4)
    # the paper's two approaches come from Table I over the splits, with the paper's values
    paper = table.set_index("method").loc[["direct", "burner"], "paper"]
    assert list(paper) == [21, 44]


@pytest.mark.browser
def test_report_opens_with_the_findings_in_headless_chromium(evidence, tmp_path):
    """With the evidence built, the report's opening page shows the findings table, the gap
    figure and the difficulty figure (drawn, not a broken image), each with its caption, before
    Table I."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as ec
    from selenium.webdriver.support.ui import WebDriverWait

    root = evidence.parents[1]
    report = tmp_path / "report.html"
    snakemake(root, "all", "evidence", "--report", str(report), "--configfile",
              "config/smoke.yaml", timeout=1200)
    gap = csv(evidence, "reading/gap_splits.csv")
    row = gap[(gap["kind"] == "saving") & (gap["method"] == "twin")
              & (gap["metric"] == "iterations_saved") & (gap["system"] == "average")].iloc[0]
    cell = f"{row['mean']:.0f} [{row['ci_low']:.0f}, {row['ci_high']:.0f}]"
    captions = [" ".join((ROOT / "workflow" / "report" / name).read_text().split()[:8])
                for name in ("gap_figure.rst", "difficulty_savings.rst")]
    with chromium(tmp_path / "chrome") as driver:
        driver.get(report.as_uri())
        WebDriverWait(driver, 30).until(ec.presence_of_element_located(
            (By.XPATH, "//td[text()='Direct: iterations saved']")))
        opening = " ".join(driver.find_element(By.TAG_NAME, "body").text.split())
        images = driver.find_elements(By.XPATH, "//img[starts-with(@src, 'data:image/png')]")
        widths = [driver.execute_script("return arguments[0].naturalWidth", i) for i in images]
    title = "The finding: ILC iterations saved by each start"
    assert title in opening, opening[:2000]
    assert f"alpha included burner run, structure {cell}" in opening, opening[:3000]
    assert len(widths) == 2 and min(widths) > 0, widths
    for words in captions:
        assert words in opening, words
    assert opening.index(title) < opening.index(captions[0]) < opening.index(
        "Direct: iterations saved")
