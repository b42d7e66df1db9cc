"""The ``hotstart`` command: commission a machine from its burner run to a converged ILC.

Each subcommand reads and writes plain files (``commission.files``) and prints what it did in a
line a person reads. Exit codes: 0 done, 2 an input refused (nothing written), 3 a solve failed
(nothing written), 1 anything else.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

EXIT_REFUSED, EXIT_SOLVE = 2, 3


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _common(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--configfile", nargs="+", default=[], metavar="FILE",
                    help="study config files merged over the repository's config/config.yaml and "
                         "config/evidence.yaml, as snakemake --configfile merges them")
    ap.add_argument("--solvers", metavar="DIR",
                    help="folder of the compiled solvers (built there on first use); default: "
                         "a cache under $HOTSTART_CACHE or ~/.cache/hotstart")


def _subcommand(sub, name: str, summary: str, description: str,
                inputs: dict[str, str], output: str | None = None) -> argparse.ArgumentParser:
    """A subcommand with its positional input files and, if ``output``, its ``-o`` file."""
    p = sub.add_parser(name, help=summary, description=description)
    for arg, text in inputs.items():
        p.add_argument(arg, help=text)
    if output is not None:
        p.add_argument("-o", "--output", required=True, help=output)
    _common(p)
    return p


def parser() -> argparse.ArgumentParser:
    """The command's parser: one subcommand per step of the procedure."""
    ap = argparse.ArgumentParser(prog="hotstart", description=__doc__.splitlines()[0],
                                 epilog="Files and steps: docs/commissioning.md.")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    _subcommand(sub, "burner-input", "the burner run's trial file, for the rig to play",
                "Write the burner run's trial file: the benchmark initialization of the "
                "study's reference task, the same for every machine of the P-hat product.",
                {}, "the trial file to write (CSV)")
    _subcommand(sub, "identify", "read the machine from its measured burner run",
                "Fit the consistent simulator's parameters and the delay to the measured "
                "burner run; write the machine file with the posterior standard deviations, "
                "the misfit and warnings.",
                {"measured": "the rig's measured file of the burner run (CSV)"},
                "the machine file to write (JSON)")

    p = _subcommand(sub, "start", "the first trial of a task on a read machine",
                    "Plan the first trial of a task: the twin start (the ILC run on the "
                    "machine's digital twin; the study's best), the identified start, a "
                    "study's network or the benchmark. Writes the state file and trial 1's "
                    "file, and for the twin start the twin's run.",
                    {"machine": "the machine file of 'hotstart identify' (JSON)"})
    p.add_argument("--task", nargs=3, required=True, type=float,
                   metavar=("X_MIN", "K_LEFT", "K_RIGHT"),
                   help="the task: the slider height x_min [m] to clear at samples k_left and "
                        "N - k_right")
    p.add_argument("--method", default="twin",
                   choices=("twin", "identified", "network", "benchmark"),
                   help="the start (default: twin, the study's best)")
    p.add_argument("--network", metavar="FILE",
                   help="the network start's model: a study's burner-run network "
                        "(results/models/network*.pt)")
    p.add_argument("--state", required=True, help="the state file to write (JSON)")
    p.add_argument("--trial", required=True, help="trial 1's file to write (CSV)")
    p.add_argument("--twin-run", metavar="FILE",
                   help="the twin start's twin run to write (a run file, JSON); default: "
                        "twin_run.json beside the state file")

    p = _subcommand(sub, "ilc-step", "one ILC step from the trial just measured",
                    "From the measured trial: its J and nu, the convergence rule's verdict, "
                    "and the next trial's file. The state file is updated in place, so "
                    "commissioning can stop and resume.",
                    {"state": "the state file (JSON), updated",
                     "measured": "the rig's measured file of the trial the state planned"})
    p.add_argument("--trial", help="the next trial's file to write (CSV); default: "
                                   "trialNN.csv beside the state file")

    p = _subcommand(sub, "simulate-rig", "a simulated machine that plays a trial file",
                    "Play a trial file on a simulated machine and write what it measures: one "
                    "of the study's machines (with the study's trial-to-trial variation) or a "
                    "machine file's twin.",
                    {"trial": "the trial file to play (CSV)"}, "the measured file to write (CSV)")
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument("--system", type=int, help="one of the study config's machines, by id")
    which.add_argument("--machine", help="a machine file (JSON): its twin, noise-free")
    p.add_argument("--task-number", type=int, default=0,
                   help="the study's task number the trial seeds the variation with (0: as "
                        "the burner run)")
    return ap


def _task(values: list[float]):
    from ..control.tasks import Task
    from .files import InputError

    x_min, k_left, k_right = values
    if k_left != int(k_left) or k_right != int(k_right):
        raise InputError(f"--task: K_LEFT and K_RIGHT are sample counts, not {k_left}, {k_right}")
    return Task(float(x_min), int(k_left), int(k_right))


def run(args: argparse.Namespace) -> None:
    """Run one subcommand (raises ``InputError`` or ``SolveFailed``)."""
    from . import files
    from . import procedure as proc

    study = proc.Study.load(tuple(args.configfile), args.solvers, _say)
    t0 = time.perf_counter()
    if args.command == "burner-input":
        trial = proc.burner_input(study)
        files.write_trial(args.output, trial, study.dt)
        _say(f"burner run: trial file {args.output} ({study.n} samples of {study.dt} s); play "
             f"it on the rig and give the measured file to 'hotstart identify'")
    elif args.command == "identify":
        measured = proc.read_measured_file(study, args.measured)
        reading = proc.identify_machine(study, measured)
        doc = reading.to_dict(study, str(args.measured))
        files.write_json(args.output, doc)
        fit = reading.fit
        delay = fit["delay_ticks"]
        _say(f"machine read from {args.measured}: delay {delay} ticks, rms misfit "
             f"{fit['rms'][str(delay)]:.3g} m, {len(fit['parameters'])} parameters "
             f"({time.perf_counter() - t0:.1f} s); written to {args.output}")
        for name, value in fit["parameters"].items():
            _say(f"  {name} = {value:.6g} +- {fit['posterior_std'][name]:.2g} "
                 f"(prior {fit['prior_mean'][name]:.6g} +- {fit['prior_std'][name]:.2g})")
        for warning in reading.warnings:
            _say(f"warning: {warning}")
    elif args.command == "start":
        reading, sha = proc.Reading.from_file(study, args.machine)
        twin_run = args.twin_run
        if twin_run is None and args.method == "twin":
            twin_run = Path(args.state).with_name("twin_run.json")
        session, trial = proc.start(study, reading, _task(args.task), args.method, sha,
                                    args.network, twin_run)
        files.write_json(args.state, session.to_dict())
        files.write_trial(args.trial, trial, study.dt)
        twin = "" if twin_run is None else f", the twin's run in {twin_run}"
        _say(f"{args.method} start of task {session.task.to_dict()}: trial 1 in {args.trial}, "
             f"state in {args.state}{twin} ({time.perf_counter() - t0:.1f} s)")
    elif args.command == "ilc-step":
        session = proc.Session.from_file(study, args.state)
        measured = proc.read_measured_file(study, args.measured)
        out = args.trial
        if out is None and session.state is not None:
            out = Path(args.state).with_name(f"trial{session.state.trial + 1:02d}.csv")
        result = proc.ilc_step(study, session, measured)
        if result.next_trial is not None:
            files.write_trial(out, result.next_trial, study.dt)
        files.write_json(args.state, result.session.to_dict())
        since = "" if result.converged_at is None else f" (the rule holds from trial " \
                                                        f"{result.converged_at})"
        tail = (f"; trial {result.next_trial.trial} in {out}" if result.next_trial else
                f"; the budget of {session.budget} trials is spent")
        _say(f"trial {result.trial}: J = {result.J:.6g}, max nu = {max(result.nu):.3g}, "
             f"{result.verdict}{since}{tail} ({time.perf_counter() - t0:.1f} s)")
    elif args.command == "simulate-rig":
        trial = files.read_trial(args.trial, study.n, study.dt)
        reading = None if args.machine is None else proc.Reading.from_file(study,
                                                                           args.machine)[0]
        measured = proc.simulate_trial(study, trial, args.system, reading, args.task_number)
        files.write_measured(args.output, measured, study.dt)
        who = f"system {args.system}" if args.machine is None else f"the twin of {args.machine}"
        _say(f"trial {trial.trial} played on {who}: measured file {args.output}")


def main(argv: list[str] | None = None) -> int:
    """The console command; returns its exit code."""
    args = parser().parse_args(argv)
    from .files import InputError
    from .procedure import SolveFailed

    try:
        run(args)
    except InputError as exc:
        _say(f"hotstart {args.command}: refused: {exc}")
        return EXIT_REFUSED
    except SolveFailed as exc:
        _say(f"hotstart {args.command}: a solve failed: {exc}")
        return EXIT_SOLVE
    return 0


if __name__ == "__main__":
    sys.exit(main())
