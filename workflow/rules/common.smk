import os
import sys
from pathlib import Path

from snakemake.utils import validate

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))

from hotstart.config import check_config  # noqa: E402
from hotstart.simulator import rollout_structures  # noqa: E402
from hotstart.split import split_document  # noqa: E402
from hotstart.study import (  # noqa: E402
    example_task_number,
    pair_config,
    plant_structure,
    system_ids,
    task_numbers,
)

validate(config, schema="../schemas/config.schema.yaml")
check_config(config)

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
    step="control_step|correction_step",
    structure=r"d\d+_k\d+_[a-z_]+",
    substeps=r"\d+",
    shard=r"\d+",
    method="|".join(config["hotstart"]["methods"]),


def solver(step, substeps):
    """The compiled NLP of an ILC step with ``substeps`` RK4 steps per sample."""
    return f"results/solvers/{step}_rk{substeps}.so"


ILC_SOLVERS = {
    "control": solver("control_step", config["ilc"]["model_substeps"]),
    "correction": solver("correction_step", config["ilc"]["model_substeps"]),
}


def rollout(structure):
    """The compiled closed-loop rollout of a plant structure (``plant.Structure.key``)."""
    return f"results/solvers/rollout_{structure.key}.so"


ROLLOUTS = {s: rollout(plant_structure(pair_config(config, s, 1))) for s in SYSTEMS}
SIMULATOR_ROLLOUTS = [rollout(s) for s in rollout_structures(config)]


def pair_rollout(wildcards):
    """The compiled rollout of a pair's machine."""
    return ROLLOUTS[int(wildcards.system)]


def library(*modules):
    """Library source files a rule depends on (code changes rerun the rule)."""
    return [str(LIBRARY / f"{m}.py") for m in modules]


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


SIMULATOR_CONFIG = {
    k: config[k] for k in ("N", "dt", "model", "ilc", "simulation", "simulator", "example_task")
}
SHARDS = list(range(int(config["simulator"]["shards"])))


def simulated_shards(wildcards=None):
    """All shards of the simulated set."""
    return expand("results/simulated/shard{shard}.npz", shard=SHARDS)


def benchmark_pair(wildcards):
    """The config parts the ILC run of one pair depends on."""
    return pair_config(config, int(wildcards.system), int(wildcards.task))


METHODS = list(config["hotstart"]["methods"])
VALIDATION = [(d["system"], d["task"]) for d in SPLIT["validation"]]


def validation_runs(method):
    """Run files of the validation pairs, in split order: benchmark or one hot-start method."""
    if method == "benchmark":
        return [f"results/benchmark/sys{s}/task{t:02d}.json" for s, t in VALIDATION]
    return [f"results/hotstart/{method}/sys{s}/task{t:02d}.json" for s, t in VALIDATION]


def predict_inputs(wildcards):
    """What a method's predictions are made from."""
    if wildcards.method == "direct":
        return {"model": "results/models/forest.joblib", "code": library("predict", "forest")}
    if wildcards.method == "burner":
        return {
            "model": "results/models/network.pt",
            "burner": expand("results/burner/sys{system}.csv", system=SYSTEMS),
            "code": library("predict", "network", "burner_data"),
        }
    return {
        "dataset": "results/benchmark/dataset.csv",
        "theta_ref": "results/benchmark/theta_ref.npz",
        "code": library("predict", "training"),
    }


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
        "results/split.json",
        "results/table1.csv",
        "results/table1.md",
        "results/predictions.csv",
        *expand("results/figures/{name}.{ext}", name=FIGURES, ext=["png", "pdf"]),
    ]
