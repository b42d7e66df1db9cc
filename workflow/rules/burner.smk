rule burner_run:
    """A real machine's burner run (Sec. IV-C): its x_slider under the default parameters."""
    input:
        control=ILC_SOLVERS["control"],
    output:
        "{root}/burner/sys{system}.csv",
    log:
        "{root}/logs/burner_run/sys{system}.log",
    benchmark:
        "{root}/benchmarks/burner_run/sys{system}.tsv"
    priority: STAGE_PRIORITY["training data"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library(
            "learning.burner", "control.plant", "study.pairs", "control.model", "control.tasks"
        ),
        pair=burner_pair,
        reference_task=config["example_task"],
    script:
        "../scripts/burner_run.py"


rule burner_repeat:
    """Repeat r of a real machine's burner run: trial [seed, system, 0, r] (r = 0 is the burner
    run itself)."""
    input:
        control=ILC_SOLVERS["control"],
    output:
        "{root}/burner_repeats/sys{system}_r{repeat}.csv",
    log:
        "{root}/logs/burner_repeat/sys{system}_r{repeat}.log",
    benchmark:
        "{root}/benchmarks/burner_repeat/sys{system}_r{repeat}.tsv"
    priority: STAGE_PRIORITY["training data"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library(
            "learning.burner",
            "learning.repeats",
            "control.plant",
            "study.pairs",
            "control.model",
            "control.tasks",
        ),
        pair=burner_pair,
        reference_task=config["example_task"],
    script:
        "../scripts/burner_repeat.py"


rule simulate:
    """One shard of the randomized simulated set: virtual machines, burner runs, OCP labels."""
    input:
        control=ILC_SOLVERS["control"],
        label=label_solver,
        rollouts=simulator_rollouts,
    output:
        "{root}/simulated/{fidelity}/shard{shard}.npz",
    log:
        "{root}/logs/simulate/{fidelity}_shard{shard}.log",
    benchmark:
        "{root}/benchmarks/simulate/{fidelity}_shard{shard}.tsv"
    priority: STAGE_PRIORITY["training data"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=800,
        runtime=20,
    params:
        code=library(
            "learning.simulator",
            "learning.burner",
            "control.plant",
            "control.model",
            "control.tasks",
            "control.ocp",
            "control.drive_ocp",
            "control.codegen",
        ),
        config=simulator_config,
    script:
        "../scripts/simulate.py"


rule train_network:
    """The two-legged network of Fig. 7 on a simulated set and a study's real training pairs."""
    input:
        unpack(root_dataset),
        simulated=simulated_shards,
        burner=root_burner_runs,
    output:
        model="{study}/models/network_{fidelity}.pt",
        curves="{study}/models/network_loss_{fidelity}.csv",
        metrics="{study}/models/network_{fidelity}.json",
    log:
        "{study}/logs/train_network_{fidelity}.log",
    benchmark:
        "{study}/benchmarks/train_network_{fidelity}.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: config["network"]["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        code=library(
            "learning.network", "learning.burner_data", "learning.training", "base.runtime"
        ),
        split=study_params,
        tasks=config["tasks"],
        systems=root_systems_param,
        network=root_network,
        N=config["N"],
    script:
        "../scripts/train_network.py"


rule learning_curve:
    """Held-out loss against the size of the simulated set (not in `all`: it chose its size)."""
    input:
        simulated=expand(
            "results/simulated/{fidelity}/shard{shard}.npz", fidelity=FIDELITY, shard=SHARDS
        ),
        burner=expand("results/burner/sys{system}.csv", system=SYSTEMS),
        dataset="results/benchmark/dataset.csv",
        theta_ref="results/benchmark/theta_ref.npz",
    output:
        csv="results/models/learning_curve.csv",
    log:
        "results/logs/learning_curve.log",
    benchmark:
        "results/benchmarks/learning_curve.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: config["network"]["threads"]
    resources:
        mem_mb=2000,
        runtime=60,
    params:
        code=library(
            "learning.network", "learning.burner_data", "learning.training", "base.runtime"
        ),
        split=SPLIT,
        tasks=config["tasks"],
        systems=SYSTEMS,
        network=config["network"],
        N=config["N"],
        fractions=[0.0625, 0.125, 0.25, 0.5, 1.0],
    script:
        "../scripts/learning_curve.py"


rule train_network_sim_only:
    """The network of a simulated set alone (evidence: what the 14 real pairs add; for the
    consistent simulator ``burner_sim_only``)."""
    input:
        unpack(root_dataset),
        simulated=simulated_shards,
        burner=root_burner_runs,
    output:
        model="{root}/models/network_{fidelity}_sim_only.pt",
        curves="{root}/models/network_loss_{fidelity}_sim_only.csv",
        metrics="{root}/models/network_{fidelity}_sim_only.json",
    log:
        "{root}/logs/train_network_{fidelity}_sim_only.log",
    benchmark:
        "{root}/benchmarks/train_network_{fidelity}_sim_only.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: config["network"]["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        code=library(
            "learning.network", "learning.burner_data", "learning.training", "base.runtime"
        ),
        split={"train": [], "validation": []},
        tasks=config["tasks"],
        systems=root_systems_param,
        network=sim_only_network,
        N=config["N"],
    script:
        "../scripts/train_network.py"
