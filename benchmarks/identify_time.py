"""The fits of ``identify`` and ``identify_simulated``, timed against a revision, back to back.

Usage: python benchmarks/identify_time.py --against REV [--results results] [--samples 20]
                                          [--repeats 3]

Reads the burner runs and solvers of a finished run under ``--results`` (the study's
``burner/sys*.csv``, the first ``--samples`` machines of ``simulated/consistent/shard0.npz``,
``solvers/``: ``snakemake --cores 2 results/identified/sys1.json
results/simulated/consistent/fits/shard0.npz`` makes them). Each repeat runs, in a process of
its own and one after the other, REV's library (from ``git archive``) and this checkout's on
the same inputs: an ``identify`` job's fit (every delay of the config's range) of each of the
study's machines, and an ``identify_simulated`` job's fit (the simulator's delay) of each of the
samples. It prints the seconds per fit of each (imports and solver loads left out: the job's
start-up is the same code in both) and the paired ratios this checkout / REV.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from study_time import fresh_copy

ROOT = Path(__file__).resolve().parents[1]

# Run in a child process with one revision's library on sys.path: prints one JSON line.
DRIVER = r"""
import copy, inspect, json, sys, time
from pathlib import Path
sys.path.insert(0, sys.argv[1] + "/workflow/scripts")
import numpy as np, pandas as pd, yaml
from hotstart.control.model import ModelParams
from hotstart.control.ocp import ControlStep
from hotstart.control.tasks import Task
from hotstart.learning.burner import default_parameters
from hotstart.learning.identify import fit_burner_run
from hotstart.learning.simulator import priors
results, samples = Path(sys.argv[2]), int(sys.argv[3])
config = yaml.safe_load(open(Path(sys.argv[1]) / "config" / "config.yaml"))
if (Path(sys.argv[1]) / "config" / "evidence.yaml").exists():  # the evidence's own file
    config.update(yaml.safe_load(open(Path(sys.argv[1]) / "config" / "evidence.yaml")))
control = ControlStep(int(config["N"]), float(config["dt"]),
                      int(config["ilc"]["model_substeps"]),
                      library=str(results / "solvers" / "control_step_rk1.so"))
default = default_parameters(control, ModelParams.from_dict(config["model"]),
                             Task.from_dict(config["example_task"]))
solvers = results / "solvers"
extra = {}
rollouts = {p.stem.removeprefix("rollout_"): str(p) for p in solvers.glob("rollout_*.so")}
if "sensitivities" in inspect.signature(fit_burner_run).parameters:
    extra["sensitivities"] = {p.stem.removeprefix("sensitivity_"): str(p)
                              for p in solvers.glob("sensitivity_*.so")}
out = {}
burner = sorted((results / "burner").glob("sys*.csv"))
t = time.perf_counter()
for path in burner:
    fit_burner_run(config, pd.read_csv(path)["x_slider"].to_numpy(), default, rollouts, **extra)
out["identify"] = (time.perf_counter() - t) / len(burner)
one = copy.deepcopy(config)
delay = int(priors({**config["simulator"], "fidelity": "consistent"})["delay_ticks"])
one["evidence"]["reading"]["identification"]["delay_ticks"] = [delay, delay]
shard = np.load(results / "simulated" / "consistent" / "shard0.npz")
t = time.perf_counter()
for run in shard["burner"][:samples]:
    fit_burner_run(one, run, default, rollouts, **extra)
out["identify_simulated"] = (time.perf_counter() - t) / samples
print(json.dumps(out))
"""


def timed(tree: Path, results: Path, samples: int) -> dict[str, float]:
    """Seconds per fit of ``tree``'s library on the inputs under ``results``."""
    out = subprocess.run([sys.executable, "-c", DRIVER, str(tree), str(results), str(samples)],
                         capture_output=True, text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"{tree}: the fits failed:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", required=True, help="git revision to pair against")
    ap.add_argument("--results", default="results", help="a finished run's results folder")
    ap.add_argument("--samples", type=int, default=20, help="simulated machines to fit")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    results = Path(args.results).resolve()
    for need in ("burner", "solvers", "simulated/consistent/shard0.npz"):
        if not (results / need).exists():
            sys.exit(f"--results {results}: no {need} (see the usage above)")
    with tempfile.TemporaryDirectory(prefix="identify_time_") as tmp:
        old = Path(tmp)
        fresh_copy(old, args.against)
        rows = {"identify": [], "identify_simulated": []}
        for i in range(args.repeats):
            a = timed(old, results, args.samples)
            b = timed(ROOT, results, args.samples)
            for key in rows:
                rows[key].append((a[key], b[key]))
            print(f"repeat {i + 1}: " + "; ".join(
                f"{k} {a[k]:.3f} s against {b[k]:.3f} s per fit" for k in rows), flush=True)
    print(f"\nper fit, revision {args.against} / this checkout, median of {args.repeats}:")
    for key, pairs in rows.items():
        ratios = [b / a for a, b in pairs]
        print(f"{key}: {statistics.median(a for a, _ in pairs):.3f} s / "
              f"{statistics.median(b for _, b in pairs):.3f} s; paired ratios "
              + ", ".join(f"{r:.3f}" for r in ratios)
              + f" (median {statistics.median(ratios):.3f}x)")


if __name__ == "__main__":
    main()
