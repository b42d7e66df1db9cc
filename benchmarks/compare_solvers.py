"""Paired comparison of two builds of the compiled solvers (e.g. two checkouts' results/solvers).

Usage: python benchmarks/compare_solvers.py OLD_SOLVERS NEW_SOLVERS [--runs 30] [--batches 10]

With this checkout's library code, and only the compiled libraries swapped, it prints:
- per call, the fastest of 15 rounds, of each NLP's Lagrangian Hessian and constraint Jacobian
  (the functions IPOPT calls), and whether both builds give the same values to the bit;
- the example pair's ILC run, A and B alternating ``--runs`` times in one process: medians of the
  control step, the correction step and the run, and B/A;
- simulated samples (label solve and burner run), ``--batches`` alternating batches of 20:
  median per sample, B/A, and whether the labels are identical.
Alternating pairs keep the ratios meaningful on a machine whose speed drifts.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

import casadi as ca  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.burner import default_parameters  # noqa: E402
from hotstart.learning.simulator import simulate_samples  # noqa: E402
from hotstart.study.config import build_systems  # noqa: E402
from hotstart.study.pairs import (  # noqa: E402
    example_task_number,
    make_plant,
    make_steps,
    pair_config,
    plant_structure,
    run_pair,
)

LIBRARIES = ("control_step_rk1", "correction_step_rk1", "control_step_rk2")


def function_calls(dirs: dict[str, Path]) -> None:
    """Per-call time of nlp_hess_l and nlp_jac_g of each library, A against B."""
    rng = np.random.default_rng(0)
    for lib in LIBRARIES:
        for name in ("nlp_hess_l", "nlp_jac_g"):
            funs = {tag: ca.external(name, str(d / f"{lib}.so")) for tag, d in dirs.items()}
            f = funs["A"]
            args = [np.pi + 0.1 * np.abs(rng.normal(size=f.size_in(i))) for i in range(2)]
            if name == "nlp_hess_l":
                args += [np.array(1.0), rng.normal(size=f.size_in(3))]
            best = {tag: np.inf for tag in funs}
            for _ in range(15):
                for tag, g in funs.items():
                    t0 = time.perf_counter()
                    for _ in range(30):
                        g(*args)
                    best[tag] = min(best[tag], (time.perf_counter() - t0) / 30)
            values = {tag: np.array(ca.densify(g(*args)[-1] if name == "nlp_jac_g" else g(*args)))
                      for tag, g in funs.items()}
            same = np.array_equal(values["A"], values["B"])
            print(f"{lib} {name}: A {1e6 * best['A']:.0f} us, B {1e6 * best['B']:.0f} us, "
                  f"B/A {best['B'] / best['A']:.3f}, same values to the bit: {same}")


def ilc_runs(config: dict, dirs: dict[str, Path], runs: int) -> None:
    """The example pair's ILC run with each build, alternating."""
    pc = pair_config(config, 1, example_task_number(config))
    rollout = f"rollout_{plant_structure(pc).key}.so"
    sets = {}
    for tag, d in dirs.items():
        control, correction = make_steps(pc, str(d / "control_step_rk1.so"),
                                         str(d / "correction_step_rk1.so"))
        times: dict[str, list[float]] = {"control step": [], "correction step": [], "run": []}
        for name, step in (("control step", control), ("correction step", correction)):
            solve = step.solve

            def timed(*a, _solve=solve, _t=times[name], **kw):
                t0 = time.perf_counter()
                out = _solve(*a, **kw)
                _t.append(time.perf_counter() - t0)
                return out

            step.solve = timed
        plant = make_plant(pc, str(d / rollout))
        run_pair(pc, control, correction, plant=plant)  # warm-up
        for t in times.values():
            t.clear()
        sets[tag] = (control, correction, plant, times)
    for _ in range(runs):
        for control, correction, plant, times in sets.values():
            t0 = time.perf_counter()
            run_pair(pc, control, correction, plant=plant)
            times["run"].append(time.perf_counter() - t0)
    for key in ("control step", "correction step", "run"):
        a, b = (statistics.median(sets[tag][3][key]) for tag in "AB")
        print(f"ILC {key}: A {1e3 * a:.2f} ms, B {1e3 * b:.2f} ms, B/A {b / a:.3f}")


def simulated_samples(config: dict, dirs: dict[str, Path], batches: int) -> None:
    """Simulated samples with each build's label solver, alternating batches of 20."""
    n, dt = int(config["N"]), float(config["dt"])
    substeps = int(config["simulator"]["ocp_substeps"])
    labels = {tag: ControlStep(n, dt, substeps, library=str(d / f"control_step_rk{substeps}.so"))
              for tag, d in dirs.items()}
    default = default_parameters(ControlStep(n, dt, library=str(dirs["B"] / "control_step_rk1.so")),
                                 ModelParams.from_dict(config["model"]),
                                 Task.from_dict(config["example_task"]))
    rollouts = {tag: {p.stem.removeprefix("rollout_"): str(p) for p in d.glob("rollout_*.so")}
                for tag, d in dirs.items()}
    times: dict[str, list[float]] = {"A": [], "B": []}
    labels_out: dict[str, list[bytes]] = {"A": [], "B": []}
    for b in range(batches):
        for tag in "AB":
            t0 = time.perf_counter()
            arr = simulate_samples(config, np.arange(20 * b, 20 * b + 20), labels[tag], default,
                                   rollouts[tag])
            times[tag].append((time.perf_counter() - t0) / 20)
            labels_out[tag].append(arr["p"].tobytes() + arr["theta_ref"].tobytes())
    ratio = statistics.median(tb / ta for ta, tb in zip(times["A"], times["B"], strict=True))
    print(f"simulated sample: A {1e3 * statistics.median(times['A']):.1f} ms, "
          f"B {1e3 * statistics.median(times['B']):.1f} ms, B/A {ratio:.3f}, "
          f"labels identical: {labels_out['A'] == labels_out['B']}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path, help="folder of build A's libraries (results/solvers)")
    ap.add_argument("new", type=Path, help="folder of build B's libraries")
    ap.add_argument("--runs", type=int, default=30, help="alternating ILC runs")
    ap.add_argument("--batches", type=int, default=10, help="alternating batches of 20 samples")
    args = ap.parse_args()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    build_systems(config)  # the machines as the workflow resolves them (fleet/...)
    dirs = {"A": args.old, "B": args.new}
    for d in dirs.values():
        missing = [lib for lib in LIBRARIES if not (d / f"{lib}.so").exists()]
        if missing:
            sys.exit(f"{d}: no {', '.join(missing)} library (run snakemake --until build_solver)")
    function_calls(dirs)
    ilc_runs(config, dirs, args.runs)
    simulated_samples(config, dirs, args.batches)


if __name__ == "__main__":
    main()
