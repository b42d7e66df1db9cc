"""Config validation: bad input fails before any job with a message naming the key."""

import subprocess

import pytest
import yaml

from conftest import ROOT
from hotstart.study.config import ConfigError, validate

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def test_default_and_smoke_configs_are_valid(config):
    validate(config, SCHEMA)
    from conftest import load_config

    validate(load_config("smoke.yaml"), SCHEMA)


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda c: c.update(N=-5), "'N'"),
        (lambda c: c.pop("dt"), "'dt'"),
        (lambda c: c["tasks"][3].update(k_left=110), "'tasks/3'"),
        (lambda c: c.update(example_system=4), "'example_system'"),
        (lambda c: c["evidence"].update(split_seeds=[1, 2]), "'evidence/split_seeds'"),
        (lambda c: c["evidence"].update(fraction_tasks=[4, 24]), "'evidence/fraction_tasks/1'"),
        (lambda c: c["evidence"].update(fraction_splits=11), "'evidence/fraction_splits'"),
        (lambda c: c["simulator"].update(fidelity="exact"), "'simulator/fidelity'"),
        (lambda c: c.update(example_task={"x_min": 0.09, "k_left": 48, "k_right": 48}),
         "'example_task'"),
        (lambda c: c["systems"][1]["drive"].pop("T_lag"), "'systems/1/drive'"),
        (lambda c: c["systems"][2].update(id=1), "'systems'"),
        (lambda c: c["ilc"].update(gamma="1.0e3"), "'ilc/gamma'"),
        (lambda c: c["simulation"].update(reference_hold="cubic"), "'simulation/reference_hold'"),
        (lambda c: c["model"].update(mass=1.0), "'model'"),
        (lambda c: c["evidence"]["reading"]["repeats"].update(k=[1, 4]),
         "'evidence/reading/repeats/k/0'"),
        (lambda c: c["evidence"]["reading"]["repeats"].update(settings=["no_such"]),
         "'evidence/reading/repeats/settings/0'"),
        (lambda c: c["evidence"]["reading"]["repeats"].update(settings=["all_x1.3"]),
         "'evidence/reading/repeats/settings/0'"),
        (lambda c: c["evidence"]["reading"]["conditions"].update(settings=["lag_x2"]),
         "'evidence/reading/conditions/settings/0'"),
        (lambda c: c["evidence"]["reading"]["conditions"]["methods"].append(
            "burner_consistent_n5000"), "'evidence/reading/conditions/methods/13'"),
        (lambda c: c["evidence"]["reading"]["conditions"]["methods"].append(
            "burner_consistent_w10"), "'evidence/reading/conditions/methods/13'"),
        (lambda c: c["evidence"]["reading"]["conditions"]["methods"].append("forest"),
         "'evidence/reading/conditions/methods/13'"),
        (lambda c: c["evidence"]["reading"]["conditions"].update(references=["copy"]),
         "'evidence/reading/conditions/references/0'"),
        (lambda c: c["evidence"]["reading"]["conditions"].update(findings=["identified", "twins"]),
         "'evidence/reading/conditions/findings/1'"),
    ],
)
def test_bad_config_names_the_key(config_copy, mutate, key):
    mutate(config_copy)
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_snakemake_refuses_bad_config_before_any_job(tmp_path, config_copy):
    config_copy["tasks"][0]["k_right"] = 120
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config_copy))
    out = subprocess.run(["snakemake", "-n", "--configfile", str(bad)], cwd=ROOT,
                         capture_output=True, text=True)
    assert out.returncode != 0
    assert "tasks/0" in out.stdout + out.stderr


@pytest.mark.parametrize(
    ("mutate", "key"),
    [
        (lambda c: c["systems"][0]["drive"].update(T_lag=1e-6), "'systems/0/drive/T_lag'"),
        (lambda c: c["systems"][2]["play"].update(stiffness=1e7), "'systems/2/play/stiffness'"),
    ],
)
def test_plant_too_stiff_for_its_integration_step(config_copy, mutate, key):
    mutate(config_copy)
    with pytest.raises(ConfigError, match=key):
        validate(config_copy, SCHEMA)


def test_the_library_check_reads_the_evidence_schema(config_copy):
    """The library's own check (the roots' configs, the hotstart command) validates the key
    `evidence` with workflow/schemas/evidence.schema.yaml and names the offending key."""
    config_copy["evidence"]["difficulty"]["settings"]["base"] = {"mismatch": {"k_t": -1.0}}
    key = "evidence/difficulty/settings/base/mismatch/k_t"
    with pytest.raises(ConfigError, match=f"config key '{key}'"):
        validate(config_copy, SCHEMA)
