"""Consistent simulator labels: first-iteration nu of three label kinds, and ILC from them.

Usage: python benchmarks/consistent_labels.py [--machines 20] [--no-compile]

Virtual machines i = 0..machines-1 are drawn as simulator.simulate_samples draws them, with
``simulator.fidelity: plant`` (drive lag and delay, play and encoder around plant_extras). Labels:

- approximate: ControlStep (alpha = 0, ocp_substeps) on the machine's model, applied to the
  approximate simulator's machine (no lag, delay, play or encoder): today's default simulator.
- plant: the same label applied to the plant-structured machine.
- consistent: DriveControlStep on the machine's model with its drive lag and delay, slider
  constraint on the measured x_slider (nominal geometry), applied to the plant-structured machine
  with and without play and encoder; also with the constraint on the machine's true geometry.

nu is the first iteration's max nu (Eq. 8) of the label (p, theta_ref) in the machine's closed
loop, measured as the rig measures (encoder angle through the nominal geometry). Then the ILC of
the study (ControlStep and CorrectionStep on the nominal P-hat, the config's ILCSettings) runs on
the plant-structured machine from the benchmark initialization, from the consistent label and from
the plant label as hot starts; iterations to converge as Sec. III-B (budget + 1 if never).
The solvers are compiled once to a temporary folder (gcc -O1) unless --no-compile.
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from hotstart.control.drive_ocp import DriveControlStep  # noqa: E402
from hotstart.control.ilc import ILCSettings, constraint_violation, run_ilc  # noqa: E402
from hotstart.control.model import ModelParams  # noqa: E402
from hotstart.control.ocp import ControlStep, CorrectionStep, compile_solver  # noqa: E402
from hotstart.control.plant import Plant, PlantParams  # noqa: E402
from hotstart.control.tasks import Task  # noqa: E402
from hotstart.learning.simulator import draw_machine, draw_task, virtual_plant  # noqa: E402
from hotstart.study.pairs import converged_at  # noqa: E402


def build_solvers(config: dict, folder: str | None) -> tuple[dict, list[str]]:
    """The label steps and the ILC's steps, compiled into ``folder`` when given."""
    n, dt = int(config["N"]), float(config["dt"])
    ilc = config["ilc"]
    label_substeps = int(config["simulator"]["ocp_substeps"])
    specs = {  # name: (class, RK4 steps per sample)
        "label": (ControlStep, label_substeps),
        "drive": (DriveControlStep, label_substeps),
        "control": (ControlStep, int(ilc["model_substeps"])),
        "correction": (CorrectionStep, int(ilc["model_substeps"])),
    }
    dual = ilc.get("warm_start", "primal_dual") == "primal_dual"  # as study.make_steps
    steps, lines = {}, []
    for key, (cls, substeps) in specs.items():
        library = None
        if folder is not None:
            library = f"{folder}/{cls.name}_rk{substeps}.so"
            if not Path(library).exists():
                t0 = time.perf_counter()
                compile_solver(cls, library, n, dt, substeps)
                lines.append(f"compile {cls.name}_rk{substeps} (gcc -O1): "
                             f"{time.perf_counter() - t0:.1f} s")
        steps[key] = cls(n, dt, substeps, int(ilc["ipopt_max_iter"]), float(ilc["ipopt_tol"]),
                         library=library, dual_warm_start=dual)
    return steps, lines


def first_nu(machine: PlantParams, sol, task: Task, config: dict,
             geometry: tuple[float, float]) -> tuple[float, float]:
    """max nu of the label (p, theta_ref) applied once in the machine's closed loop.

    (as measured: encoder angle through the nominal geometry; on the true angle and slider)
    """
    plant = make_plant(machine, config, geometry)
    exp = plant.run(sol.tau_ff, sol.theta_ref)
    return (float(constraint_violation(exp.theta, exp.x_slider, task).max()),
            float(constraint_violation(exp.theta_crank, exp.x_slider_true, task).max()))


def make_plant(machine: PlantParams, config: dict, geometry: tuple[float, float]) -> Plant:
    """The machine's closed loop as simulator.simulate_samples builds it."""
    sim = config["simulation"]
    substeps = int(sim["substeps_per_tick"]) if machine.play > 0 else 1
    return Plant(machine, int(config["N"]), float(config["dt"]), int(sim["ticks_per_sample"]),
                 substeps, sim["reference_hold"], geometry)


def summary(values: list[float], tol: float) -> str:
    v = np.asarray(values)
    return (f"median {np.median(v):.4f}  max {v.max():.4f}  below {tol:g}: "
            f"{np.mean(v < tol):.0%} ({int(np.sum(v < tol))}/{v.size})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--machines", type=int, default=20)
    ap.add_argument("--no-compile", action="store_true", help="in-memory solvers (slower)")
    args = ap.parse_args()
    t_start = time.perf_counter()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    sim_plant = copy.deepcopy(config["simulator"])
    sim_plant["fidelity"] = "plant"
    sim_approx = dict(sim_plant, fidelity="approximate")
    nominal = ModelParams.from_dict(config["model"])
    geometry = (nominal.l1, nominal.l2)
    settings = ILCSettings.from_config(config["ilc"])
    tol = settings.nu_tolerance
    tps = int(config["simulation"]["ticks_per_sample"])
    tick = float(config["dt"]) / tps
    substeps = int(config["simulation"]["substeps_per_tick"])

    with tempfile.TemporaryDirectory() as tmp:
        steps, lines = build_solvers(config, None if args.no_compile else tmp)
        for line in lines:
            print(line)
        t_labels = time.perf_counter()
        nu = {k: [] for k in ("approximate", "plant", "consistent", "consistent_bare",
                              "consistent_true_geometry")}
        nu_true = {k: [] for k in nu}
        iters = {k: [] for k in ("benchmark", "consistent", "plant_label")}
        failed_labels = 0
        label_times, ilc_times = [], []
        for i in range(args.machines):
            rng = np.random.default_rng(np.random.SeedSequence([int(sim_plant["seed"]), i]))
            model = draw_machine(sim_plant, nominal, rng)
            task = draw_task(sim_plant, rng)
            approx = virtual_plant(sim_approx, model, rng, tick, substeps)  # draws nothing
            machine = virtual_plant(sim_plant, model, rng, tick, substeps)
            bare = dataclasses.replace(machine, play=0.0, cpr=0)
            t0 = time.perf_counter()
            old = steps["label"].solve(task, model)
            new = steps["drive"].solve(task, machine, geometry=geometry)
            own = steps["drive"].solve(task, machine)
            label_times.append(time.perf_counter() - t0)
            failed_labels += sum(not s.info.success for s in (old, new, own))
            for key, mach, sol in (("approximate", approx, old), ("plant", machine, old),
                                   ("consistent", machine, new), ("consistent_bare", bare, new),
                                   ("consistent_true_geometry", machine, own)):
                measured, true = first_nu(mach, sol, task, config, geometry)
                nu[key].append(measured)
                nu_true[key].append(true)
            plant = make_plant(machine, config, geometry)
            t0 = time.perf_counter()
            for key, init in (("benchmark", None), ("consistent", (new.p, new.theta_ref)),
                              ("plant_label", (old.p, old.theta_ref))):
                run = run_ilc(task, nominal, plant, steps["control"], steps["correction"],
                              settings, init)
                it = converged_at(run, settings)
                iters[key].append(settings.iterations + 1 if it is None else it)
            ilc_times.append(time.perf_counter() - t0)
            print(f"machine {i:2d}: T_lag {machine.T_lag * 1e3:.2f} ms, play "
                  f"{machine.play * 1e3:.2f} mrad, task {task.x_min:.4f}/{task.k_left}/"
                  f"{task.k_right}; nu approx {nu['approximate'][-1]:.4f} plant "
                  f"{nu['plant'][-1]:.4f} consistent {nu['consistent'][-1]:.4f} (bare "
                  f"{nu['consistent_bare'][-1]:.4f}); ILC iterations benchmark "
                  f"{iters['benchmark'][-1]}, consistent {iters['consistent'][-1]}, plant label "
                  f"{iters['plant_label'][-1]}", flush=True)

    print(f"\nFirst-iteration max nu over {args.machines} virtual machines (fidelity: plant); "
          "as measured (encoder angle through the nominal geometry), then on the true angle "
          "and slider [in brackets]:")
    rows = (("approximate", "ControlStep label, approximate machine"),
            ("plant", "ControlStep label, plant machine (lag, delay, play, encoder)"),
            ("consistent", "DriveControlStep label, plant machine (lag, delay, play, encoder)"),
            ("consistent_bare", "DriveControlStep label, plant machine without play, encoder"),
            ("consistent_true_geometry",
             "DriveControlStep label on the true geometry, plant machine"))
    for key, text in rows:
        print(f"  {text:<68s} {summary(nu[key], tol)}  [{summary(nu_true[key], tol)}]")
    budget = settings.iterations
    print(f"\nILC iterations to converge on the plant machine (budget {budget}; "
          f"not converged counts {budget + 1}):")
    for key, text in (("benchmark", "benchmark initialization (init=None)"),
                      ("consistent", "hot start: consistent label"),
                      ("plant_label", "hot start: ControlStep label")):
        v = iters[key]
        print(f"  {text:<40s} mean {statistics.mean(v):.2f}  median {statistics.median(v):g}  "
              f"not converged {sum(x > budget for x in v)}  {v}")
    print(f"\nfailed label solves: {failed_labels}; label solves {np.mean(label_times):.2f} s "
          f"per machine (3 solves), ILC {np.mean(ilc_times):.1f} s per machine (3 runs); "
          f"total {time.perf_counter() - t_start:.0f} s (labels and ILC "
          f"{time.perf_counter() - t_labels:.0f} s)")


if __name__ == "__main__":
    main()
