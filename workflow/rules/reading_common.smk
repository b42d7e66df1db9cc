# Helpers of reading.smk (the reading evidence): its roots, methods and inputs.

IDENTIFICATION_ROLLOUTS = [rollout(s) for s in fit_structures(config)]  # every delay tried
IDENTIFICATION_DELAYS = [s.delay_ticks for s in fit_structures(config)]
READING_ROOTS = ["results", *[fleet_root(s) for s in FLEET_SEEDS]]
VARIANTS = EVIDENCE["reading"]["variants"]
ENSEMBLE = int(VARIANTS["ensemble"])
VARIANT_METHODS = [  # the network variants, by size of the simulated set, then the ensemble
    *[f"burner_consistent_n{int(n)}" for n in VARIANTS["samples"]],
    f"burner_consistent_ensemble{ENSEMBLE}",
]
# The starts run on the virtual validation set (the default split's networks), and the label
# they are measured against.
VIRTUAL_METHODS = [
    "true_model",
    "identified",
    burner_method("consistent", FIDELITY),
    *VARIANT_METHODS,
    "burner_sim_only",
    "drive_model",
]
# The starts of the gap table (named as the predictions name them, then as Table I labels them):
# the references, identified, today's consistent network and the variants the virtual
# validation chose (evidence/reading/chosen), the network of the simulated set alone, drive_model.
READING_METHODS = [
    "true_model",
    "oracle",
    "identified",
    burner_method("consistent", FIDELITY),
    *EVIDENCE["reading"]["chosen"],
    "burner_sim_only",
    "drive_model",
]
GAP_LABELS = [
    f"burner/{method_fidelity(m, FIDELITY)}" if m.startswith("burner") else m
    for m in READING_METHODS
]


def identified_pairs(wildcards):
    """The pairs of a study root's identified start: every pair, but the validation pairs of the
    virtual machines (a few tasks each)."""
    if wildcards.root == VIRTUAL_ROOT:
        return [list(p) for p in validation(VIRTUAL_ROOT)]
    return [[s, t] for s in root_systems(wildcards.root) for t in task_numbers(config)]


def member_network(wildcards):
    """The network settings of ensemble member k: the study root's, its seed + k."""
    net = root_network(wildcards)
    return {**net, "seed": int(net["seed"]) + int(wildcards.member)}


def member_shards(wildcards):
    """The consistent simulated set of an ensemble member's study root (today's network's)."""
    return [f"{wildcard_root(wildcards)}/simulated/consistent/shard{k}.npz" for k in SHARDS]


def ensemble_pairs(wildcards):
    """The pairs of the ensemble's start: the study's validation pairs."""
    return [list(p) for p in validation(wildcards.study)]


def ensemble_models(wildcards):
    """The ensemble's networks: today's consistent network and members 1..ENSEMBLE-1."""
    study = network_root(wildcards.study)
    return [
        f"{study}/models/network_consistent.pt",
        *[f"{study}/models/network_consistent_seed{k}.pt" for k in range(1, ENSEMBLE)],
    ]


def identification_config(wildcards):
    """The config parts a fit depends on: the burner run's, the consistent simulator's priors
    (of the job's study root; the virtual machines are the config's own) and the fit's."""
    root = wildcards.root if hasattr(wildcards, "root") else "results"
    cfg = root_config(root)
    return {
        **{k: cfg[k] for k in ("N", "dt", "model", "simulation", "example_task")},
        "ilc": {"model_substeps": cfg["ilc"]["model_substeps"]},
        "simulator": fidelity_simulator("consistent", root),
        "evidence": {"reading": {"identification": EVIDENCE["reading"]["identification"]}},
    }


def identification_inputs(wildcards):
    """Every machine's fit: the study's and the fleets' (fits), the virtual machines'."""
    return {
        "fits": [f"{r}/identified/sys{s}.json" for r in READING_ROOTS for s in root_systems(r)],
        "virtual": [f"{VIRTUAL_ROOT}/identified/sys{s}.json" for s in VIRTUAL_SYSTEMS],
    }


def identification_truths(wildcards):
    """The machines of the fits, in the order of identification_inputs: root and config entry."""
    return [
        {"root": r, "machine": m}
        for r in [*READING_ROOTS, VIRTUAL_ROOT]
        for m in sorted(root_config(r)["systems"], key=lambda m: int(m["id"]))
    ]


def virtual_inputs(wildcards):
    """The virtual validation set's runs, and every start's predictions."""
    return {
        **study_runs(VIRTUAL_ROOT, VIRTUAL_METHODS),
        "predictions": [f"{VIRTUAL_ROOT}/predictions/{m}.json" for m in VIRTUAL_METHODS],
    }


def reading_study_inputs(wildcards):
    """Run files of a study's gap-table rows."""
    return study_runs(wildcards.study, READING_METHODS)


def gap_tables(wildcards):
    """The per-study tables a gap table is made of: a split's each, or a fleet's each."""
    if wildcards.unit == "splits":
        return [f"{study_dir(seed, DEFAULT_K)}/table1_reading.csv" for seed in SPLIT_SEEDS]
    return [f"{fleet_root(s)}/table1_reading.csv" for s in FLEET_SEEDS]


def gap_covers(wildcards):
    """Which variation a gap table's intervals cover."""
    if wildcards.unit == "splits":
        return (
            "Over splits only the training tasks vary: the machines, the network seeds and the "
            "simulator seed are the same in every split; the starts that need no split "
            "(true_model, oracle, identified, burner/consistent_sim_only, drive_model) run "
            "once per pair, so their values vary only by which pairs are validation pairs."
        )
    return (
        "Over fleets the machines, the split, the network seed and the simulator seed vary "
        "together; the simulator's priors are the config's in every fleet."
    )
