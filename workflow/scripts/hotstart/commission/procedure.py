"""The commissioning procedure as a Python API: burner run, reading, start, ILC steps.

A user's loop around a rig (or around ``simulate_trial``, a simulated one)::

    study = Study.load()
    write_trial("burner.csv", burner_input(study), study.dt)       # the rig plays it
    reading = identify_machine(study, read_measured_file(study, "burner_measured.csv"))
    session, trial = start(study, reading, Task(0.0745, 48, 48))     # the twin start
    while not session.done:                                          # the rig plays each trial
        result = ilc_step(study, session, measured)
        session, trial = result.session, result.next_trial

Every step calls the functions the workflow's rules call (``fit_burner_run``, ``drive_start``,
``twin_plant`` and ``run_pair``, ``ilc_start``, ``ilc_next``, ``measure``), so a simulated
machine of the study commissioned this way runs as the workflow's run of that pair does.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from ..base.runtime import config_hash, write_atomic
from ..control.identification import measurement_std
from ..control.ilc import (
    ILCRun,
    ILCSettings,
    ILCState,
    ilc_next,
    ilc_start,
    iterations_to_converge,
    measure,
)
from ..control.model import ModelParams
from ..control.ocp import ControlStep, CorrectionStep
from ..control.plant import Experiment, Plant, PlantParams, Structure
from ..control.tasks import Task, tau_from_p
from ..learning.burner import default_parameters
from ..learning.identify import fit_burner_run, fit_prior, fit_structures, fitted_machine
from ..learning.virtual import machine_entry
from ..study.baselines import drive_start
from ..study.config import validate
from ..study.configfiles import load_config, merged
from ..study.misfit import MISFIT_WARNING, misfit_sigmas
from ..study.pairs import make_plant, pair_config, pair_record, plant_structure, run_pair
from ..study.runfile import dumps
from ..study.twin import twin_plant
from .files import (
    BURNER_TRIAL,
    InputError,
    Measured,
    Trial,
    file_sha256,
    plan_id,
    read_json,
    read_measured,
)
from .solvers import SolverCache

ROOT = Path(__file__).resolve().parents[4]  # the repository: config/, workflow/
MACHINE_KIND = "hotstart machine"
STATE_KIND = "hotstart commissioning state"
# The starts: the study measures twin best (docs/evidence.md); network needs a study's model.
STARTS = ("twin", "identified", "network", "benchmark")


class SolveFailed(RuntimeError):
    """An optimization step failed after its retry; nothing of the step was written."""


@dataclass
class Study:
    """The study's settings the procedure runs with (P-hat, N, dt, the ILC and the fit) and its
    compiled solvers."""

    config: dict
    solvers: SolverCache
    progress: Callable[[str], None] = field(default=lambda line: None)
    _steps: tuple[ControlStep, CorrectionStep] | None = field(default=None, repr=False,
                                                             compare=False)

    @classmethod
    def load(cls, configfiles: tuple[str | Path, ...] = (), solver_dir: str | Path | None = None,
             progress: Callable[[str], None] | None = None) -> Study:
        """The repository's config files (``config/config.yaml``, ``config/evidence.yaml``) with
        ``configfiles`` merged over them, validated as the workflow validates them (``InputError``
        naming the key)."""
        config = load_config(ROOT)
        for name in configfiles:
            try:
                with open(name) as fh:
                    config = merged(config, yaml.safe_load(fh) or {})
            except OSError as exc:
                raise InputError(f"{name}: cannot be read ({exc.strerror})") from exc
        try:
            validate(config, ROOT / "workflow" / "schemas" / "config.schema.yaml")
        except ValueError as exc:
            raise InputError(f"config: {exc}") from exc
        progress = progress or (lambda line: None)
        return cls(config, SolverCache(config, solver_dir, progress), progress)

    @property
    def n(self) -> int:
        return int(self.config["N"])

    @property
    def dt(self) -> float:
        return float(self.config["dt"])

    @property
    def model(self) -> ModelParams:
        return ModelParams.from_dict(self.config["model"])

    @property
    def settings(self) -> ILCSettings:
        return ILCSettings.from_config(self.config["ilc"])

    @property
    def stroke(self) -> float:
        """The slider's stroke on P-hat [m]: twice the crank."""
        return 2 * self.model.l1

    @property
    def fit_config(self) -> dict:
        """The config of the fit, as rule ``identify`` has it: the consistent simulator's."""
        return {**self.config, "simulator": {**self.config["simulator"],
                                             "fidelity": "consistent"}}

    def sha256(self) -> str:
        """The digest of the config parts the procedure's results depend on."""
        keys = ("N", "dt", "model", "ilc", "simulation", "simulator", "example_task")
        return config_hash({**{k: self.config[k] for k in keys},
                            "identification": self.config["evidence"]["reading"][
                                "identification"]})

    def steps(self) -> tuple[ControlStep, CorrectionStep]:
        """The ILC's control and correction steps, compiled (loaded once per study)."""
        if self._steps is None:
            ilc = self.config["ilc"]
            args = (self.n, self.dt, int(ilc["model_substeps"]), int(ilc["ipopt_max_iter"]),
                    float(ilc["ipopt_tol"]))
            dual = ilc["warm_start"] == "primal_dual"
            self._steps = (ControlStep(*args, library=self.solvers.step("control_step"),
                                       dual_warm_start=dual),
                           CorrectionStep(*args, library=self.solvers.step("correction_step"),
                                          dual_warm_start=dual))
        return self._steps

    def control_step(self) -> ControlStep:
        return self.steps()[0]


def read_measured_file(study: Study, path: str | Path) -> Measured:
    """A measured file of the study's N and dt, checked (``files.read_measured``)."""
    return read_measured(path, study.n, study.dt, study.stroke)


def burner_parameters(study: Study) -> tuple[np.ndarray, np.ndarray]:
    """The burner run's (p, theta_ref), as rules ``burner_run`` and ``identify`` compute them
    (the control step with its default IPOPT settings)."""
    control = ControlStep(study.n, study.dt, int(study.config["ilc"]["model_substeps"]),
                          library=study.solvers.step("control_step"))
    return default_parameters(control, study.model, Task.from_dict(study.config["example_task"]))


def burner_input(study: Study) -> Trial:
    """The burner run's trial: the benchmark initialization of the study's reference task
    (``example_task``), the same for every machine of the P-hat product."""
    p, theta_ref = burner_parameters(study)
    reference = Task.from_dict(study.config["example_task"])
    return Trial(BURNER_TRIAL, burner_plan(study), tau_from_p(p, reference, study.n), theta_ref)


def burner_plan(study: Study) -> str:
    """The burner run's plan: one per study config."""
    return plan_id("burner", study.sha256())


@dataclass
class Reading:
    """A machine as its burner run reads it: the fit document, the machine and the warnings."""

    fit: dict  # ``Identified.to_dict``
    machine: PlantParams
    warnings: list[str]
    burner: np.ndarray  # the measured burner run's x_slider [m] (a network's input)

    def to_dict(self, study: Study, source: str | None = None) -> dict:
        return {"kind": MACHINE_KIND, "config_sha256": study.sha256(), "burner_run": source,
                "fit": self.fit, "warnings": self.warnings,
                "machine": machine_entry(self.machine, 0),
                "burner_x_slider": [float(v) for v in self.burner]}

    @classmethod
    def from_file(cls, study: Study, path: str | Path) -> tuple[Reading, str]:
        """A machine file and its SHA-256; ``InputError`` for another config's file."""
        doc = read_json(path, MACHINE_KIND)
        if doc.get("config_sha256") != study.sha256():
            raise InputError(f"{path}: read with another study config (config_sha256 "
                             f"{str(doc.get('config_sha256'))[:12]}, this one "
                             f"{study.sha256()[:12]})")
        machine = fitted_machine(study.fit_config["simulator"], study.model, doc["fit"])
        return (cls(doc["fit"], machine, list(doc["warnings"]),
                    np.asarray(doc["burner_x_slider"], dtype=float)), file_sha256(path))


def fit_warnings(study: Study, fit: dict) -> list[str]:
    """What makes a fit doubtful: a misfit beyond the measurement's noise, a parameter at the
    edge of its search range, the delay at the edge of the delays tried, a failed fit."""
    sim = study.fit_config["simulator"]
    sigma = measurement_std(int(sim["plant_extras"]["cpr"]), study.model.l1)
    out = []
    delay = int(fit["delay_ticks"])
    misfit = misfit_sigmas(fit, sigma)
    if misfit > MISFIT_WARNING:
        out.append(f"misfit: the fitted run misses the measured one by {misfit:.2f} "
                   f"measurement standard deviations (rms), above {MISFIT_WARNING}: the model "
                   f"class may not fit this machine")
    prior = fit_prior(study.fit_config)
    for name, lo, hi in zip(prior.names, prior.lower, prior.upper, strict=True):
        value = float(fit["parameters"][name])
        if min(value - lo, hi - value) <= 1e-3 * (hi - lo):
            out.append(f"edge: {name} = {value:.6g} is at the edge of its search range "
                       f"[{lo:.6g}, {hi:.6g}]")
    lo, hi = (int(d) for d in study.config["evidence"]["reading"]["identification"][
        "delay_ticks"])
    if delay in (lo, hi) and lo != hi:
        out.append(f"edge: the delay of {delay} ticks is at the edge of the delays tried "
                   f"({lo}..{hi})")
    if not fit["success"]:
        out.append(f"fit: the least-squares fit did not converge ({fit['status']})")
    return out


def identify_machine(study: Study, burner: Measured) -> Reading:
    """The machine read from its measured burner run, as rule ``identify`` reads it."""
    if burner.trial != BURNER_TRIAL or burner.plan != burner_plan(study):
        raise InputError(f"the measured file answers trial {burner.trial} (plan "
                         f"{burner.plan}), not the burner run (trial {BURNER_TRIAL}, plan "
                         f"{burner_plan(study)})")
    default = burner_parameters(study)
    structures = fit_structures(study.config)
    rollouts = {s.key: study.solvers.rollout(s) for s in structures}
    sensitivities = {s.key: study.solvers.sensitivity(s) for s in structures}
    study.progress(f"fitting the burner run at {len(structures)} delays "
                   f"({structures[0].delay_ticks}..{structures[-1].delay_ticks} ticks)")
    t0 = time.perf_counter()

    def progress(delay: int, objective: float) -> None:
        study.progress(f"  delay {delay} ticks: objective {objective:.6g} "
                       f"({time.perf_counter() - t0:.1f} s)")

    fit = fit_burner_run(study.fit_config, burner.x_slider, default, rollouts, sensitivities,
                         progress).to_dict()
    machine = fitted_machine(study.fit_config["simulator"], study.model, fit)
    return Reading(fit, machine, fit_warnings(study, fit), np.array(burner.x_slider))


def twin(study: Study, reading: Reading) -> Plant:
    """The machine's digital twin: the reading simulated noise-free (``study.twin``)."""
    pc = _pair(study, Task.from_dict(study.config["example_task"]))
    structure = Structure.of(reading.machine, int(study.config["simulation"]["substeps_per_tick"]))
    return twin_plant(pc, reading.fit, study.fit_config["simulator"],
                      [study.solvers.rollout(structure)])


def _pair(study: Study, task: Task) -> dict:
    """A pair config of a user's machine: the study's settings and the task; system and task
    number 0 (they seed only a machine that varies from trial to trial)."""
    keys = ("seed", "N", "dt", "model", "ilc", "simulation")
    return {**{k: study.config[k] for k in keys}, "system": 0, "task_number": 0,
            "task": task.to_dict()}


def start_parameters(study: Study, reading: Reading, task: Task, method: str = "twin",
                     network: str | Path | None = None
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """The first trial's (p, theta_ref, alpha) of ``method``: ``twin`` (the twin's ILC run's
    last iteration, alpha included), ``identified`` (the drive-aware control step on the
    reading; alpha None), ``network`` (a burner-run network of a study, the file ``network``,
    on the measured burner run; alpha None) or ``benchmark`` (None, None, None: the ILC's own
    first step)."""
    return _start_parameters(study, reading, task, method, network)[:3]


def twin_run(study: Study, reading: Reading, task: Task) -> ILCRun:
    """The benchmark ILC run of ``task`` on the reading's digital twin, noise-free, with the
    study's ILC settings (rule ``twin_ilc``'s run; ``SolveFailed`` if a solve fails)."""
    control, correction = study.steps()
    study.progress(f"running the ILC on the twin ({study.settings.iterations} simulated "
                   f"trials)")
    run = run_pair(_pair(study, task), control, correction, None, twin(study, reading))
    if run.failed:
        raise SolveFailed(f"the twin's ILC run failed: {run.solves[-1]}")
    return run


def twin_record(study: Study, task: Task, run: ILCRun) -> dict:
    """The twin's run as a run file's record, as rule ``twin_ilc`` writes it (system and task
    number 0: a user's machine)."""
    return pair_record(_pair(study, task), run, method="twin")


def _start_parameters(study: Study, reading: Reading, task: Task, method: str,
                      network: str | Path | None
                      ) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None,
                                 ILCRun | None]:
    """``start_parameters`` and the twin's run it came from (None for the other starts)."""
    if method == "benchmark":
        return None, None, None, None
    if method == "network":
        if network is None:
            raise InputError("--network: the network start needs a study's network file "
                             "(results/models/network*.pt)")
        return (*network_start(network, reading.burner, task), None, None)
    if network is not None:
        raise InputError(f"--network is for the network start, not {method!r}")
    if method == "identified":
        sim = study.config["simulator"]
        tps = int(study.config["simulation"]["ticks_per_sample"])
        d = int(reading.machine.delay_ticks)
        from ..control.drive_ocp import DriveControlStep

        step = DriveControlStep(study.n, study.dt, int(sim["ocp_substeps"]),
                                library=study.solvers.drive(d), delay_ticks=d,
                                ticks_per_sample=tps)
        try:
            sol = drive_start(step, task, reading.machine, (study.model.l1, study.model.l2))
        except ValueError as exc:
            raise SolveFailed(str(exc)) from exc
        return sol.p, sol.theta_ref, None, None
    if method == "twin":
        run = twin_run(study, reading, task)
        last = run.iterations[-1]  # a run that did not fail has the whole budget
        return last.p, last.theta_ref, last.alpha, run
    raise InputError(f"--method: {method!r} is not one of {', '.join(STARTS)}")


@dataclass
class Session:
    """A commissioning in progress: the machine, the task, the start, the state before the
    next trial, and every trial's outcome so far (what the state file holds)."""

    machine_sha256: str
    config_sha256: str
    task: Task
    method: str
    budget: int
    state: ILCState | None
    history: list[dict] = dataclasses.field(default_factory=list)
    solves: list[dict] = dataclasses.field(default_factory=list)

    @property
    def done(self) -> bool:
        return self.state is None

    def plan(self) -> str:
        """The identifier of the trial the state plans next."""
        s = self.state
        return plan_id(self.machine_sha256, self.config_sha256, self.task.to_dict(), self.method,
                       s.trial, s.p, s.theta_ref)

    def to_dict(self) -> dict:
        return {"kind": STATE_KIND, "machine_sha256": self.machine_sha256,
                "config_sha256": self.config_sha256, "task": self.task.to_dict(),
                "method": self.method, "budget": self.budget,
                "next_trial": None if self.state is None else self.state.trial,
                "plan": None if self.state is None else self.plan(),
                "history": self.history, "solves": self.solves,
                "state": None if self.state is None else self.state.to_dict()}

    @classmethod
    def from_file(cls, study: Study, path: str | Path) -> Session:
        """A state file; ``InputError`` for another config's file."""
        doc = read_json(path, STATE_KIND)
        if doc["config_sha256"] != study.sha256():
            raise InputError(f"{path}: made with another study config (config_sha256 "
                             f"{doc['config_sha256'][:12]}, this one {study.sha256()[:12]})")
        state = None if doc["state"] is None else ILCState.from_dict(doc["state"])
        return cls(doc["machine_sha256"], doc["config_sha256"], Task.from_dict(doc["task"]),
                   doc["method"], int(doc["budget"]), state, list(doc["history"]),
                   list(doc["solves"]))

    def next_trial(self, n: int) -> Trial | None:
        """The trial the state plans next (None when the budget is spent)."""
        if self.state is None:
            return None
        return Trial(self.state.trial, self.plan(), tau_from_p(self.state.p, self.task, n),
                     self.state.theta_ref)


def network_start(path: str | Path, burner: np.ndarray,
                  task: Task) -> tuple[np.ndarray, np.ndarray]:
    """(p, theta_ref) of a study's burner-run network (``predict_burner``, as rule ``predict``
    runs it) on a machine's burner run; ``InputError`` for a file that is not one."""
    import torch  # only this start needs it

    from ..learning.network import TrainedNetwork
    from ..study.predict import predict_burner

    try:
        net = TrainedNetwork.from_state(torch.load(path, weights_only=True))
    except (OSError, RuntimeError, KeyError, TypeError) as exc:
        raise InputError(f"{path}: not a network file of the study ({exc})") from exc
    entry = predict_burner(net, {0: burner}, [(0, 1)], [task.to_dict()])["pairs"][0]
    return np.asarray(entry["p"], dtype=float), np.asarray(entry["theta_ref"], dtype=float)


def start(study: Study, reading: Reading, task: Task, method: str = "twin",
          machine_sha256: str = "", network: str | Path | None = None,
          twin_run_file: str | Path | None = None) -> tuple[Session, Trial]:
    """The commissioning of ``task`` on the machine of ``reading``, from ``method``'s start
    (``network``: the network file of the network start): the session before trial 1 and
    trial 1 to play. ``twin_run_file``: where the twin start writes its twin's run (a run file,
    as rule ``twin_ilc``'s), once the first control step has succeeded."""
    if twin_run_file is not None and method != "twin":
        raise InputError(f"--twin-run is for the twin start, not {method!r}")
    p, theta_ref, alpha, run = _start_parameters(study, reading, task, method, network)
    init = None if p is None else (p, theta_ref)
    state, solves = ilc_start(task, study.model, study.control_step(), init, alpha)
    if state is None:
        raise SolveFailed(f"the first control step failed: {solves[-1]}")
    if twin_run_file is not None:
        write_atomic(twin_run_file, dumps(twin_record(study, task, run)))
    session = Session(machine_sha256, study.sha256(), task, method,
                      study.settings.iterations, state, [], solves)
    return session, session.next_trial(study.n)


@dataclass
class StepResult:
    """One ILC step: the trial's outcome, the verdict, the session after it, the next trial."""

    trial: int
    E: float
    J: float
    nu: np.ndarray
    verdict: str  # "converged", "not yet" (trials left) or "never converged" (budget spent)
    converged_at: int | None  # the first trial from which the rule holds, against this trial
    session: Session
    next_trial: Trial | None


def verdict(J: list[float], nu: list[np.ndarray], budget: int,
            settings: ILCSettings) -> tuple[str, int | None]:
    """The convergence rule after the trials so far (``control.ilc.iterations_to_converge``
    against the latest trial's J). Before the budget is spent, "converged" once the rule holds
    over at least two trials, the latest included; at the budget, the study's own count."""
    first = iterations_to_converge(J, nu, settings.cost_tolerance, settings.nu_tolerance)
    if len(J) >= budget:
        return ("converged", first) if first is not None else ("never converged", None)
    if first is not None and first < len(J):
        return "converged", first
    return "not yet", first


def ilc_step(study: Study, session: Session, measured: Measured) -> StepResult:
    """One ILC step, rig in the loop: the measured trial's J and nu, the rule's verdict and the
    next trial (the model correction step on the measured angle and torque, then the control
    step). ``InputError`` for a measured file of another trial, task or machine."""
    if session.state is None:
        raise InputError(f"the commissioning is done: its {session.budget} trials are "
                         f"measured")
    expected = session.plan()
    if measured.trial != session.state.trial or measured.plan != expected:
        raise InputError(f"the measured file answers trial {measured.trial} of plan "
                         f"{measured.plan}; the state waits for trial {session.state.trial} "
                         f"of plan {expected} (another trial, task or machine?)")
    task, state = session.task, session.state
    exp = Experiment(theta=measured.theta, x_slider=measured.x_slider, tau=measured.tau,
                     tau_ff=tau_from_p(state.p, task, study.n), theta_crank=np.full(study.n,
                                                                                   np.nan),
                     x_slider_true=np.full(study.n, np.nan), ticks={})
    it = measure(exp, state, task, study.settings.gamma)
    history = [*session.history, {"trial": state.trial, "plan": expected, "E": it.E, "J": it.J,
                                  "nu": [float(v) for v in it.nu]}]
    J = [h["J"] for h in history]
    nu = [np.asarray(h["nu"]) for h in history]
    word, first = verdict(J, nu, session.budget, study.settings)
    solves = list(session.solves)
    nxt = None
    if state.trial < session.budget:
        control, correction = study.steps()
        nxt, step_solves = ilc_next(state, exp, study.model, task, control, correction,
                                    study.settings)
        solves.extend(step_solves)
        if nxt is None:
            raise SolveFailed(f"after trial {state.trial}: {step_solves[-1]}")
    new = dataclasses.replace(session, state=nxt, history=history, solves=solves)
    return StepResult(state.trial, it.E, it.J, it.nu, word, first, new,
                      new.next_trial(study.n))


def study_machine(study: Study, system: int) -> dict:
    """The pair config (task 1) of one of the study's machines, for ``simulate_trial``."""
    try:
        return pair_config(study.config, system, 1)
    except KeyError as exc:
        raise InputError(f"--system: {exc.args[0]}") from exc


def simulate_trial(study: Study, trial: Trial, system: int | None = None,
                   reading: Reading | None = None, task_number: int = 0) -> Measured:
    """A simulated rig playing ``trial``: one of the study's machines (``system``, with the
    study's trial-to-trial variation, the trial seeded as the workflow seeds it:
    [seed, system, task_number, trial]) or the twin of ``reading`` (noise-free)."""
    if (system is None) == (reading is None):
        raise ValueError("simulate_trial: give a system or a reading, one of them")
    if system is not None:
        pc = study_machine(study, system)
        plant = make_plant(pc, study.solvers.rollout(plant_structure(pc)))
        seed = [int(study.config["seed"]), int(system), int(task_number), int(trial.trial)]
    else:
        plant, seed = twin(study, reading), None
    exp = plant.run(trial.tau_ff, trial.theta_ref, seed)
    return Measured(trial.trial, trial.plan, exp.theta, exp.x_slider, exp.tau)
