"""Speed benchmark of the ILC stage: prints solve, rollout, run, start-up and stage wall times.

Usage: python benchmarks/speed.py [--repeats 20] [--skip-stage]
The stage time runs the benchmark stage (solvers + 72 ILC jobs + dataset) of a copy of the
workflow in a temporary folder with `snakemake --cores 2`. Figures vary by about 30% run to run.
"""

from __future__ import annotations

import argparse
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

from hotstart.model import ModelParams  # noqa: E402
from hotstart.ocp import ControlStep, CorrectionStep, compile_solver  # noqa: E402
from hotstart.study import (  # noqa: E402
    example_task_number,
    make_plant,
    make_steps,
    pair_config,
    run_pair,
)
from hotstart.tasks import Task  # noqa: E402


def median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def time_steps(label: str, pc: dict, task: Task, model: ModelParams, libraries: tuple,
               repeats: int) -> list[tuple[str, float]]:
    """Median times of the control step, the correction step and a whole ILC run."""
    control, correction = make_steps(pc, *libraries)
    sol = control.solve(task, model)
    exp = make_plant(pc).run(sol.tau_ff, sol.theta_ref)
    alpha0 = np.zeros(int(pc["N"]))
    sigma = (pc["ilc"]["sigma_theta"], pc["ilc"]["sigma_alpha"], pc["ilc"]["sigma_dalpha"])
    return [
        (f"control step, {label}", median_ms(lambda: control.solve(task, model), repeats)),
        (f"correction step, {label}", median_ms(
            lambda: correction.solve(exp.tau, exp.theta, alpha0, model, sigma), repeats)),
        (f"10-iteration ILC run, {label}",
         median_ms(lambda: run_pair(pc, control, correction), max(3, repeats // 5))),
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--skip-stage", action="store_true", help="skip the 72-job stage timing")
    args = ap.parse_args()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    pc = pair_config(config, 1, example_task_number(config))
    task, model = Task.from_dict(pc["task"]), ModelParams.from_dict(pc["model"])
    n, dt = int(config["N"]), float(config["dt"])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        libs = {}
        for step in (ControlStep, CorrectionStep):
            t0 = time.perf_counter()
            libs[step.name] = f"{tmp}/{step.name}.so"
            compile_solver(step, libs[step.name], n, dt)
            rows.append((f"compile {step.name} (gcc -O1)", 1e3 * (time.perf_counter() - t0)))
        for label, libraries in (("in-memory MX", ()),
                                 ("compiled", (libs["control_step"], libs["correction_step"]))):
            rows += time_steps(label, pc, task, model, libraries, args.repeats)
        plant = make_plant(pc)
        sol = make_steps(pc)[0].solve(task, model)
        rows.append(("plant rollout with PID (300 ticks)",
                     median_ms(lambda: plant.run(sol.tau_ff, sol.theta_ref), args.repeats)))
        startup = (
            "import sys; sys.path.insert(0, 'workflow/scripts');"
            "from hotstart.study import make_steps, pair_config; import yaml;"
            "c = yaml.safe_load(open('config/config.yaml'));"
            f"make_steps(pair_config(c, 1, 1), '{libs['control_step']}', "
            f"'{libs['correction_step']}')"
        )
        rows.append(("per-job start-up (python, imports, load solvers)", median_ms(
            lambda: subprocess.run([sys.executable, "-c", startup], cwd=ROOT, check=True), 5)))
    if not args.skip_stage:
        with tempfile.TemporaryDirectory() as tmp:
            for name in ("Snakefile", "workflow", "config"):
                src = ROOT / name
                (shutil.copytree if src.is_dir() else shutil.copy)(src, Path(tmp) / name)
            t0 = time.perf_counter()
            subprocess.run(["snakemake", "--cores", "2", "results/benchmark/dataset.csv"],
                           cwd=tmp, check=True, capture_output=True)
            rows.append(("benchmark stage wall time, --cores 2 (solvers + 72 runs + dataset)",
                         1e3 * (time.perf_counter() - t0)))
    width = max(len(r[0]) for r in rows)
    for name, ms in rows:
        print(f"{name:<{width}}  {ms:10.1f} ms")


if __name__ == "__main__":
    main()
