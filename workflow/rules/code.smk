# What a job depends on besides its files: the compiled solvers and rollouts, the library code
# (by digest), and its priority among the ready jobs.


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


def solver_flags(wildcards):
    """The C compiler's flags for a step's NLP: -O1, and -O0 for the drive-aware step of a delay
    other than the consistent simulator's prior one. The prior's delay is the one the labels and
    nearly every fit read; the others serve a few fits and starts, compile in a quarter of the
    time and solve 2.5 times slower, to the same bits (docs/performance.md)."""
    prior = int(config["simulator"]["consistent"]["delay_ticks"])
    if wildcards.step.startswith("drive_control_step_d") and wildcards.step != (
        f"drive_control_step_d{prior}"
    ):
        return "-O0"
    return "-O1"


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
