# Input functions and settings of the credit evidence (credit.smk).


def prediction_file(study, method):
    """A method's predictions document (shared by every study for the methods without a split)."""
    return f"{'results' if is_shared(method) else study}/predictions/{method}.json"


BURNER_METHODS = [m for m in SPLIT_METHODS if m.startswith("burner")]


def consistency_inputs(wildcards):
    """The default split's runs of every method of Table I over splits, with their predictions."""
    return {
        **study_runs("results", SPLIT_METHODS),
        "predictions": [prediction_file("results", m) for m in SPLIT_METHODS],
        "dataset": "results/benchmark/dataset.csv",
    }


def transient_inputs(wildcards):
    """The default split's runs of every method of Table I over splits."""
    return study_runs("results", SPLIT_METHODS)


def rule_grid_inputs(wildcards):
    """Every split's benchmark and hot-started runs, by split seed."""
    out = {}
    for seed in SPLIT_SEEDS:
        runs = study_runs(study_dir(seed, DEFAULT_K), SPLIT_METHODS)
        out[f"benchmark_{seed}"] = runs["benchmark"]
        out[f"hotstart_{seed}"] = runs["hotstart"]
    return out


RULE_STUDIES = {
    str(seed): [list(p) for p in validation(study_dir(seed, DEFAULT_K))] for seed in SPLIT_SEEDS
}


def burner_use_inputs(wildcards):
    """The default split's burner-run predictions and each network's metrics."""
    return {
        "benchmark": validation_runs("benchmark"),
        "predictions": [prediction_file("results", m) for m in BURNER_METHODS],
        "metrics": [
            f"results/models/network_{method_fidelity(m, FIDELITY)}.json" for m in BURNER_METHODS
        ],
        "dataset": "results/benchmark/dataset.csv",
    }


PRIOR_SETTINGS = [
    {
        "name": "default",
        "network": "burner_consistent",
        "drive": "drive_model",
        "prior": config["simulator"]["consistent"],
    },
    *[
        {
            "name": name,
            "network": f"burner_consistent-{name}",
            "drive": f"drive_model-{name}",
            "prior": fidelity_simulator(f"consistent-{name}")["consistent"],
        }
        for name in PRIOR_NAMES
    ],
]


def prior_shift_inputs(wildcards):
    """The default split's runs of the consistent network and drive_model at every prior."""
    methods = [m for s in PRIOR_SETTINGS for m in (s["network"], s["drive"])]
    return {**study_runs("results", methods), "summary": "results/evidence/table1_summary.csv"}


CREDIT_PAIRS = [  # the consistent network minus each start that shares some of its knowledge
    ["burner/consistent", "drive_model"],
    ["burner/consistent", "copy"],
    ["burner/consistent", "burner/consistent_sim_only"],
    ["burner/consistent", "transfer"],
    ["burner/consistent_sim_only", "drive_model"],
]
CREDIT_SCOPES = ["pooled", "average", *[str(s) for s in UNTRAINED_SYSTEMS]]
