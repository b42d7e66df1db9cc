"""Speed benchmark of an ILC job: its pieces, a whole run and the start-up, against targets.

Usage: python benchmarks/speed.py [--runs 5] [--skip-stage]
Medians. The control and correction steps are timed inside real ILC runs of the example pair
(system 1), so the control step is dual-warm-started as in the study. A simulated sample is one
virtual machine of the randomized simulated set (its cold label solve and its burner run), timed
alone: in the study, `simulate` shares the two cores with other jobs. The stage time runs the
benchmark stage (solvers + 72 ILC jobs + dataset) of a copy of the workflow in a temporary
folder with `snakemake --cores 2`. Figures vary by about 20% run to run on a shared machine.
"""

from __future__ import annotations

import argparse
import copy
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep, CorrectionStep, compile_solver  # noqa: E402
from hotstart.control.plant import compile_rollout  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.simulator import rollout_structures, simulate_samples  # noqa: E402
from hotstart.study.config import build_systems  # noqa: E402
from hotstart.study.pairs import (  # noqa: E402
    example_task_number,
    make_plant,
    make_steps,
    pair_config,
    plant_structure,
    run_pair,
)

TARGETS_MS = {
    "control step": 14.0,
    "correction step": 7.0,
    "plant rollout": 5.0,
    "10-iteration ILC run": 300.0,
    "simulated sample": 30.0,
    "build stage": 15000.0,
}


class Timed:
    """Wraps a method and keeps the wall time of every call."""

    def __init__(self, obj, name: str) -> None:
        self.times: list[float] = []
        inner = getattr(obj, name)

        def call(*a, **kw):
            t0 = time.perf_counter()
            out = inner(*a, **kw)
            self.times.append(time.perf_counter() - t0)
            return out

        setattr(obj, name, call)


def median_ms(times: list[float]) -> float:
    return 1e3 * statistics.median(times)


def wall(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def ilc_pieces(label: str, pc: dict, libs: dict, rollout: str | None, runs: int) -> list:
    """Median control step, correction step, rollout and run time over ``runs`` ILC runs."""
    control, correction = make_steps(pc, libs.get("control_step"), libs.get("correction_step"))
    plant = make_plant(pc, rollout)
    timers = {"control step": Timed(control, "solve"),
              "correction step": Timed(correction, "solve"),
              "plant rollout": Timed(plant, "run")}
    run_pair(pc, control, correction, plant=plant)  # warm-up (loads, first calls)
    for t in timers.values():
        t.times.clear()
    run_times = [wall(lambda: run_pair(pc, control, correction, plant=plant))
                 for _ in range(runs)]
    rows = [(f"{name}, {label}", median_ms(t.times), name) for name, t in timers.items()]
    return rows + [(f"10-iteration ILC run, {label}", median_ms(run_times),
                    "10-iteration ILC run")]


def simulated_sample(config: dict, tmp: str, control_library: str, batches: int) -> list:
    """Compile the label solver and the simulator's rollouts; median time per simulated sample
    over ``batches`` batches of 10 samples."""
    n, dt = int(config["N"]), float(config["dt"])
    substeps = int(config["simulator"]["ocp_substeps"])
    label_library = f"{tmp}/label.so"
    rows = [(f"compile the label solver (control step, RK4 x{substeps}, gcc -O1)",
             1e3 * wall(lambda: compile_solver(ControlStep, label_library, n, dt, substeps)),
             None)]
    tps = int(config["simulation"]["ticks_per_sample"])
    rollouts = {}
    for structure in rollout_structures(config):
        rollouts[structure.key] = f"{tmp}/rollout_{structure.key}.so"
        compile_rollout(structure, rollouts[structure.key], dt / tps, n * tps)
    label = ControlStep(n, dt, substeps, library=label_library)
    default = default_parameters(ControlStep(n, dt, library=control_library),
                                 ModelParams.from_dict(config["model"]),
                                 Task.from_dict(config["example_task"]))
    times = [wall(lambda b=b: simulate_samples(config, np.arange(10 * b, 10 * b + 10), label,
                                               default, rollouts)) / 10 for b in range(batches)]
    rows.append(("simulated sample (label solve and burner run, alone)", median_ms(times),
                 "simulated sample"))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="ILC runs per setting")
    ap.add_argument("--skip-stage", action="store_true", help="skip the 72-job stage timing")
    args = ap.parse_args()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    build_systems(config)  # the machines as the workflow resolves them (fleet/...)
    pc = pair_config(config, 1, example_task_number(config))
    reference = copy.deepcopy(pc)
    reference["ilc"]["warm_start"] = "primal"
    n, dt = int(config["N"]), float(config["dt"])
    tps = int(config["simulation"]["ticks_per_sample"])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        libs = {}
        for step in (ControlStep, CorrectionStep):
            libs[step.name] = f"{tmp}/{step.name}.so"
            rows.append((f"compile {step.name} (gcc -O1)", 1e3 * wall(
                lambda s=step: compile_solver(s, libs[s.name], n, dt)), None))
        rollout = f"{tmp}/rollout.so"
        rows.append(("compile the plant rollout (gcc -O1)", 1e3 * wall(
            lambda: compile_rollout(plant_structure(pc), rollout, dt / tps, n * tps)), None))
        rows += ilc_pieces("the study's settings (compiled, dual warm start)", pc, libs, rollout,
                           args.runs)
        rows += ilc_pieces("reference (compiled NLPs, primal warm start, rollout in CasADi)",
                           reference, libs, None, args.runs)
        rows += ilc_pieces("in-memory MX, rollout in CasADi", pc, {}, None, 1)
        rows += simulated_sample(config, tmp, libs["control_step"], args.runs)
        startup = (
            "import sys; sys.path.insert(0, 'workflow/scripts');"
            "from hotstart.study.pairs import make_plant, make_steps, pair_config; import yaml;"
            "c = yaml.safe_load(open('config/config.yaml')); pc = pair_config(c, 1, 1);"
            f"make_steps(pc, '{libs['control_step']}', '{libs['correction_step']}');"
            f"make_plant(pc, '{rollout}')"
        )
        rows.append(("per-job start-up (python, imports, load solvers and rollout)", median_ms(
            [wall(lambda: subprocess.run([sys.executable, "-c", startup], cwd=ROOT, check=True))
             for _ in range(5)]), None))
    if not args.skip_stage:
        with tempfile.TemporaryDirectory() as tmp:
            for name in ("Snakefile", "workflow", "config", "profiles"):
                src = ROOT / name
                (shutil.copytree if src.is_dir() else shutil.copy)(src, Path(tmp) / name)
            def stage(*targets: str) -> float:
                return 1e3 * wall(lambda: subprocess.run(["snakemake", "--cores", "2", *targets],
                                                          cwd=tmp, check=True,
                                                          capture_output=True))

            rows.append(("build stage wall time, --cores 2 (every solver and rollout)",
                         stage("--until", "build_solver", "build_rollout"), "build stage"))
            rows.append(("benchmark stage wall time, --cores 2 (72 runs + dataset)",
                         stage("results/benchmark/dataset.csv"), None))
    width = max(len(r[0]) for r in rows)
    print(f"{'piece':<{width}}  {'median ms':>10}  target")
    for name, ms, key in rows:
        shown = "study's" in name or "stage" in name or "simulated" in name
        target = TARGETS_MS.get(key) if key and shown else None
        verdict = "" if target is None else f"<= {target:g} ms: {'hit' if ms <= target else 'miss'}"
        print(f"{name:<{width}}  {ms:10.1f}  {verdict}")


if __name__ == "__main__":
    main()
