# Helpers of reading.smk, twin.smk, conditions.smk and findings.smk (the reading evidence): its
# roots, methods and inputs.

IDENTIFICATION_ROLLOUTS = [rollout(s) for s in fit_structures(config)]  # every delay tried
IDENTIFICATION_SENSITIVITIES = [sensitivity(s) for s in fit_structures(config)]
IDENTIFICATION_DELAYS = [s.delay_ticks for s in fit_structures(config)]
READING_ROOTS = ["results", *[fleet_root(s) for s in FLEET_SEEDS]]
VARIANTS = EVIDENCE["reading"]["variants"]
ENSEMBLE = int(VARIANTS["ensemble"])
VARIANT_METHODS = [  # the network variants, by size of the simulated set, then the ensemble
    *[f"burner_consistent_n{int(n)}" for n in VARIANTS["samples"]],
    f"burner_consistent_ensemble{ENSEMBLE}",
]
# The candidates of the written variant choice, whose pick is evidence/reading/chosen (checked
# by variant_choice); a table that uses a chosen variant depends on that check.
VARIANT_CANDIDATES = [*VARIANT_METHODS, "param_network", "burner_consistent_informed"]
VARIANT_CHOICE = (
    ["results/evidence/reading/variant_choice.csv"] if EVIDENCE["reading"]["chosen"] else []
)
# The starts run on the virtual validation set (the default split's networks), and the label
# they are measured against.
VIRTUAL_METHODS = [
    "true_model",
    "identified",
    "twin",
    "twin_no_alpha",
    "oracle_alpha",
    burner_method("consistent", FIDELITY),
    *VARIANT_METHODS,
    "param_network",
    "twin_param_network",
    "burner_consistent_informed",
    "burner_sim_only",
    "drive_model",
]
# The folders of the twins' runs (twin_ilc), and the reading each is the twin of.
TWIN_READINGS = {"twin": "identified", "twin_param_network": "param_network"}


def twin_fit(wildcards):
    """The reading a twin's run simulates: the machine's fit or the parameter network's."""
    return f"{wildcards.root}/{TWIN_READINGS[wildcards.twin]}/sys{wildcards.system}.json"


def twin_reading_pairs(wildcards):
    """The pairs of the twin start of the parameter network's reading: those of the twin's."""
    return prediction_pairs(types.SimpleNamespace(study=wildcards.study, method="twin"))


FLEET_DATA = EVIDENCE["reading"]["fleet_data"]  # the fleet's data, given a fair chance
REAL_WEIGHT = float(config["network"]["real_weight"])  # today's network's


def prior_fidelity(prior=""):
    """The consistent simulator's fidelity under ``prior`` (a name of evidence/priors; "": the
    config's own priors)."""
    return f"consistent-{prior}" if prior else "consistent"


def weight_method(weight, prior=""):
    """The consistent network with the real pairs at ``weight`` under ``prior``: the network of
    the simulated set alone at 0, today's network at network/real_weight."""
    fidelity = prior_fidelity(prior)
    if float(weight) == 0:
        return "burner_sim_only" if not prior else f"burner_{fidelity}_sim_only"
    if float(weight) == REAL_WEIGHT:
        return f"burner_{fidelity}"
    return f"burner_{fidelity}_w{int(weight)}"


def fleet_data_methods(prior=""):
    """The network at every real-pair weight and fine-tuned, under ``prior``."""
    return [
        *[weight_method(w, prior) for w in FLEET_DATA["real_weights"]],
        f"burner_{prior_fidelity(prior)}_finetuned",
    ]


FLEET_DATA_PRIORS = ["", *FLEET_DATA["priors"]]  # the default prior first
# What the fleet-data table compares under each prior (the default split): the network at each
# weight and fine-tuned, identified and drive_model under the same prior.
FLEET_DATA_SETTINGS = [
    {
        "name": prior or "default",
        "network": fleet_data_methods(prior),
        "identified": f"identified-{prior}" if prior else "identified",
        "drive": f"drive_model-{prior}" if prior else "drive_model",
        "sim_only": weight_method(0, prior),
        "prior": fidelity_simulator(prior_fidelity(prior))["consistent"],
    }
    for prior in FLEET_DATA_PRIORS
]
FLEET_DATA_METHODS = [
    m
    for s in FLEET_DATA_SETTINGS
    for m in dict.fromkeys([*s["network"], s["sim_only"], s["identified"], s["drive"]])
]
# The larger networks under wrong priors (the wrong_priors table, default split): under the
# default prior and each prior of fleet_data/priors, today's consistent network, the consistent
# network of the largest simulated set of the variants and the parameter network, each learned on
# simulated sets drawn from that prior, beside identified under the same prior.
WRONG_PRIOR_SAMPLES = max(int(n) for n in VARIANTS["samples"])
WRONG_PRIOR_SETTINGS = [
    {
        "name": prior or "default",
        "prior": fidelity_simulator(prior_fidelity(prior))["consistent"],
        "identified": f"identified-{prior}" if prior else "identified",
        "starts": [
            [weight_method(REAL_WEIGHT, prior), "consistent network (today's)"],
            [
                f"burner_{prior_fidelity(prior)}_n{WRONG_PRIOR_SAMPLES}",
                f"consistent network, {WRONG_PRIOR_SAMPLES:,} simulated samples",
            ],
            [f"param_network-{prior}" if prior else "param_network", "param_network"],
            [f"identified-{prior}" if prior else "identified", "identified"],
        ],
    }
    for prior in FLEET_DATA_PRIORS
]
WRONG_PRIOR_METHODS = [m for s in WRONG_PRIOR_SETTINGS for m, _ in s["starts"]]
# The starts of the gap table (named as the predictions name them, then as Table I labels them):
# the references, identified, today's consistent network and the variants the virtual
# validation chose (evidence/reading/chosen), the fleet's data at the default prior (real pairs
# weighted other than today's and 0, fine-tuned), the network of the simulated set alone,
# drive_model.
READING_METHODS = list(
    dict.fromkeys(
        [
            "true_model",
            "oracle",
            "oracle_alpha",
            "identified",
            "twin",
            "twin_no_alpha",
            burner_method("consistent", FIDELITY),
            *EVIDENCE["reading"]["chosen"],
            *[m for m in fleet_data_methods() if m != "burner_sim_only"],
            "burner_sim_only",
            "drive_model",
        ]
    )
)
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


def twin_pair_json(wildcards):
    """The pair config of a twin's ILC run as JSON: the pair's, without its machine (the twin
    knows the machine from its fit alone), with the simulator the fit reads it with."""
    pc = benchmark_pair(wildcards)
    del pc["machine"]
    pc["simulator"] = identification_config(wildcards)["simulator"]
    return json.dumps(pc, separators=(",", ":"))


def last_iteration_runs(wildcards):
    """The runs a last-iteration start reads, one per pair of its predictions: the twin's runs
    (twin, twin_no_alpha) or the benchmark's (oracle_alpha)."""
    root = wildcard_root(wildcards)
    folder = "benchmark" if wildcards.method == "oracle_alpha" else "twin"
    return {
        "runs": [
            f"{root}/{folder}/sys{s}/task{int(t):02d}.json" for s, t in prediction_pairs(wildcards)
        ]
    }


# The twin table: the starts that carry the machine's own solution or its twin's, with and
# without alpha, beside identified and true_model; by scope (its study roots), the virtual
# validation set without the oracle (its benchmark dataset would need every virtual pair).
TWIN_METHODS = ["true_model", "identified", "twin", "twin_no_alpha", "oracle", "oracle_alpha"]
TWIN_SETTINGS = list(EVIDENCE["reading"].get("twin_settings") or [])


def setting_fleet_seeds(name):
    """The generated fleets of a difficulty setting's tables: the calibration's at the
    calibrated setting, evidence/unmodelled's at a chosen level of the machines the simulator
    cannot be, else those along the difficulty."""
    if name == CALIBRATED:
        return CALIBRATION["fleet_seeds"]
    if name in (UNMODELLED_LEVELS["chosen"] or []):
        return UNMODELLED_LEVELS["fleet_seeds"]
    return EVIDENCE["difficulty"]["fleet_seeds"]


TWIN_SCOPES = {  # scope: (caption, study roots)
    "default split": ("The default split's validation pairs", ["results"]),
    "fleets": (
        f"The validation pairs of the {len(FLEET_SEEDS)} generated fleets, pooled",
        [fleet_root(s) for s in FLEET_SEEDS],
    ),
    "virtual": (
        "The virtual validation set (held-out virtual machines of the consistent simulator)",
        [VIRTUAL_ROOT],
    ),
    "splits": (
        f"The {len(SPLIT_SEEDS)} splits of the study's machines (their validation pairs)",
        [study_dir(seed, DEFAULT_K) for seed in SPLIT_SEEDS],
    ),
    **{
        scope: entry
        for name in TWIN_SETTINGS
        for scope, entry in (
            (
                f"{name}: machines",
                (f"The study's machines at {name}: the default split", [level_root(name)]),
            ),
            (
                f"{name}: fleets",
                (
                    f"The {len(setting_fleet_seeds(name))} generated fleets at {name}, pooled",
                    [level_fleet_root(name, s) for s in setting_fleet_seeds(name)],
                ),
            ),
        )
    },
}
TWIN_CAPTIONS = {scope: caption for scope, (caption, _) in TWIN_SCOPES.items()}


# Repeated burner runs (evidence/reading/repeats): identified_k{k} averages a machine's k burner
# runs and weights the fit by their spread; beside identified (one run, the rounding assumed),
# the twin start, the oracle and true_model, at each setting with trial-to-trial variation.
REPEATS = EVIDENCE["reading"].get("repeats") or {"k": [], "settings": []}
REPEAT_METHODS = [
    "true_model",
    "identified",
    *[f"identified_k{int(k)}" for k in REPEATS["k"]],
    "twin",
    "oracle",
]
REPEAT_SCOPES = {
    scope: entry
    for name in REPEATS["settings"]
    for scope, entry in (
        (
            f"{name}: machines",
            (f"The study's machines at {name}: the default split", [level_root(name)]),
        ),
        (
            f"{name}: fleets",
            (
                f"The {len(setting_fleet_seeds(name))} generated fleets at {name}, pooled, "
                "each with its own trial noise",
                [level_fleet_root(name, s) for s in setting_fleet_seeds(name)],
            ),
        ),
    )
}


def fit_repeats(fit):
    """The burner runs a fit averages: k for identified_k{k}, else 1."""
    m = re.match(r"identified_k(\d+)", fit)
    return int(m[1]) if m else 1


def fit_burner_runs(wildcards):
    """A fit's burner runs: the machine's burner run, then its repeats 1..k-1."""
    root, s = wildcards.root, wildcards.system
    return [
        f"{root}/burner/sys{s}.csv",
        *[f"{root}/burner_repeats/sys{s}_r{r}.csv" for r in range(1, fit_repeats(wildcards.fit))],
    ]


def repeat_methods(scope):
    """The starts of the repeats table (every scope has them all)."""
    return REPEAT_METHODS


def repeat_inputs(wildcards):
    """Per scope and study root of the repeats table: the benchmark's and each start's runs."""
    return outcome_inputs(REPEAT_SCOPES, repeat_methods)


def repeat_studies(wildcards):
    """Per scope of the repeats table: its starts and study roots' validation pairs."""
    return outcome_studies(REPEAT_SCOPES, repeat_methods)


# The fits of the repeats table's identified starts: (scope, root, fit, machine config entry).
REPEAT_FITS = [
    (scope, root, fit, m)
    for scope, (_, roots) in REPEAT_SCOPES.items()
    for root in roots
    for fit in ["identified", *[f"identified_k{int(k)}" for k in REPEATS["k"]]]
    for m in sorted(root_config(root)["systems"], key=lambda m: int(m["id"]))
]


def repeat_fits(wildcards):
    """The fit documents of REPEAT_FITS, in its order."""
    return [f"{root}/{fit}/sys{m['id']}.json" for _, root, fit, m in REPEAT_FITS]


def twin_methods(scope):
    """The starts of the twin table in a scope."""
    return [m for m in TWIN_METHODS if scope != "virtual" or m != "oracle"]


def outcome_inputs(scopes, methods):
    """Per scope and study root of an outcome table (``scopes``: scope to caption and roots;
    ``methods``: a scope's starts): the benchmark's and each start's runs."""
    return {
        f"{i}_{kind}": runs
        for i, (scope, (_, roots)) in enumerate(scopes.items())
        for j, root in enumerate(roots)
        for kind, runs in (
            (f"{j}_benchmark", validation_runs("benchmark", root)),
            (f"{j}_hotstart", study_runs(root, methods(scope))["hotstart"]),
        )
    }


def outcome_studies(scopes, methods):
    """Per scope: its starts and its study roots' validation pairs, in outcome_inputs' order."""
    return [
        {
            "scope": scope,
            "methods": methods(scope),
            "studies": [[list(p) for p in validation(root)] for root in roots],
        }
        for scope, (_, roots) in scopes.items()
    ]


def twin_inputs(wildcards):
    """Per scope and study root of the twin table: the benchmark's and each start's runs."""
    return outcome_inputs(TWIN_SCOPES, twin_methods)


def twin_studies(wildcards):
    """Per scope of the twin table: its starts and study roots' validation pairs."""
    return outcome_studies(TWIN_SCOPES, twin_methods)


# Machines the simulator cannot be (evidence/unmodelled): the starts that read the machine at
# each chosen level, on the study's machines and on the level's generated fleets.
UNMODELLED_METHODS = list(UNMODELLED_LEVELS["methods"])
UNMODELLED_SCOPES = {
    scope: entry
    for name in UNMODELLED_LEVELS["chosen"] or []
    for scope, entry in (
        (
            f"{name}: machines",
            (f"The study's machines at {name}: the default split", [level_root(name)]),
        ),
        (
            f"{name}: fleets",
            (
                f"The {len(UNMODELLED_LEVELS['fleet_seeds'])} generated fleets at {name}, pooled",
                [level_fleet_root(name, s) for s in UNMODELLED_LEVELS["fleet_seeds"]],
            ),
        ),
    )
    if UNMODELLED_LEVELS["fleet_seeds"] or scope.endswith(": machines")
}


# The machines of the unmodelled table, (scope, study index, root, system): each study root's
# machines that have validation pairs, in the order of the table's studies.
UNMODELLED_MACHINES = [
    (scope, j, root, s)
    for scope, (_, roots) in UNMODELLED_SCOPES.items()
    for j, root in enumerate(roots)
    for s in sorted({s for s, _ in validation(root)})
]


def unmodelled_methods(scope):
    """The starts of the unmodelled table (every scope has them all)."""
    return UNMODELLED_METHODS


def unmodelled_inputs(wildcards):
    """Per scope and study root of the unmodelled table: the benchmark's and each start's runs;
    the levels' pick, which refuses a chosen level that is not it."""
    return {
        "levels": "results/evidence/unmodelled_levels.csv",
        **outcome_inputs(UNMODELLED_SCOPES, unmodelled_methods),
    }


def unmodelled_studies(wildcards):
    """Per scope of the unmodelled table: its starts and study roots' validation pairs."""
    return outcome_studies(UNMODELLED_SCOPES, unmodelled_methods)


# The finding in one table (evidence/reading/conditions): each start under today's machines and
# under each difficulty setting of `settings`, on the study's machines and over the condition's
# generated fleets.
CONDITIONS = EVIDENCE["reading"].get("conditions") or {
    "settings": [],
    "methods": [],
    "references": [],
}
CONDITION_METHODS = list(CONDITIONS["methods"])
CONDITION_NAMES = ["today", *CONDITIONS["settings"]]
CONDITION_LABELS = {"today": "today's machines"}


def condition_roots(name):
    """A condition's study roots: its study's machines' and its fleets' (evidence/fleets'
    today, the setting's tables' fleets at a difficulty setting)."""
    if name == "today":
        return "results", [fleet_root(s) for s in FLEET_SEEDS]
    return level_root(name), [level_fleet_root(name, s) for s in setting_fleet_seeds(name)]


CONDITION_SCOPES = {  # scope: (caption, study roots); a condition without fleets has none
    scope: entry
    for name in CONDITION_NAMES
    for scope, entry in (
        (f"{name}: machines", (f"The study's machines, {name}", [condition_roots(name)[0]])),
        (f"{name}: fleets", (f"The generated fleets, {name}", condition_roots(name)[1])),
    )
    if entry[1]
}


def condition_methods(scope):
    """The starts of the conditions table (every scope has them all)."""
    return CONDITION_METHODS


def condition_inputs(wildcards):
    """Per scope and study root of the conditions table: the benchmark's and each start's
    runs; the checks that refuse a chosen variant, calibrated setting or level that is not the
    written rule's pick."""
    checks = {}
    if set(CONDITION_METHODS) & set(VARIANT_CANDIDATES) and VARIANT_CHOICE:
        checks["choice"] = VARIANT_CHOICE
    if CALIBRATED in CONDITIONS["settings"]:
        checks["calibration"] = "results/evidence/calibration.csv"
    if set(CONDITIONS["settings"]) & set(UNMODELLED_LEVELS["chosen"] or []):
        checks["levels"] = "results/evidence/unmodelled_levels.csv"
    return {**checks, **outcome_inputs(CONDITION_SCOPES, condition_methods)}


def condition_studies(wildcards):
    """Per scope of the conditions table: its starts and study roots' validation pairs."""
    return outcome_studies(CONDITION_SCOPES, condition_methods)


def member_network(wildcards):
    """The network settings of ensemble member k: the study root's, its seed + k."""
    net = root_network(wildcards)
    return {**net, "seed": int(net["seed"]) + int(wildcards.member)}


def member_shards(wildcards):
    """The consistent simulated set of an ensemble member's study root (today's network's)."""
    return shard_files(wildcard_root(wildcards), "consistent")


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


def fit_prior(fit):
    """The prior of a fit's name: "" for identified, the sweep's name for identified-{name}."""
    return fit.partition("-")[2]


def identification_settings(root="results", fit="identified"):
    """The config parts a fit depends on: the burner run's, the consistent simulator's priors
    (of the study root, under the fit's prior; the virtual machines are the config's own) and
    the fit's."""
    cfg = root_config(root)
    return {
        **{k: cfg[k] for k in ("N", "dt", "model", "simulation", "example_task")},
        "ilc": {"model_substeps": cfg["ilc"]["model_substeps"]},
        "simulator": fidelity_simulator(prior_fidelity(fit_prior(fit)), root),
        "evidence": {"reading": {"identification": EVIDENCE["reading"]["identification"]}},
    }


def identification_config(wildcards):
    """The config parts a job's fit depends on (``identification_settings`` of its root and
    fit)."""
    root = wildcards.root if hasattr(wildcards, "root") else "results"
    fit = wildcards.fit if hasattr(wildcards, "fit") else "identified"
    return identification_settings(root, fit)


@functools.lru_cache(maxsize=None)
def simulated_fits_root(root):
    """Where the fits of a study root's consistent simulated set are made: with the set, in
    results/, where the fit's settings are the default study's too (the same fits, byte for
    byte), else in the root."""
    same = simulated_root(root, "consistent") == "results" and identification_settings(
        root
    ) == identification_settings("results")
    return "results" if same else root


def simulated_fits(root):
    """The fits of every shard of a study root's consistent simulated set, where they are made."""
    home = simulated_fits_root(root)
    return [f"{home}/simulated/consistent/fits/shard{k}.npz" for k in SHARDS]


def simulated_fit_structures(wildcards):
    """The fit's plant structure at the consistent simulator's delay."""
    delay = int(fidelity_simulator("consistent", wildcards.root)["consistent"]["delay_ticks"])
    return [s for s in fit_structures(config) if s.delay_ticks == delay]


def simulated_fit_rollouts(wildcards):
    """The compiled rollout of the fit at the consistent simulator's delay."""
    return [rollout(s) for s in simulated_fit_structures(wildcards)]


def simulated_fit_sensitivities(wildcards):
    """The compiled sensitivities of the fit at the consistent simulator's delay."""
    return [sensitivity(s) for s in simulated_fit_structures(wildcards)]


# The parameter network's names: param_network, and param_network-{name} under a prior of
# evidence/priors (trained on the consistent simulated set under that prior).
PRIOR_SUFFIX = "|".join(["", *[f"-{re.escape(name)}" for name in PRIORS]])


def param_network_config(wildcards):
    """The config parts the parameter network of a job depends on: the fit's, under the job's
    prior (its simulated set's)."""
    prior = wildcards.prior.removeprefix("-")
    return identification_settings(wildcards.root, f"identified-{prior}" if prior else "identified")


def param_network_settings(wildcards):
    """The parameter network's settings: the two-legged network's of the study root, its
    burner leg's width as the hidden layers'."""
    net = root_network(wildcards)
    keys = ("epochs", "batch_size", "learning_rate", "holdout_fraction", "seed")
    return {**{k: net[k] for k in keys}, "hidden": int(net["burner_hidden"])}


def weighted_network(wildcards):
    """The network settings of a study root with the real pairs at the job's weight."""
    return {**root_network(wildcards), "real_weight": float(wildcards.weight)}


def fine_tune_settings(wildcards):
    """Fine-tuning's settings, seeded by the study root's network seed."""
    return {**FLEET_DATA["fine_tune"], "seed": int(root_network(wildcards)["seed"])}


def fleet_data_inputs(wildcards):
    """The default split's runs of every start of the fleet-data table, and the networks'
    fine-tuning records."""
    return {
        **study_runs("results", FLEET_DATA_METHODS),
        "fine_tuned": [
            f"results/models/network_{prior_fidelity(p)}_finetuned.json" for p in FLEET_DATA_PRIORS
        ],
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
            "(true_model, oracle, identified, param_network, burner/consistent_sim_only, "
            "drive_model) run "
            "once per pair, so their values vary only by which pairs are validation pairs."
        )
    return (
        "Over fleets the machines, the split, the network seed and the simulator seed vary "
        "together; the simulator's priors are the config's in every fleet."
    )


# The findings table (findings.smk): a subset of the conditions table's starts, its order.
FINDINGS_METHODS = list(CONDITIONS.get("findings") or CONDITION_METHODS)
FINDINGS_COVERS = (
    "Over the splits only the training tasks vary (the starts that need no split run once per "
    "pair, so they vary only by which pairs are validation pairs); over the fleets the machines, "
    "the split, the network seed and the simulator seed vary together; along the levels each "
    "value is one level's, and the range spans the levels."
)


def findings_inputs(wildcards):
    """The tables the findings table is read from, and the figures (with their captions) the
    report's opening page shows: the gap figure, and the difficulty figure once the difficulty's
    levels are configured."""
    out = {
        "summary": "results/evidence/table1_summary.csv",
        "gap": "results/evidence/reading/gap_splits.csv",
        "conditions": "results/evidence/reading/conditions.csv",
        "gap_png": "results/evidence/reading/gap.png",
        "gap_caption": "workflow/report/gap_figure.rst",
    }
    if LEVELS:
        out["difficulty_png"] = "results/evidence/difficulty_savings.png"
        out["difficulty_caption"] = "workflow/report/difficulty_savings.rst"
    return out
