"""A generated fleet: drawn machines, validated like written ones, and a study of any size."""

import copy
import subprocess

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import ROOT, copy_workflow, load_config, snakemake
from hotstart.study.config import ConfigError, validate
from hotstart.study.fleet import PARTS, draw_fleet, fleet_document
from hotstart.study.table1 import markdown, table1

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def fleet_config(machines, **split) -> dict:
    config = load_config()
    config["fleet"]["machines"] = machines
    config["split"].update(split)
    return config


def test_fleet_draws_each_parameter_within_its_range_and_is_reproducible():
    config = fleet_config(40)
    systems = draw_fleet(config)
    assert [s["id"] for s in systems] == list(range(1, 41))
    dist = config["fleet"]["distribution"]
    for part, keys in PARTS.items():
        for key in keys:
            lo, hi = dist[part][key]
            values = np.array([s[part][key] for s in systems], dtype=float)
            assert values.min() >= lo - 1e-4 * abs(lo) and values.max() <= hi + 1e-4 * abs(hi), \
                (part, key)
            if hi > lo:  # a range is really drawn from, not pinned to one end
                assert np.ptp(values) > 0.8 * (hi - lo), (part, key)
    assert all(s["pid"] == config["simulator"]["pid"] for s in systems)
    assert draw_fleet(copy.deepcopy(config)) == systems
    # machine i has its own stream: a smaller fleet is a prefix of a larger one
    assert draw_fleet(fleet_config(5)) == systems[:5]
    other = fleet_config(5)
    other["fleet"]["seed"] = 7
    assert draw_fleet(other) != systems[:5]


def test_generated_machines_are_validated_like_written_ones():
    config = fleet_config(12, train_systems=[2, 3, 4, 5, 6, 7, 8])
    validate(config, SCHEMA)  # builds the systems in place
    assert len(config["systems"]) == 12
    doc = fleet_document(config)
    assert doc["source"] == "generated" and doc["machines"] == 12
    assert doc["systems"] == config["systems"]
    # a distribution that draws machines the plant cannot integrate fails, naming the key
    config = fleet_config(3)
    config["fleet"]["distribution"]["drive"]["T_lag"] = [1e-6, 2e-6]
    with pytest.raises(ConfigError, match="'systems/0/drive/T_lag'"):
        validate(config, SCHEMA)


@pytest.mark.parametrize("machines", [0, -3, 2.5, "3", True])
def test_bad_machine_count_is_refused_naming_the_key(machines):
    config = fleet_config(machines)
    with pytest.raises(ConfigError, match="'fleet/machines'"):
        validate(config, SCHEMA)


def test_bad_distribution_is_refused_naming_the_key():
    config = fleet_config(3)
    config["fleet"]["distribution"]["play"]["width"] = [5e-3, 2e-3]
    with pytest.raises(ConfigError, match="'fleet/distribution/play/width'"):
        validate(config, SCHEMA)
    config = fleet_config(3)
    config["fleet"]["distribution"]["mechanics"].pop("m3")
    with pytest.raises(ConfigError, match="'fleet/distribution/mechanics'"):
        validate(config, SCHEMA)
    config = fleet_config(3)
    config["fleet"]["distribution"]["encoder"]["cpr"] = [8192.5, 9000]
    with pytest.raises(ConfigError, match="'fleet/distribution/encoder/cpr/0'"):
        validate(config, SCHEMA)


def test_unknown_training_system_of_a_fleet_is_refused():
    config = fleet_config(5, train_systems=[2, 6])
    with pytest.raises(ConfigError, match="'split/train_systems/1'"):
        validate(config, SCHEMA)


def test_snakemake_refuses_a_bad_count_before_any_job(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"fleet": {"machines": 0}}))
    out = subprocess.run(["snakemake", "-n", "--configfile", str(bad)], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode != 0
    assert "instance['fleet']['machines']" in out.stdout + out.stderr  # Snakemake's schema check
    assert "Building DAG" not in out.stdout + out.stderr


def _record(iterations: int, converged: bool = True) -> dict:
    x = np.linspace(0, 1, 5)
    return {"iterations_to_converge": iterations if converged else None, "converged": converged,
            "budget": 10, "n_iterations": 10, "x_slider": [list(x + 0.1)] + [list(x)] * 9}


def test_table1_paper_values_only_beside_the_papers_machines_and_columns_of_a_big_fleet():
    pairs = [(s, t) for s in range(1, 9) for t in (1, 2)]
    bench = {p: _record(8) for p in pairs}
    hot = {"burner": {p: _record(4) for p in pairs}}
    paper = table1(bench, hot)
    assert paper.query("system == '1'")["paper"].notna().all()
    generated = table1(bench, hot, paper=False)
    assert generated["paper"].isna().all()
    assert set(generated["system"]) == {*(str(s) for s in range(1, 9)), "average", "pooled"}
    md = markdown(generated, 0)
    assert "Sys. 1" not in md and "| Average | Pooled |" in md
    assert "(50%)" not in md and "brackets" not in md and "8 systems" in md
    small = table1({p: bench[p] for p in pairs[:6]}, {"burner": {p: hot["burner"][p]
                                                                 for p in pairs[:6]}})
    assert "Sys. 3" in markdown(small, 0) and "(64%)" in markdown(small, 0)


@pytest.fixture(scope="module")
def fleet_study(tmp_path_factory):
    """The smoke study's shape on a generated fleet of 7 machines (more than Table I's 6
    columns), 2 tasks: systems 2..5 train, 1, 6 and 7 are held out."""
    work = copy_workflow(tmp_path_factory.mktemp("fleet"))
    cfg = work / "config" / "fleet7.yaml"
    cfg.write_text(yaml.safe_dump({
        "fleet": {"machines": 7},
        "tasks": [{"x_min": 0.0745, "k_left": 48, "k_right": 48},
                  {"x_min": 0.080, "k_left": 44, "k_right": 52}],
        "split": {"train_systems": [2, 3, 4, 5], "tasks_per_system": 1},
        "hotstart": {"methods": ["direct", "burner", "copy"]},
        "evidence": {"split_seeds": [2022], "precision_lams": [0.0], "fraction_tasks": [1],
                     "fraction_splits": 1, "fidelity_machines": 1}}))
    out = snakemake(work, "all", "--configfile", "config/smoke.yaml", str(cfg.relative_to(work)),
                    timeout=1500)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return work


def test_a_generated_fleet_runs_end_to_end(fleet_study):
    results = fleet_study / "results"
    fleet = yaml.safe_load((results / "fleet.yaml").read_text())
    assert fleet["source"] == "generated" and len(fleet["systems"]) == 7
    assert {s["id"] for s in fleet["systems"]} == set(range(1, 8))
    assert len(list((results / "benchmark").glob("sys*/task*.json"))) == 14
    table = pd.read_csv(results / "table1.csv", dtype={"system": str})
    assert set(table["system"]) == {*(str(s) for s in range(1, 8)), "average", "pooled"}
    assert table["paper"].isna().all()
    assert np.isfinite(table["value"]).all()
    md = (results / "table1.md").read_text()
    assert "| Average | Pooled |" in md and "Sys. 7" not in md
    split = yaml.safe_load((results / "split.json").read_text())
    assert {d["system"] for d in split["train"]} == {2, 3, 4, 5}
    assert len(split["validation"]) == 14 - 4


def test_evidence_summary_of_a_big_fleet_shows_the_summary_columns():
    from hotstart.study.evidence import summary_markdown

    systems = [*(str(s) for s in range(1, 9)), "average", "pooled"]
    summary = pd.DataFrame([{"method": "direct", "fidelity": "", "metric": m, "system": s,
                             "mean": 1.0, "ci_low": 0.0, "ci_high": 2.0, "paper": np.nan,
                             "n_splits": 3}
                            for m in ("iterations_saved", "initial_motion") for s in systems])
    md = summary_markdown(summary, systems)
    assert "| method (fidelity): metric | Average | Pooled | splits |" in md
    assert "Sys. 1" not in md
    assert "8 systems' own columns are in table1_summary.csv" in md and "brackets" not in md
    assert "Sys. 3" in summary_markdown(summary[summary.system.isin(["1", "2", "3", "average"])],
                                        ["1", "2", "3", "average"])


def test_a_change_to_one_range_redraws_that_parameter_only():
    base = draw_fleet(fleet_config(6))
    config = fleet_config(6)
    config["fleet"]["distribution"]["drive"]["delay_ticks"] = [2, 3]
    changed = draw_fleet(config)
    for a, b in zip(base, changed, strict=True):
        assert {**a["drive"], "delay_ticks": 0} == {**b["drive"], "delay_ticks": 0}
        assert a["play"] == b["play"] and a["encoder"] == b["encoder"]
    assert {m["drive"]["delay_ticks"] for m in changed} == {2, 3}


@pytest.mark.parametrize("bad", [[float("inf"), 1.0], [0.1, float("nan")]])
def test_a_non_finite_range_is_refused_naming_the_key(bad):
    config = fleet_config(3)
    config["fleet"]["distribution"]["friction"]["tau_c"] = bad
    with pytest.raises(ConfigError, match="'fleet/distribution/friction/tau_c'"):
        validate(config, SCHEMA)
