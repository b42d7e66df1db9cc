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
