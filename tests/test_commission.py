"""Commissioning a machine with the ``hotstart`` command and its API (docs/commissioning.md).

The whole loop by the command, on a simulated machine of the smoke study, against the runs that
the workflow wrote for the same pair (``conftest.smoke``: its Table I has every start the
command makes); and every bad file refused before anything is written, with the file and the
column named.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import ROOT, load_config
from hotstart.commission.files import (
    InputError,
    Measured,
    read_measured,
    write_measured,
)
from hotstart.commission.procedure import Session, Study, ilc_step, verdict
from hotstart.control.ilc import ILCSettings, ILCState
from hotstart.control.ocp import WarmStart
from hotstart.control.tasks import Task
from hotstart.study.pairs import example_task_number

N, DT, STROKE = 150, 1e-3, 0.1
SMOKE = load_config("smoke.yaml")


def command(*args: str, cwd) -> subprocess.CompletedProcess:
    """``hotstart ARGS`` as the installed command runs it, on this repository's library."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "workflow" / "scripts")}
    return subprocess.run([sys.executable, "-m", "hotstart.commission.cli", *args], cwd=cwd,
                          env=env, capture_output=True, text=True, timeout=600)


def plausible(trial: int = 1, plan: str = "abc") -> Measured:
    """A measured trial with the ranges of a real one: pi to 3 pi, the slider over its stroke."""
    theta = np.linspace(np.pi, 3 * np.pi, N)
    return Measured(trial, plan, theta, 0.05 * (1 - np.cos(theta - np.pi)),
                    5 * np.sin(np.linspace(0, 2 * np.pi, N)))


def test_a_measured_file_reads_back_to_the_bit(tmp_path):
    rng = np.random.default_rng(5)
    m = plausible()
    m = Measured(3, "p1", m.theta + 1e-3 * rng.standard_normal(N), m.x_slider,
                 m.tau + rng.standard_normal(N) / 3)
    write_measured(tmp_path / "m.csv", m, DT)
    back = read_measured(tmp_path / "m.csv", N, DT, STROKE)
    assert (back.trial, back.plan) == (3, "p1")
    for name in ("theta", "x_slider", "tau"):
        assert np.array_equal(getattr(back, name), getattr(m, name)), name
    header = (tmp_path / "m.csv").read_text().splitlines()[0]
    assert header == "trial,plan,k,t [s],theta [rad],x_slider [m],tau [N m]"


def corrupt(table: pd.DataFrame, how: str) -> pd.DataFrame:
    t = table.copy()
    if how == "missing":
        return t.drop(columns=["tau [N m]"])
    if how == "extra":
        return t.assign(current=1.0)
    if how == "empty":
        t.loc[7, "theta [rad]"] = float("nan")  # pandas writes it as an empty field
    elif how == "nan":
        t["theta [rad]"] = t["theta [rad]"].astype(object)
        t.loc[7, "theta [rad]"] = "NaN"
    elif how == "inf":
        t.loc[7, "tau [N m]"] = float("inf")
    elif how == "short":
        return t.iloc[:-1]
    elif how == "mm":
        t["x_slider [m]"] *= 1000
    elif how == "mrad":
        t["theta [rad]"] *= 1000
    elif how == "mNm":
        t["tau [N m]"] *= 1000
    elif how == "ms":
        t["t [s]"] *= 1000
    elif how == "text":
        t["x_slider [m]"] = t["x_slider [m]"].astype(object)
        t.loc[3, "x_slider [m]"] = "n/a"
    return t


BAD = {"missing": "missing column(s) 'tau [N m]'", "extra": "extra column(s) 'current'",
       "empty": "column 'theta [rad]', line 9: empty",
       "nan": "column 'theta [rad]', line 9: nan is not a finite number",
       "inf": "column 'tau [N m]', line 9: inf",
       "short": "149 samples, the study's trials have N = 150",
       "mm": "column 'x_slider [m]' reaches", "mrad": "column 'theta [rad]' reaches",
       "mNm": "column 'tau [N m]' reaches", "ms": "column 't [s]'", "text": "not a number"}


@pytest.mark.parametrize("how", sorted(BAD))
def test_a_bad_measured_file_is_refused_naming_the_file_and_column(tmp_path, how):
    good = tmp_path / "good.csv"
    write_measured(good, plausible(), DT)
    bad = tmp_path / f"{how}.csv"
    corrupt(pd.read_csv(good), how).to_csv(bad, index=False)
    with pytest.raises(InputError) as err:
        read_measured(bad, N, DT, STROKE)
    message = str(err.value)
    assert message.startswith(str(bad)) and BAD[how] in message, message
    if how in ("mm", "mrad", "mNm"):
        assert "factor of 1000" in message
    if how == "ms":
        assert "ms?" in message


def test_a_bad_config_is_refused_naming_the_key(tmp_path):
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump({"ilc": {"gamma": -1.0}}))
    with pytest.raises(InputError, match="config key 'ilc/gamma'"):
        Study.load((tmp_path / "bad.yaml",))


def test_the_state_reads_back_to_the_bit():
    rng = np.random.default_rng(2)
    warm = WarmStart(rng.standard_normal(7), rng.standard_normal(7), rng.standard_normal(3))
    state = ILCState(4, rng.standard_normal(4), rng.standard_normal(N), rng.standard_normal(N),
                     warm, WarmStart(rng.standard_normal(5), None, None))
    back = ILCState.from_dict(json.loads(json.dumps(state.to_dict())))
    assert back.trial == 4 and back.correction_warm.lam_x is None
    for name in ("p", "theta_ref", "alpha"):
        assert np.array_equal(getattr(back, name), getattr(state, name))
    for name in ("x", "lam_x", "lam_g"):
        assert np.array_equal(getattr(back.control_warm, name), getattr(warm, name))


def test_the_verdict_follows_the_rule_against_the_latest_trial():
    s = ILCSettings()  # 5% of J, nu below 2e-2
    ok, bad = np.zeros(4), np.array([0.0, 0.0, 0.1, 0.0])
    assert verdict([100.0], [ok], 10, s) == ("not yet", 1)  # one trial: nothing to compare
    assert verdict([100.0, 120.0], [ok, ok], 10, s) == ("not yet", 2)
    assert verdict([100.0, 120.0, 118.0], [ok, ok, ok], 10, s) == ("converged", 2)
    assert verdict([100.0, 120.0, 118.0], [ok, ok, bad], 10, s) == ("not yet", None)
    assert verdict([100.0, 104.0], [ok, ok], 2, s) == ("converged", 1)  # the budget's end
    assert verdict([100.0, 200.0], [ok, bad], 2, s) == ("never converged", None)


def test_a_measured_file_of_another_trial_task_or_machine_is_refused():
    study = Study.load()
    task = Task(0.0745, 48, 48)
    state = ILCState(2, np.ones(4), np.linspace(np.pi, 3 * np.pi, N), np.zeros(N),
                     WarmStart(np.zeros(3)))
    session = Session("machine-a", study.sha256(), task, "twin", 10, state)
    plan = session.plan()
    other_task = Session("machine-a", study.sha256(), Task(0.08, 44, 52), "twin", 10, state)
    other_machine = Session("machine-b", study.sha256(), task, "twin", 10, state)
    assert len({plan, other_task.plan(), other_machine.plan()}) == 3
    for measured in (plausible(1, plan), plausible(3, plan), plausible(2, other_task.plan()),
                     plausible(2, other_machine.plan())):
        with pytest.raises(InputError, match="the state waits for trial 2 of plan " + plan):
            ilc_step(study, session, measured)  # refused before any solve


# The whole loop by the command, on the smoke study's system 1 and its example task.

SYSTEM, TASK = 1, example_task_number(SMOKE)
FIDELITY = SMOKE["simulator"]["fidelity"]  # the default study's burner-run network
# Each start and the workflow's runs it must be: the network start is the study's "burner".
STARTS = {"identified": "hotstart/identified", "twin": "hotstart/twin",
          "network": "hotstart/burner", "benchmark": "benchmark"}
X_MIN, K_LEFT, K_RIGHT = (SMOKE["example_task"][k] for k in ("x_min", "k_left", "k_right"))


@pytest.fixture(scope="module")
def commissioned(smoke, tmp_path_factory):
    """The procedure by the command from the burner run on: each start's ten trials."""
    work = tmp_path_factory.mktemp("commission")
    common = ("--configfile", str(ROOT / "config" / "smoke.yaml"), "--solvers",
              str(smoke / "results" / "solvers"))
    logs = []

    def run(*args: str) -> None:
        out = command(*args, *common, cwd=work)
        assert out.returncode == 0, out.stderr[-3000:]
        logs.append(out.stderr)

    run("burner-input", "-o", "burner.csv")
    run("simulate-rig", "burner.csv", "--system", str(SYSTEM), "-o", "burner_measured.csv")
    run("identify", "burner_measured.csv", "-o", "machine.json")
    network = smoke / "results" / "models" / f"network_{FIDELITY}.pt"
    for method in STARTS:
        (work / method).mkdir()
        extra = ("--network", str(network)) if method == "network" else ()
        run("start", "machine.json", "--task", str(X_MIN), str(K_LEFT), str(K_RIGHT),
            "--method", method, "--state", f"{method}/state.json", "--trial",
            f"{method}/trial01.csv", *extra)
        for i in range(1, SMOKE["ilc"]["iterations"] + 1):
            run("simulate-rig", f"{method}/trial{i:02d}.csv", "--system", str(SYSTEM),
                "--task-number", str(TASK), "-o", f"{method}/measured{i:02d}.csv")
            run("ilc-step", f"{method}/state.json", f"{method}/measured{i:02d}.csv")
    return work, smoke / "results", logs, common


def test_the_burner_run_and_the_reading_are_the_workflows(commissioned):
    work, results, _, _ = commissioned
    measured = pd.read_csv(work / "burner_measured.csv")["x_slider [m]"].to_numpy()
    workflow = pd.read_csv(results / "burner" / f"sys{SYSTEM}.csv")["x_slider"].to_numpy()
    assert np.array_equal(measured, workflow)
    fit = json.loads((work / "machine.json").read_text())["fit"]
    ref = json.loads((results / "identified" / f"sys{SYSTEM}.json").read_text())
    assert fit["delay_ticks"] == ref["delay_ticks"]
    for name, value in ref["parameters"].items():
        assert math.isclose(fit["parameters"][name], value, rel_tol=1e-12), name


@pytest.mark.parametrize("method", sorted(STARTS))
def test_the_loop_by_the_command_is_the_workflows_run(commissioned, method):
    work, results, _, _ = commissioned
    folder = results / STARTS[method]
    run = json.loads((folder / f"sys{SYSTEM}" / f"task{TASK:02d}.json").read_text())
    state = json.loads((work / method / "state.json").read_text())
    history = state["history"]
    assert [h["trial"] for h in history] == list(range(1, run["n_iterations"] + 1))
    # The network's float32 arithmetic depends on the batch (the workflow predicts the 8
    # validation pairs at once, the command one): its start differs in the 8th digit.
    rtol, atol = (1e-7, 1e-6) if method == "network" else (0, 1e-9)
    assert np.allclose([h["J"] for h in history], run["J"], rtol=rtol, atol=atol)
    assert np.allclose([h["nu"] for h in history], run["nu"], rtol=0, atol=atol)
    first = run["iterations_to_converge"]
    word, at = verdict([h["J"] for h in history], [np.array(h["nu"]) for h in history],
                       state["budget"], ILCSettings.from_config(SMOKE["ilc"]))
    assert (word, at) == (("converged", first) if first else ("never converged", None))
    assert state["state"] is None and state["next_trial"] is None  # the budget is spent


def test_the_twin_start_writes_the_workflows_twin_run(commissioned):
    work, results, _, _ = commissioned
    mine = json.loads((work / "twin" / "twin_run.json").read_text())
    workflow = json.loads((results / "twin" / f"sys{SYSTEM}" / f"task{TASK:02d}.json")
                          .read_text())
    assert mine["method"] == workflow["method"] == "twin"
    assert mine["n_iterations"] == workflow["n_iterations"] == SMOKE["ilc"]["iterations"]
    assert mine["iterations_to_converge"] == workflow["iterations_to_converge"]
    assert np.allclose(mine["J"], workflow["J"], rtol=0, atol=1e-9)
    assert np.allclose(mine["nu"], workflow["nu"], rtol=0, atol=1e-9)
    assert not (work / "identified" / "twin_run.json").exists()  # the twin start's alone


def test_a_failed_solve_exits_3_and_writes_nothing(commissioned, tmp_path):
    work, _, _, common = commissioned
    # A task no machine can do: the slider above 99.9% of its stroke from sample 2 on, when it
    # starts at the bottom. The task is well formed; its first control step cannot succeed.
    out = command("start", str(work / "machine.json"), "--task", str(0.999 * STROKE), "2", "2",
                  "--method", "benchmark", "--state", "state.json", "--trial", "trial01.csv",
                  *common, cwd=tmp_path)
    assert out.returncode == 3, out.stderr
    assert "a solve failed" in out.stderr and "the first control step failed" in out.stderr
    assert list(tmp_path.iterdir()) == []


def test_the_command_prints_each_trials_outcome(commissioned):
    _, _, logs, _ = commissioned
    steps = [line for log in logs for line in log.splitlines() if line.startswith("trial ")]
    assert len([s for s in steps if "J = " in s and "max nu = " in s]) == 4 * 10, steps[:3]
    assert any("delay" in log and "rms misfit" in log for log in logs)


def test_a_refused_file_leaves_the_state_and_writes_nothing(commissioned, tmp_path):
    work, _, _, common = commissioned
    shutil.copy(work / "identified" / "measured01.csv", tmp_path / "m01.csv")
    out = command("start", str(work / "machine.json"), "--task", str(X_MIN), str(K_LEFT),
                  str(K_RIGHT), "--method", "identified", "--state", "state.json", "--trial",
                  "trial01.csv", *common, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    before = (tmp_path / "state.json").read_bytes()
    played = pd.read_csv(work / "identified" / "measured02.csv")  # trial 2, out of order
    played.to_csv(tmp_path / "m02.csv", index=False)
    for measured, expect in (("m02.csv", "the state waits for trial 1"),
                             ("nan.csv", "column 'tau [N m]'")):
        if measured == "nan.csv":
            bad = pd.read_csv(tmp_path / "m01.csv")
            bad["tau [N m]"] = bad["tau [N m]"].astype(object)
            bad.loc[0, "tau [N m]"] = "nan"
            bad.to_csv(tmp_path / measured, index=False)
        out = command("ilc-step", "state.json", measured, *common, cwd=tmp_path)
        assert out.returncode == 2 and expect in out.stderr, out.stderr
        assert (tmp_path / "state.json").read_bytes() == before
        assert not (tmp_path / "trial02.csv").exists()
    out = command("ilc-step", "state.json", "m01.csv", *common, cwd=tmp_path)
    assert out.returncode == 0 and (tmp_path / "trial02.csv").exists(), out.stderr


def test_the_installed_command_has_help_on_every_subcommand():
    assert shutil.which("hotstart"), "the README's set-up (pip install -r environment.txt) " \
                                     "installs the hotstart command"
    for sub in ("", "burner-input", "identify", "start", "ilc-step", "simulate-rig"):
        out = subprocess.run(["hotstart", *sub.split(), "--help"], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0 and "usage: hotstart" in out.stdout, (sub, out.stderr)
