import copy
import functools
import hashlib
import json
import os
import re
import shlex
import sys
import types
from pathlib import Path

from snakemake.settings.types import DeploymentMethod
from snakemake.utils import validate

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))

from hotstart.base.closure import module_closure, module_path  # noqa: E402
from hotstart.learning.identify import fit_structures, rounding_std  # noqa: E402
from hotstart.learning.virtual import virtual_root_config  # noqa: E402
from hotstart.learning.simulator import (  # noqa: E402
    burner_method,
    method_fidelity,
    priors,
    rollout_structures,
    with_prior,
)
from hotstart.study.config import ConfigError, build_systems, check_config  # noqa: E402
from hotstart.study.config import validate as validate_config  # noqa: E402
from hotstart.study.difficulty import setting_config  # noqa: E402
from hotstart.study.fleet import fleet_document, is_generated  # noqa: E402
from hotstart.study.noise import with_fleet_noise  # noqa: E402
from hotstart.study.pairs import (  # noqa: E402
    example_task_number,
    pair_config,
    plant_structure,
    system_ids,
    task_numbers,
)
from hotstart.study.split import split_document  # noqa: E402
from hotstart.study.twin import LAST_ITERATION_METHODS  # noqa: E402

validate(config, schema="../schemas/config.schema.yaml")
RAW_CONFIG = copy.deepcopy(config)  # as written: the difficulty settings start from its machines
# A generated fleet replaces the hand-written systems; either is then set to the fleet's
# mismatch and variation (fleet/mismatch, fleet/variation), and validated as if written.
build_systems(config)
if config["systems"] != RAW_CONFIG["systems"]:
    validate(config, schema="../schemas/config.schema.yaml")
check_config(config)
PAPER_FLEET = not is_generated(config)  # the paper's values stand beside its own machines only

SYSTEMS = system_ids(config)
TASKS = [f"{k:02d}" for k in task_numbers(config)]
EXAMPLE_SYSTEM = int(config["example_system"])
EXAMPLE_TASK = f"{example_task_number(config):02d}"
# Relative to the working directory: absolute input paths would make a moved or copied study
# rerun every job ("Set of input files has changed").
SCRIPTS = Path(os.path.relpath(Path(workflow.basedir) / "workflow" / "scripts"))
LIBRARY = SCRIPTS / "hotstart"
STUDY_ENV = "../envs/study.yaml"
SPLIT = split_document(config)  # a pure function of the config: every job is planned up front
EVIDENCE = config["evidence"]

# Study roots: results/ holds the config's study; each generated fleet of the evidence
# (evidence/fleets) is a study root of its own, results/evidence/fleets/fleet{seed}/, laid out
# like results/ (benchmark, burner, simulated, models, predictions, hotstart). Its config is the
# config with the fleet's machines drawn, and is built and validated when first used.
FLEETS = EVIDENCE["fleets"]
FLEET_SEEDS = [int(s) for s in FLEETS["seeds"]]
SCHEMA = Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml"
# Each setting of the benchmark's difficulty (evidence/difficulty) is a study root too,
# results/evidence/difficulty/{setting}/: the config's machines as written (or drawn) at that
# setting's fleet/mismatch and fleet/variation.
DIFFICULTY = EVIDENCE["difficulty"]["settings"]
# The benchmark-difficulty table's settings: all, unless evidence/difficulty/benchmark names some.
BENCHMARK_SETTINGS = EVIDENCE["difficulty"].get("benchmark") or list(DIFFICULTY)
CALIBRATION = EVIDENCE["calibration"]  # its candidates are difficulty settings
CALIBRATED = CALIBRATION["chosen"]  # the calibrated fleet's setting, once chosen
UNMODELLED_LEVELS = EVIDENCE["unmodelled"]  # its candidates are difficulty settings
# Table I along the difficulty: the study's machines and generated fleets at each level (a
# difficulty setting); generated fleets at a setting have roots
# results/evidence/difficulty/{setting}/fleets/fleet{seed}.
LEVELS = list(EVIDENCE["difficulty"]["levels"])
DIFFICULTY_FLEET_SEEDS = sorted(
    {
        int(s)
        for s in (
            *CALIBRATION["fleet_seeds"],
            *EVIDENCE["difficulty"]["fleet_seeds"],
            *UNMODELLED_LEVELS["fleet_seeds"],
        )
    }
)


def difficulty_root(name):
    """The study root of the difficulty setting ``name``."""
    return f"results/evidence/difficulty/{name}"


def neutral_setting(name):
    """Whether the difficulty setting ``name`` leaves the config's machines as they are (its
    roots would then repeat results/ and evidence/fleets)."""
    return setting_config(RAW_CONFIG, DIFFICULTY[name])["fleet"] == RAW_CONFIG["fleet"]


def level_root(name):
    """The study of the config's machines at the difficulty setting ``name`` (results/ itself
    at a neutral setting)."""
    return "results" if neutral_setting(name) else difficulty_root(name)


def level_fleet_root(name, seed):
    """The generated fleet ``seed`` at the difficulty setting ``name`` (the fleet of
    evidence/fleets at a neutral setting, when it is one of them)."""
    if neutral_setting(name) and int(seed) in FLEET_SEEDS:
        return fleet_root(seed)
    return f"{difficulty_root(name)}/fleets/fleet{int(seed)}"


def hardness_outputs():
    """The evidence at other difficulties, once configured: Table I at the calibrated setting
    (evidence/calibration/chosen set) and along the difficulty (evidence/difficulty/levels)."""
    out = ["results/evidence/calibrated.md"] if CALIBRATED is not None else []
    if LEVELS:
        out += ["results/evidence/difficulty_summary.md"]
        out += expand("results/evidence/difficulty_savings.{ext}", ext=["png", "pdf"])
    return out


def unmodelled_outputs():
    """The starts on the machines the simulator cannot be, once their levels are chosen
    (evidence/unmodelled/chosen set)."""
    if not UNMODELLED_LEVELS["chosen"]:
        return []
    return ["results/evidence/unmodelled.md", "results/evidence/unmodelled_misfit.md"]


def chosen_setting():
    """The calibrated fleet's setting (evidence/calibration/chosen); an error names the key
    while it is not written."""
    if CALIBRATED is None:
        raise ConfigError(
            "config key 'evidence/calibration/chosen' is not set: run "
            "`snakemake --cores 2 evidence_calibration` and write its pick there"
        )
    return CALIBRATED


def calibrated_inputs(wildcards):
    """Table I of the study's machines and of each generated fleet at the calibrated setting."""
    name = chosen_setting()
    return {
        "calibration": "results/evidence/calibration.csv",  # refuses a chosen not the pick
        "study": f"{level_root(name)}/table1_evidence.csv",
        "fleets": [
            f"{level_fleet_root(name, s)}/table1_evidence.csv" for s in CALIBRATION["fleet_seeds"]
        ],
    }


def along_inputs(wildcards):
    """Per level: Table I and the benchmark dataset of the study's machines and of each
    generated fleet."""
    if not LEVELS:
        raise ConfigError(
            "config key 'evidence/difficulty/levels' is empty: Table I along the "
            "difficulty needs at least one level"
        )
    roots = [
        root
        for name in LEVELS
        for root in (
            level_root(name),
            *[level_fleet_root(name, s) for s in EVIDENCE["difficulty"]["fleet_seeds"]],
        )
    ]
    return {
        "tables": [f"{root}/table1_evidence.csv" for root in roots],
        "datasets": [f"{root}/benchmark/dataset.csv" for root in roots],
    }


# The held-out virtual machines of the consistent simulator as a study root of their own, on a few
# of the config's tasks (evidence/reading/virtual_tasks): every such pair a validation pair,
# hot-started by the default split's networks (the reading evidence).
VIRTUAL_ROOT = "results/evidence/reading/virtual"
VIRTUAL_SYSTEMS = list(range(1, int(EVIDENCE["reading"]["virtual_machines"]) + 1))


def fleet_root(seed):
    """The study root of the generated fleet with seed ``seed``."""
    return f"results/evidence/fleets/fleet{int(seed)}"


def fleet_config(seed, base=None):
    """The config of one generated fleet: the paper's protocol on ``FLEETS['machines']`` drawn
    machines (``FLEETS['train_systems']`` train), with the fleet's seed as fleet, split, network
    and simulator seed; the simulator's priors stay those of ``base`` (the config's)."""
    seed, base = int(seed), config if base is None else base
    evidence = {
        **EVIDENCE,
        "fleets": {**FLEETS, "seeds": []},
        "split_seeds": [seed],
        "fraction_splits": 1,
        "fidelities": [f for f in EVIDENCE["fidelities"] if f != "plant"],
        "priors": {},
        # the prior-shift sweep is the config's own: no prior to try the fleet's data under
        "reading": {
            **EVIDENCE["reading"],
            "fleet_data": {**EVIDENCE["reading"]["fleet_data"], "priors": []},
        },
    }
    return {
        **base,
        "fleet": {**base["fleet"], "machines": int(FLEETS["machines"]), "seed": seed},
        "split": {**base["split"], "seed": seed, "train_systems": FLEETS["train_systems"]},
        "network": {**base["network"], "seed": seed},
        "simulator": {**base["simulator"], "seed": seed},
        "evidence": evidence,
    }


def setting_root_config(name, base, where):
    """``base`` (as written) at the difficulty setting ``name``, validated; an error names
    ``where``."""
    cfg = setting_config(base, DIFFICULTY[name])
    try:
        validate_config(cfg, SCHEMA)
    except ConfigError as exc:
        raise ConfigError(f"config key '{where}': {exc}") from None
    return cfg


@functools.lru_cache(maxsize=None)
def root_config(root):
    """The config of a study root: the config itself for results/, else the fleet's or the
    difficulty setting's (the study's machines or a generated fleet at that setting), its
    machines drawn or set and validated (schema, cross-key checks) like written ones; a
    generated fleet whose machines vary meets its own trial noise (``study.noise``)."""
    if root == "results":
        return config
    if root == VIRTUAL_ROOT:
        cfg = virtual_root_config(config)
        validate_config(cfg, SCHEMA)
        return cfg
    m = re.fullmatch(r"results/evidence/difficulty/([^/]+)(?:/fleets/fleet(\d+))?", root)
    if m is not None and m[1] in DIFFICULTY:
        where = f"evidence/difficulty/settings/{m[1]}"
        if m[2] is None:
            return setting_root_config(m[1], RAW_CONFIG, where)
        if int(m[2]) in DIFFICULTY_FLEET_SEEDS:
            cfg = setting_root_config(m[1], fleet_config(m[2], RAW_CONFIG), where)
            return with_fleet_noise(cfg, int(m[2]))
    m = re.fullmatch(r"results/evidence/fleets/fleet(\d+)", root)
    if m is None or int(m[1]) not in FLEET_SEEDS:
        raise ValueError(
            f"not a study root: {root!r} (evidence/fleets/seeds: {FLEET_SEEDS}; "
            f"evidence/difficulty/settings: {list(DIFFICULTY)}; their fleets' seeds: "
            f"{DIFFICULTY_FLEET_SEEDS})"
        )
    cfg = with_fleet_noise(fleet_config(int(m[1])), int(m[1]))
    validate_config(cfg, SCHEMA)
    return cfg


# A study folder under a root of its own (a fleet, a difficulty setting, a fleet at a setting).
ROOT_PREFIX = re.compile(
    r"results/evidence/(fleets/fleet\d+|difficulty/[a-z0-9][a-z0-9_.+-]*(/fleets/fleet\d+)?"
    r"|reading/virtual)"
)


def root_of(study):
    """The study root a study folder belongs to: its fleet's or setting's folder, else
    results."""
    m = ROOT_PREFIX.match(study)
    return m[0] if m else "results"


def wildcard_root(wildcards):
    """The study root of a job: its ``root`` wildcard, or the root of its ``study``."""
    return wildcards.root if hasattr(wildcards, "root") else root_of(wildcards.study)


@functools.lru_cache(maxsize=None)
def root_systems(root):
    """System ids of a study root."""
    return system_ids(root_config(root))


def root_systems_param(wildcards):
    """System ids of a job's study root (a params value)."""
    return root_systems(wildcard_root(wildcards))


FLEET_SYSTEMS = (
    list(range(1, int(FLEETS["machines"]) + 1)) if FLEET_SEEDS or DIFFICULTY_FLEET_SEEDS else []
)


wildcard_constraints:
    system="|".join(str(s) for s in sorted({*SYSTEMS, *FLEET_SYSTEMS, *VIRTUAL_SYSTEMS})),
    task="|".join(TASKS),
    step=r"control_step|correction_step|drive_control_step_d\d+",
    structure=r"d\d+_k\d+_[a-z_]+",
    substeps=r"\d+",
    shard=r"\d+",
    method=r"(hybrid_(p|theta)_)?(direct|burner(_[a-z0-9_]+(-[a-z0-9_]+)?)?|copy)|mean|oracle"
    + r"|segment[0-9.]+|transfer|drive_model(-[a-z0-9_]+)?|true_model|identified(_k\d+)?(-[a-z0-9_]+)?"
    + r"|param_network(-[a-z0-9_]+)?|oracle_alpha|twin(_no_alpha|_param_network)?",
    study=r"results(/evidence/split\d+_k\d+|/evidence/fleets/fleet\d+"
    + r"|/evidence/difficulty/[a-z0-9][a-z0-9_.+-]*(/fleets/fleet\d+)?|/evidence/reading/virtual)?",
    root=r"results(/evidence/fleets/fleet\d+"
    + r"|/evidence/difficulty/[a-z0-9][a-z0-9_.+-]*(/fleets/fleet\d+)?|/evidence/reading/virtual)?",
    # the prior-shift sweep's names spelled out: a name does not swallow a suffix such as _w100
    fidelity=r"approximate|plant|consistent(-("
    + "|".join(re.escape(name) for name in config["evidence"]["priors"])
    + r"))?(_n\d+)?",
    weight=r"\d+",
    fit=r"identified(_k\d+)?(-[a-z0-9_]+)?",
    repeat=r"[1-9]\d*",
    lam=r"[0-9.]+",


def solver(step, substeps):
    """The compiled NLP of an ILC step with ``substeps`` RK4 steps per sample (one for every
    study root)."""
    return f"results/solvers/{step}_rk{substeps}.so"


# Relative size of each step's NLP at equal RK4 substeps (its compile time grows with it).
STEP_SIZE = {"correction_step": 0, "control_step": 1, "drive_control_step": 2}


def compile_priority(wildcards):
    """Longest compile first, so that the two cores finish the build stage together: gcc time
    grows with the RK4 substeps and the step's NLP (correction_step_rk1 2.7-3.3 s,
    control_step_rk1 3.5-3.7 s, control_step_rk2 6.1-9.0 s: benchmarks/speed.py, three runs)."""
    step = re.sub(r"_d\d+$", "", wildcards.step)  # drive_control_step_d{delay}
    return 10 * int(wildcards.substeps) + STEP_SIZE[step]


# The order of the stages on a few cores: of the ready jobs, Snakemake starts those of highest
# priority first. The compiles come first (compile_priority, 10 and above); then the long chain
# to the networks' predictions: the training data (simulated shards, burner runs, benchmark runs),
# the models, their predictions; the thousands of short hot-start ILC jobs (priority 0, like the
# tables and figures) fill the cores around that chain instead of holding it back. With more
# ready jobs than the profile's scheduler-subsample (500), a round ranks a random 500 of them: a
# ready job of a higher stage is in it with probability 500/N, so it waits a few rounds (a round
# per finished job, several a second), not for the hot starts to end.
STAGE_PRIORITY = {"training data": 3, "models": 2, "predictions": 1}


def drive_solver(delay_ticks):
    """The compiled drive-aware control step of a drive delay (the consistent labels)."""
    return solver(f"drive_control_step_d{int(delay_ticks)}", config["simulator"]["ocp_substeps"])


ILC_SOLVERS = {
    "control": solver("control_step", config["ilc"]["model_substeps"]),
    "correction": solver("correction_step", config["ilc"]["model_substeps"]),
}


def rollout(structure):
    """The compiled closed-loop rollout of a plant structure (``plant.Structure.key``), shared
    like the solvers."""
    return f"results/solvers/rollout_{structure.key}.so"


def sensitivity(structure):
    """The compiled sensitivities of the fit's run of a plant structure (``build_sensitivity``)."""
    return f"results/solvers/sensitivity_{structure.key}.so"


@functools.lru_cache(maxsize=None)
def root_rollouts(root):
    """The compiled rollout of each machine of a study root, by system id."""
    cfg = root_config(root)
    return {s: rollout(plant_structure(pair_config(cfg, s, 1))) for s in root_systems(root)}


ROLLOUTS = root_rollouts("results")


def pair_rollout(wildcards):
    """The compiled rollout of a pair's machine."""
    return root_rollouts(wildcard_root(wildcards))[int(wildcards.system)]


@functools.lru_cache(maxsize=None)
def _digest(module):
    """SHA-256 of a library module's source (first 16 hex digits)."""
    return hashlib.sha256(module_path(LIBRARY, module).read_bytes()).hexdigest()[:16]


@functools.lru_cache(maxsize=None)
def library(*modules, script=None):
    """The library modules a job depends on, by content, as a ``params`` value: ``modules`` (the
    ones the rule's script imports, and those it imports lazily and uses) and everything they
    import, each with a digest of its source. A change to one of them reruns the job (Snakemake's
    params trigger). Content, not mtime, so a checkout or a copy that leaves the code as it was
    reruns nothing; and thousands of ILC jobs plan without code files to look up and stat.
    ``script``: the script a rule runs from its shell command (``workflow/scripts/{script}.py``),
    which Snakemake does not track the way it tracks a ``script`` directive's file."""
    digests = {m: _digest(m) for m in module_closure(LIBRARY, modules)}
    if script is not None:
        source = (SCRIPTS / f"{script}.py").read_bytes()
        digests[f"scripts/{script}"] = hashlib.sha256(source).hexdigest()[:16]
    return digests


def benchmark_runs(wildcards):
    """All benchmark run files of a study root, one per machine-task pair."""
    root = wildcard_root(wildcards)
    return expand(
        f"{root}/benchmark/sys{{system}}/task{{task}}.json", system=root_systems(root), task=TASKS
    )


def root_dataset(wildcards):
    """The benchmark dataset of a job's study root."""
    root = wildcard_root(wildcards)
    return {
        "dataset": f"{root}/benchmark/dataset.csv",
        "theta_ref": f"{root}/benchmark/theta_ref.npz",
    }


def root_burner_runs(wildcards):
    """The burner runs of a study root's machines."""
    root = wildcard_root(wildcards)
    return [f"{root}/burner/sys{s}.csv" for s in root_systems(root)]


def root_fleet_document(wildcards):
    """The machines of a study root as the workflow built them (rule fleet)."""
    return fleet_document(root_config(wildcards.root))


def example_run(wildcards=None):
    """The benchmark run of the example task on the example system (Fig. 3, 5, 6)."""
    return f"results/benchmark/sys{EXAMPLE_SYSTEM}/task{EXAMPLE_TASK}.json"


def burner_pair(wildcards):
    """The config parts the burner run of one machine depends on."""
    cfg = root_config(wildcard_root(wildcards))
    pc = pair_config(cfg, int(wildcards.system), example_task_number(cfg))
    return {k: v for k, v in pc.items() if k not in ("task", "task_number")}


SHARDS = list(range(int(config["simulator"]["shards"])))
FIDELITY = config["simulator"]["fidelity"]  # the simulator of method "burner"


PRIORS = config["evidence"]["priors"]  # the prior-shift sweep's fidelities consistent-{name}


def fidelity_simulator(fidelity, root="results"):
    """The simulator section of a fidelity (with its priors, for consistent-{name};
    consistent_n{samples}, consistent-{name}_n{samples}: the consistent simulator's set of that
    size, in shards of the default set's size, whose first ones are the default set's samples)."""
    m = re.fullmatch(r"(consistent(?:-[a-z0-9_]+)?)_n(\d+)", fidelity)
    if m is None:
        return with_prior(root_config(root)["simulator"], fidelity, PRIORS)
    sim = with_prior(root_config(root)["simulator"], m[1], PRIORS)
    per_shard = int(sim["samples"]) // int(sim["shards"])
    return {**sim, "samples": int(m[2]), "shards": int(m[2]) // per_shard}


def simulator_settings(root, fidelity):
    """The config parts a shard of a study root's simulated set of one fidelity depends on."""
    cfg = root_config(root)
    keys = ("N", "dt", "model", "ilc", "simulation", "example_task")
    return {**{k: cfg[k] for k in keys}, "simulator": fidelity_simulator(fidelity, root)}


def simulator_config(wildcards):
    """The config parts a shard of the simulated set of one fidelity depends on."""
    return simulator_settings(wildcard_root(wildcards), wildcards.fidelity)


@functools.lru_cache(maxsize=None)
def simulated_root(root, fidelity):
    """The study root whose simulated set of a fidelity a root's jobs read: results/'s where
    the root's simulator settings are the default study's (machines the simulator cannot be
    leave the simulator as it is: the same shards, byte for byte); for a fleet of a difficulty
    setting, else those of the fleet of its seed (evidence/fleets) or of its setting's root;
    else its own."""
    mine = simulator_settings(root, fidelity)
    homes = ["results"]
    m = re.fullmatch(r"(results/evidence/difficulty/[^/]+)/fleets/fleet(\d+)", root)
    if m is not None:
        if int(m[2]) in FLEET_SEEDS:
            homes.append(f"results/evidence/fleets/fleet{m[2]}")
        homes.append(m[1])
    for home in homes:
        if simulator_settings(home, fidelity) == mine:
            return home
    return root


def shard_files(root, fidelity):
    """All shards of a study root's simulated set of a fidelity, where they are made."""
    home = simulated_root(root, fidelity)
    shards = int(fidelity_simulator(fidelity, root)["shards"])
    return [f"{home}/simulated/{fidelity}/shard{k}.npz" for k in range(shards)]


def simulated_shards(wildcards):
    """All shards of the simulated set of a fidelity (of the job's study root)."""
    return shard_files(wildcard_root(wildcards), wildcards.fidelity)


def root_network(wildcards):
    """The network settings of a job's study root (a fleet's has the fleet's seed)."""
    return root_config(wildcard_root(wildcards))["network"]


def sim_only_network(wildcards):
    """The network settings of the network of the simulated set alone: no real pair."""
    return {**root_network(wildcards), "real_weight": 0.0}


def label_solver(wildcards):
    """The compiled NLP of the simulated set's labels at a fidelity (of the job's study
    root)."""
    sim = fidelity_simulator(wildcards.fidelity, wildcard_root(wildcards))
    if sim["fidelity"] == "consistent":
        return drive_solver(priors(sim)["delay_ticks"])
    return solver("control_step", config["simulator"]["ocp_substeps"])


def simulator_rollouts(wildcards):
    """Compiled rollouts of the virtual machines at a fidelity (of the job's study root)."""
    root = wildcard_root(wildcards)
    sim = {**root_config(root), "simulator": fidelity_simulator(wildcards.fidelity, root)}
    return [rollout(s) for s in rollout_structures(sim)]


def benchmark_pair(wildcards):
    """The config parts the ILC run of one pair depends on."""
    return pair_config(
        root_config(wildcard_root(wildcards)), int(wildcards.system), int(wildcards.task)
    )


# The interpreter of the ILC rules' shell commands: the one running Snakemake, as a script: job
# has it, or the deployed environment's "python" under --sdm conda or apptainer.
PYTHON = (
    "python"
    if set(workflow.deployment_settings.deployment_method)
    & {DeploymentMethod.CONDA, DeploymentMethod.APPTAINER}
    else shlex.quote(sys.executable)
)


def pair_json(wildcards):
    """The pair config of one ILC run as JSON, for its ``shell:`` command (``--pair``)."""
    return json.dumps(benchmark_pair(wildcards), separators=(",", ":"))


# Hot-start studies. A study is one split of the pairs into training and validation pairs, with
# its own models, predictions, hot-started runs and Table I: "results" is the config's split;
# "results/evidence/split{seed}_k{tasks}" one of the evidence sweep (tasks per training system).
METHODS = list(config["hotstart"]["methods"])
DEFAULT_K = int(config["split"]["tasks_per_system"])
CREDIT_METHODS = list(EVIDENCE["credit_methods"])  # baselines that know what the simulator knows
SPLIT_METHODS = [  # what Table I over splits compares; fidelity variants of the burner run
    "direct",
    "copy",
    *[burner_method(f, FIDELITY) for f in EVIDENCE["fidelities"]],
    "oracle",
    *CREDIT_METHODS,
]
PRIOR_NAMES = list(PRIORS)
PRIOR_METHODS = [  # the prior-shift sweep: the consistent network and drive_model per prior
    m for name in PRIOR_NAMES for m in (f"burner_consistent-{name}", f"drive_model-{name}")
]


FLEET_METHODS = [m for m in SPLIT_METHODS if m != burner_method("plant", FIDELITY)]
# Table I along the difficulty, at a level other than the calibrated one: the paper's two
# approaches, the consistent network and the two references (the calibrated level runs all).
LEVEL_METHODS = [
    "direct",
    burner_method("approximate", FIDELITY),
    burner_method("consistent", FIDELITY),
    "oracle",
    "true_model",
]


def is_shared(method):
    """Methods whose starts need no split: one run per pair, shared by every study."""
    return (
        method in ("oracle", "true_model", "twin_param_network", *LAST_ITERATION_METHODS)
        or method.startswith(("drive_model", "identified", "param_network"))
        or method.endswith("_sim_only")
    )


# the paper's two approaches, and the consistent network beside the simulated set's alone
# (docs/evidence.md, "Reading the machine": does it gain from more real pairs?)
FRACTION_METHODS = list(
    dict.fromkeys(["direct", "burner", burner_method("consistent", FIDELITY), "burner_sim_only"])
)
SEGMENTS = [f"segment{lam:g}" for lam in EVIDENCE["precision_lams"] if lam > 0]
# Which part of a start costs iterations: each method beside its hybrids (diagnosis.py).
HYBRID_METHODS = [
    *[
        f"{prefix}{m}"
        for m in ("direct", "burner", "copy")
        for prefix in ("", "hybrid_p_", "hybrid_theta_")
    ],
    "oracle",
]


def study_dir(seed, k):
    """The folder of the study with split seed ``seed`` and ``k`` training tasks per system."""
    if int(seed) == int(config["split"]["seed"]) and int(k) == DEFAULT_K:
        return "results"
    return f"results/evidence/split{int(seed)}_k{int(k)}"


@functools.lru_cache(maxsize=None)
def study_split(study):
    """The split document of a study folder."""
    if study == "results":
        return SPLIT
    if study == VIRTUAL_ROOT:  # nothing trains on the virtual machines: every pair validates
        tasks = [int(t) for t in EVIDENCE["reading"]["virtual_tasks"]]
        pairs = [{"system": s, "task": t} for s in VIRTUAL_SYSTEMS for t in tasks]
        return {"train": [], "validation": pairs}
    if study == root_of(study):  # a fleet's own split
        return split_document(root_config(study))
    m = re.fullmatch(r"results/evidence/split(\d+)_k(\d+)", study)
    if m is None:
        raise ValueError(f"not a study folder: {study!r}")
    seed, k = int(m[1]), int(m[2])
    return split_document(
        {**config, "split": {**config["split"], "seed": seed, "tasks_per_system": k}}
    )


def study_params(wildcards):
    """The split of the study a job belongs to."""
    return study_split(wildcards.study)


def validation(study):
    """Validation pairs of a study, in split order."""
    return [(d["system"], d["task"]) for d in study_split(study)["validation"]]


VALIDATION = validation("results")


def run_file(study, method, system, task):
    """A hot-started run; the runs of methods that need no split (the oracle, the drive and
    true models, the network of the simulated set alone) are shared by every study."""
    if is_shared(method):
        study = root_of(study)
    return f"{study}/hotstart/{method}/sys{system}/task{int(task):02d}.json"


def validation_runs(method, study="results"):
    """Run files of a study's validation pairs, in split order: benchmark or one method."""
    if method == "benchmark":
        root = root_of(study)
        return [f"{root}/benchmark/sys{s}/task{t:02d}.json" for s, t in validation(study)]
    return [run_file(study, method, s, t) for s, t in validation(study)]


def study_runs(study, methods):
    """The run files a study's Table I reads: the benchmark's and each method's."""
    return {
        "benchmark": validation_runs("benchmark", study),
        "hotstart": [run for m in methods for run in validation_runs(m, study)],
    }


def prediction_pairs(wildcards):
    """The pairs a predictions document covers: every pair for the methods without a split,
    else the study's validation pairs."""
    if is_shared(wildcards.method) and wildcard_root(wildcards) != VIRTUAL_ROOT:
        root = wildcard_root(wildcards)
        return [[s, t] for s in root_systems(root) for t in task_numbers(config)]
    return [list(p) for p in validation(wildcards.study)]


def drive_prior(method, root="results"):
    """The drive prior of a drive_model method at a study root: simulator/consistent, or a
    prior of the sweep."""
    name = method.partition("-")[2]
    return fidelity_simulator(f"consistent-{name}" if name else "consistent", root)["consistent"]


def machine_delays(root="results"):
    """The drive delays of a study root's machines (one compiled drive solver each)."""
    return sorted({int(s["drive"]["delay_ticks"]) for s in root_config(root)["systems"]})


def predict_extra(wildcards):
    """Config parts only some methods' predictions use (empty for the others)."""
    method = wildcards.method
    sim = config["simulator"]
    drive = {
        "N": config["N"],
        "dt": config["dt"],
        "ocp_substeps": sim["ocp_substeps"],
        "ticks_per_sample": config["simulation"]["ticks_per_sample"],
        "model": config["model"],
    }
    if method.startswith("drive_model"):
        return {**drive, "prior": drive_prior(method, wildcard_root(wildcards))}
    if method == "true_model":
        root = wildcard_root(wildcards)
        return {
            **drive,
            "delays": machine_delays(root),
            "machines": root_config(root)["systems"],
        }
    if method == "transfer":
        return {
            "N": config["N"],
            "dt": config["dt"],
            "model_substeps": config["ilc"]["model_substeps"],
            "model": config["model"],
        }
    return {}


def train_runs(study):
    """Benchmark run files of a study's training pairs, in split order."""
    return [
        f"{root_of(study)}/benchmark/sys{d['system']}/task{int(d['task']):02d}.json"
        for d in study_split(study)["train"]
    ]


def predict_inputs(wildcards):
    """What a method's predictions are made from."""
    study, method = wildcards.study, wildcards.method
    root = root_of(study)
    if method == "direct":
        return {"model": f"{study}/models/forest.joblib"}
    if method == "burner_sim_only":
        return {
            "model": f"{network_root(root)}/models/network_consistent_sim_only.pt",
            "burner": root_burner_runs(wildcards),
        }
    if method.startswith("burner"):
        return {
            "model": f"{network_root(study)}/models/network_{method_fidelity(method, FIDELITY)}.pt",
            "burner": root_burner_runs(wildcards),
        }
    if method.startswith("drive_model"):
        return {"drive": [drive_solver(drive_prior(method, root)["delay_ticks"])]}
    if method == "true_model":
        return {"drive": [drive_solver(d) for d in machine_delays(root)]}
    if method == "transfer":
        return {"control": ILC_SOLVERS["control"], "train_runs": train_runs(study)}
    if method.startswith("segment"):
        return {
            "benchmark": validation_runs("benchmark", study),
        }
    if method in LAST_ITERATION_METHODS:
        return last_iteration_runs(wildcards)
    return root_dataset(wildcards)


def network_root(study):
    """Where a study's networks are trained: the study itself, but the default split's for the
    virtual machines (they read the virtual machines' burner runs)."""
    return "results" if study == VIRTUAL_ROOT else study


def predict_code(wildcards):
    """The library modules a method's predictions use."""
    method = wildcards.method
    if method == "direct":
        return library("study.predict", "learning.forest", "base.runtime")
    if method.startswith("burner"):
        return library("study.predict", "learning.network", "learning.burner_data", "base.runtime")
    if method.startswith("segment"):
        return library("study.predict", "study.baselines", "study.runfile", "base.runtime")
    if method.startswith("drive_model") or method == "true_model":
        return library(
            "study.predict", "study.baselines", "control.drive_ocp", "control.plant", "base.runtime"
        )
    if method == "transfer":
        return library(
            "study.predict", "study.baselines", "control.ocp", "study.runfile", "base.runtime"
        )
    if method in LAST_ITERATION_METHODS:
        return library("study.twin", "study.runfile", "base.runtime")
    return library("study.predict", "learning.training", "study.baselines", "base.runtime")


SPLIT_SEEDS = [int(s) for s in EVIDENCE["split_seeds"]]
# The training-fraction curve: the first fraction_splits seeds at each fraction, all of the
# split seeds at the default fraction (those studies are Table I over splits already).
FRACTION_STUDIES = [
    (int(k), seed)
    for k in EVIDENCE["fraction_tasks"]
    for seed in (SPLIT_SEEDS if int(k) == DEFAULT_K else SPLIT_SEEDS[: EVIDENCE["fraction_splits"]])
]
UNTRAINED_SYSTEMS = [s for s in SYSTEMS if s not in config["split"]["train_systems"]]


def study_key(wildcards):
    """Split seed and training tasks per system of a study."""
    if wildcards.study == root_of(wildcards.study):  # results/ or a fleet's own split
        return {"seed": int(root_config(wildcards.study)["split"]["seed"]), "k": DEFAULT_K}
    m = re.fullmatch(r"results/evidence/split(\d+)_k(\d+)", wildcards.study)
    return {"seed": int(m[1]), "k": int(m[2])}


def own_machines(root):
    """Whether a study root's machines are the config's own (at some difficulty setting), not
    a generated fleet."""
    return root == "results" or re.fullmatch(r"results/evidence/difficulty/[^/]+", root) is not None


def level_only(root):
    """Whether a study root is at a difficulty setting other than the calibrated one."""
    m = re.match(r"results/evidence/difficulty/([^/]+)", root)
    return m is not None and m[1] != CALIBRATED


def study_methods(wildcards):
    """The methods of a study's evidence table: all of Table I over splits at the default
    fraction (on the study's machines at the calibrated setting too), the paper's two
    approaches at the others; a generated fleet's, those of the fleets; at another difficulty
    setting, those of Table I along the difficulty."""
    root = root_of(wildcards.study)
    if level_only(root):
        return LEVEL_METHODS
    if not own_machines(root):
        return FLEET_METHODS
    return SPLIT_METHODS if study_key(wildcards)["k"] == DEFAULT_K else FRACTION_METHODS


def study_paper(wildcards):
    """Whether the paper's values stand beside a study's Table I (its own machines only, at
    any difficulty setting)."""
    return PAPER_FLEET and own_machines(root_of(wildcards.study))


def study_table_inputs(wildcards):
    """Run files of a study's evidence table."""
    return study_runs(wildcards.study, study_methods(wildcards))


FIDELITY_ROLLOUTS = sorted(
    {
        rollout(s)
        for f in ("approximate", "plant")
        for s in rollout_structures({**config, "simulator": {**config["simulator"], "fidelity": f}})
    }
)


EVIDENCE_FIGURE_INPUTS = {  # what each evidence figure is drawn from
    "table1_intervals": {
        "rows": "results/evidence/table1_splits.csv",
        "summary": "results/evidence/table1_summary.csv",
    },
    "precision_curve": {"table": "results/evidence/precision_curve.csv"},
    "training_fraction": {"table": "results/evidence/training_fraction.csv"},
}
EVIDENCE_FIGURES = list(EVIDENCE_FIGURE_INPUTS)


FIGURES = [
    "fig3_input_parametrization",
    "fig5_tasks",
    "fig6_benchmark_ilc",
    "fig7_network",
    "fig8_hotstart",
    "network_loss",
]


READING_OUTPUTS = [  # the reading evidence (reading.smk), also part of `evidence`
    "results/evidence/reading/identification.md",
    "results/evidence/reading/gap_splits.md",
    "results/evidence/reading/gap_fleets.md",
    "results/evidence/reading/virtual_validation.md",
    "results/evidence/reading/variant_choice.md",
    "results/evidence/reading/fleet_data.md",
    "results/evidence/reading/wrong_priors.md",
    "results/evidence/reading/consistent_fraction.md",
    "results/evidence/reading/gap.png",
    "results/evidence/reading/twin.md",
    *(["results/evidence/reading/repeats.md"] if EVIDENCE["reading"].get("repeats") else []),
    *(
        ["results/evidence/reading/conditions.md", "results/evidence/reading/conditions.png"]
        if (EVIDENCE["reading"].get("conditions") or {}).get("methods")
        else []
    ),
]


def final_outputs():
    """Everything the study produces: Table I, the diagnostics and every figure."""
    return [
        "results/benchmark/dataset.csv",
        "results/benchmark/theta_ref.npz",
        "results/fleet.yaml",
        "results/split.json",
        "results/table1.csv",
        "results/table1.md",
        "results/table1.rst",
        "results/table1.html",
        "results/predictions.csv",
        *expand("results/figures/{name}.{ext}", name=FIGURES, ext=["png", "pdf"]),
    ]


# On a cluster these run in the submitting Snakemake process: each is seconds of work that a
# cluster job (two Snakemake starts, a queue) would cost more than.
localrules:
    all,
    fleet,
    split,
    benchmark_dataset,
    table1,
    diagnostics,
    study_table,
    table1_splits,
    precision_curve,
    training_fraction,
    fig3_input_parametrization,
    fig5_tasks,
    fig6_benchmark_ilc,
    fig7_network,
    fig8_hotstart,
    network_loss,
    fig_learning_curve,
    fig_table1_intervals,
    fig_precision_curve,
    fig_training_fraction,
    evidence_precision,
    evidence_splits,
    evidence_fidelity,
    evidence_fraction,
    evidence_diagnosis,
    hybrid_table,
    evidence,
    consistency,
    rule_sensitivity,
    burner_use,
    credit_splits,
    prior_shift,
    fig_prior_shift,
    fleets_summary,
    credit_fleets,
    fig_fleets,
    evidence_credit,
    evidence_priors,
    evidence_fleets,
    benchmark_difficulty,
    evidence_benchmark_difficulty,
    calibration,
    evidence_calibration,
    unmodelled_levels,
    evidence_unmodelled_levels,
    unmodelled_table,
    evidence_unmodelled,
    calibrated_summary,
    evidence_calibrated,
    difficulty_summary,
    fig_difficulty,
    evidence_difficulty,
    evidence_rules,
