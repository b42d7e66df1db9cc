# Input functions of a study root's files: benchmark runs, burner runs, the simulated sets, the
# networks and a pair's ILC settings.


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
