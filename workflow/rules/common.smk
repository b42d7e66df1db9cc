import functools
import hashlib
import os
import re
import sys
from pathlib import Path

from snakemake.utils import validate

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))

from hotstart.base.closure import module_closure, module_path  # noqa: E402
from hotstart.learning.simulator import (  # noqa: E402
    burner_method,
    method_fidelity,
    rollout_structures,
)
from hotstart.study.config import build_systems, check_config  # noqa: E402
from hotstart.study.fleet import fleet_document, is_generated  # noqa: E402
from hotstart.study.pairs import (  # noqa: E402
    example_task_number,
    pair_config,
    plant_structure,
    system_ids,
    task_numbers,
)
from hotstart.study.split import split_document  # noqa: E402

validate(config, schema="../schemas/config.schema.yaml")
if is_generated(config):  # a generated fleet replaces the hand-written systems
    build_systems(config)
    validate(config, schema="../schemas/config.schema.yaml")  # drawn machines, as if written
check_config(config)
PAPER_FLEET = not is_generated(config)  # the paper's values stand beside its own machines only

SYSTEMS = system_ids(config)
TASKS = [f"{k:02d}" for k in task_numbers(config)]
EXAMPLE_SYSTEM = int(config["example_system"])
EXAMPLE_TASK = f"{example_task_number(config):02d}"
# Relative to the working directory: absolute input paths would make a moved or copied study
# rerun every job ("Set of input files has changed").
LIBRARY = Path(os.path.relpath(Path(workflow.basedir) / "workflow" / "scripts" / "hotstart"))
STUDY_ENV = "../envs/study.yaml"
SPLIT = split_document(config)  # a pure function of the config: every job is planned up front


wildcard_constraints:
    system="|".join(str(s) for s in SYSTEMS),
    task="|".join(TASKS),
    step="control_step|correction_step|drive_control_step",
    structure=r"d\d+_k\d+_[a-z_]+",
    substeps=r"\d+",
    shard=r"\d+",
    method=r"(hybrid_(p|theta)_)?(direct|burner(_[a-z]+)?|copy)|mean|oracle|segment[0-9.]+",
    study=r"results(/evidence/split\d+_k\d+)?",
    fidelity="approximate|plant|consistent",
    lam=r"[0-9.]+",


def solver(step, substeps):
    """The compiled NLP of an ILC step with ``substeps`` RK4 steps per sample."""
    return f"results/solvers/{step}_rk{substeps}.so"


# Relative size of each step's NLP at equal RK4 substeps (its compile time grows with it).
STEP_SIZE = {"correction_step": 0, "control_step": 1, "drive_control_step": 2}


def compile_priority(wildcards):
    """Longest compile first, so that the two cores finish the build stage together: gcc time
    grows with the RK4 substeps and the step's NLP (correction_step_rk1 2.7-3.3 s,
    control_step_rk1 3.5-3.7 s, control_step_rk2 6.1-9.0 s: benchmarks/speed.py, three runs)."""
    return 10 * int(wildcards.substeps) + STEP_SIZE[wildcards.step]


ILC_SOLVERS = {
    "control": solver("control_step", config["ilc"]["model_substeps"]),
    "correction": solver("correction_step", config["ilc"]["model_substeps"]),
}


def rollout(structure):
    """The compiled closed-loop rollout of a plant structure (``plant.Structure.key``)."""
    return f"results/solvers/rollout_{structure.key}.so"


ROLLOUTS = {s: rollout(plant_structure(pair_config(config, s, 1))) for s in SYSTEMS}


def pair_rollout(wildcards):
    """The compiled rollout of a pair's machine."""
    return ROLLOUTS[int(wildcards.system)]


@functools.lru_cache(maxsize=None)
def _digest(module):
    """SHA-256 of a library module's source (first 16 hex digits)."""
    return hashlib.sha256(module_path(LIBRARY, module).read_bytes()).hexdigest()[:16]


@functools.lru_cache(maxsize=None)
def library(*modules):
    """The library modules a job depends on, by content, as a ``params`` value: ``modules`` (the
    ones the rule's script imports, and those it imports lazily and uses) and everything they
    import, each with a digest of its source. A change to one of them reruns the job (Snakemake's
    params trigger). Content, not mtime, so a checkout or a copy that leaves the code as it was
    reruns nothing; and thousands of ILC jobs plan without code files to look up and stat."""
    return {m: _digest(m) for m in module_closure(LIBRARY, modules)}


def benchmark_runs(wildcards=None):
    """All benchmark run files, one per machine-task pair."""
    return expand("results/benchmark/sys{system}/task{task}.json", system=SYSTEMS, task=TASKS)


def example_run(wildcards=None):
    """The benchmark run of the example task on the example system (Fig. 3, 5, 6)."""
    return f"results/benchmark/sys{EXAMPLE_SYSTEM}/task{EXAMPLE_TASK}.json"


def burner_pair(wildcards):
    """The config parts the burner run of one machine depends on."""
    pc = pair_config(config, int(wildcards.system), example_task_number(config))
    return {k: v for k, v in pc.items() if k not in ("task", "task_number")}


SHARDS = list(range(int(config["simulator"]["shards"])))
FIDELITY = config["simulator"]["fidelity"]  # the simulator of method "burner"


def simulator_config(wildcards):
    """The config parts a shard of the simulated set of one fidelity depends on."""
    keys = ("N", "dt", "model", "ilc", "simulation", "example_task")
    return {
        **{k: config[k] for k in keys},
        "simulator": {**config["simulator"], "fidelity": wildcards.fidelity},
    }


def simulated_shards(wildcards):
    """All shards of the simulated set of a fidelity."""
    return expand(
        "results/simulated/{fidelity}/shard{shard}.npz", fidelity=wildcards.fidelity, shard=SHARDS
    )


def label_solver(wildcards):
    """The compiled NLP of the simulated set's labels at a fidelity."""
    step = "drive_control_step" if wildcards.fidelity == "consistent" else "control_step"
    return solver(step, config["simulator"]["ocp_substeps"])


def simulator_rollouts(wildcards):
    """Compiled rollouts of the virtual machines at a fidelity."""
    sim = {**config, "simulator": {**config["simulator"], "fidelity": wildcards.fidelity}}
    return [rollout(s) for s in rollout_structures(sim)]


def benchmark_pair(wildcards):
    """The config parts the ILC run of one pair depends on."""
    return pair_config(config, int(wildcards.system), int(wildcards.task))


# Hot-start studies. A study is one split of the pairs into training and validation pairs, with
# its own models, predictions, hot-started runs and Table I: "results" is the config's split;
# "results/evidence/split{seed}_k{tasks}" one of the evidence sweep (tasks per training system).
METHODS = list(config["hotstart"]["methods"])
EVIDENCE = config["evidence"]
DEFAULT_K = int(config["split"]["tasks_per_system"])
SPLIT_METHODS = [  # what Table I over splits compares; fidelity variants of the burner run
    "direct",
    "copy",
    *[burner_method(f, FIDELITY) for f in EVIDENCE["fidelities"]],
    "oracle",
]
FRACTION_METHODS = ["direct", "burner"]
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
    """A hot-started run; the oracle's runs are shared by every study (they need no split)."""
    if method == "oracle":
        study = "results"
    return f"{study}/hotstart/{method}/sys{system}/task{int(task):02d}.json"


def validation_runs(method, study="results"):
    """Run files of a study's validation pairs, in split order: benchmark or one method."""
    if method == "benchmark":
        return [f"results/benchmark/sys{s}/task{t:02d}.json" for s, t in validation(study)]
    return [run_file(study, method, s, t) for s, t in validation(study)]


def study_runs(study, methods):
    """The run files a study's Table I reads: the benchmark's and each method's."""
    return {
        "benchmark": validation_runs("benchmark", study),
        "hotstart": [run for m in methods for run in validation_runs(m, study)],
    }


def prediction_pairs(wildcards):
    """The pairs a predictions document covers: every pair for the oracle, else validation."""
    if wildcards.method == "oracle":
        return [[s, t] for s in SYSTEMS for t in task_numbers(config)]
    return [list(p) for p in validation(wildcards.study)]


def predict_inputs(wildcards):
    """What a method's predictions are made from."""
    study, method = wildcards.study, wildcards.method
    if method == "direct":
        return {"model": f"{study}/models/forest.joblib"}
    if method.startswith("burner"):
        return {
            "model": f"{study}/models/network_{method_fidelity(method, FIDELITY)}.pt",
            "burner": expand("results/burner/sys{system}.csv", system=SYSTEMS),
        }
    if method.startswith("segment"):
        return {
            "benchmark": validation_runs("benchmark", study),
        }
    return {
        "dataset": "results/benchmark/dataset.csv",
        "theta_ref": "results/benchmark/theta_ref.npz",
    }


def predict_code(wildcards):
    """The library modules a method's predictions use."""
    method = wildcards.method
    if method == "direct":
        return library("study.predict", "learning.forest", "base.runtime")
    if method.startswith("burner"):
        return library("study.predict", "learning.network", "learning.burner_data", "base.runtime")
    if method.startswith("segment"):
        return library("study.predict", "study.baselines", "study.runfile", "base.runtime")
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
    if wildcards.study == "results":
        return {"seed": int(config["split"]["seed"]), "k": DEFAULT_K}
    m = re.fullmatch(r"results/evidence/split(\d+)_k(\d+)", wildcards.study)
    return {"seed": int(m[1]), "k": int(m[2])}


def study_methods(wildcards):
    """The methods of a study's evidence table: all of Table I over splits at the default
    fraction, the paper's two approaches at the others."""
    return SPLIT_METHODS if study_key(wildcards)["k"] == DEFAULT_K else FRACTION_METHODS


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
