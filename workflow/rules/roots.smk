# The study roots: results/ and every root of the evidence laid out like it (fleets, difficulty
# settings, fleets at a setting, the virtual machines), each root's config and machines.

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
