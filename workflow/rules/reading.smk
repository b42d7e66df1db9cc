# Half the way to the true model (evidence, not in `all`): how much of what reading a machine's
# burner run is worth (true_model) each start gets. Targets: evidence_identified (the fit, its
# check on virtual machines, its Table I rows), evidence_reading (everything of it).


ruleorder: predict_ensemble > predict
ruleorder: predict_informed > predict


rule identify:
    """Fit the consistent simulator's parameters to one machine's burner run (``identified``;
    ``identified-{prior}`` under a prior of the sweep; ``identified_k{k}`` to the average of k
    burner runs, weighted by their spread)."""
    input:
        burner=fit_burner_runs,
        control=ILC_SOLVERS["control"],
        rollouts=IDENTIFICATION_ROLLOUTS,
        sensitivities=IDENTIFICATION_SENSITIVITIES,
    output:
        "{root}/{fit}/sys{system}.json",
    log:
        "{root}/logs/identify/{fit}_sys{system}.log",
    benchmark:
        "{root}/benchmarks/identify/{fit}_sys{system}.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        code=library("learning.identify", "learning.repeats", "control.ocp", "base.runtime"),
        config=identification_config,
    script:
        "../scripts/identify.py"


rule train_network_member:
    """A member of the network ensemble: the consistent network with network/seed + member."""
    input:
        unpack(root_dataset),
        simulated=member_shards,
        burner=root_burner_runs,
    output:
        model="{study}/models/network_consistent_seed{member}.pt",
        curves="{study}/models/network_loss_consistent_seed{member}.csv",
        metrics="{study}/models/network_consistent_seed{member}.json",
    log:
        "{study}/logs/train_network_consistent_seed{member}.log",
    benchmark:
        "{study}/benchmarks/train_network_consistent_seed{member}.tsv"
    wildcard_constraints:
        member=r"[1-9]\d*",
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
        network=member_network,
        N=config["N"],
    script:
        "../scripts/train_network.py"


rule predict_ensemble:
    """The ensemble's start: the mean p and theta_ref of its networks, for a study's pairs."""
    input:
        models=ensemble_models,
        burner=root_burner_runs,
    output:
        "{study}/predictions/burner_consistent_ensemble{size}.json",
    log:
        "{study}/logs/predict/burner_consistent_ensemble{size}.log",
    benchmark:
        "{study}/benchmarks/predict/burner_consistent_ensemble{size}.tsv"
    wildcard_constraints:
        size=str(ENSEMBLE),
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library(
            "study.predict",
            "study.reading",
            "learning.network",
            "learning.burner_data",
            "base.runtime",
        ),
        pairs=ensemble_pairs,
        tasks=config["tasks"],
        systems=root_systems_param,
    script:
        "../scripts/predict_ensemble.py"


rule predict_identified:
    """The identified start of every pair of a study root: the consistent labels' control step
    on each machine as its fit reads it."""
    input:
        drive=[drive_solver(d) for d in IDENTIFICATION_DELAYS],
        fits=lambda wildcards: [
            f"{wildcards.root}/{wildcards.fit}/sys{s}.json" for s in root_systems(wildcards.root)
        ],
    output:
        "{root}/predictions/{fit}.json",
    log:
        "{root}/logs/predict/{fit}.log",
    benchmark:
        "{root}/benchmarks/predict/{fit}.tsv"
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library("study.predict", "learning.identify", "control.drive_ocp", "base.runtime"),
        pairs=identified_pairs,
        tasks=config["tasks"],
        delays=IDENTIFICATION_DELAYS,
        config=identification_config,
    script:
        "../scripts/predict_identified.py"


rule param_network_reading:
    """One machine as the parameter network reads its burner run, written as a fit document
    (the source of the twin of that reading)."""
    input:
        "{root}/predictions/param_network.json",
    output:
        "{root}/param_network/sys{system}.json",
    log:
        "{root}/logs/param_network_reading/sys{system}.log",
    benchmark:
        "{root}/benchmarks/param_network_reading/sys{system}.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=200,
        runtime=2,
    params:
        code=library("base.runtime"),
        delay=lambda wildcards: fidelity_simulator("consistent", wildcards.root)["consistent"][
            "delay_ticks"
        ],
    script:
        "../scripts/param_network_reading.py"


rule train_network_weighted:
    """The network of a simulated set with the study's real pairs at another weight."""
    input:
        unpack(root_dataset),
        simulated=simulated_shards,
        burner=root_burner_runs,
    output:
        model="{study}/models/network_{fidelity}_w{weight}.pt",
        curves="{study}/models/network_loss_{fidelity}_w{weight}.csv",
        metrics="{study}/models/network_{fidelity}_w{weight}.json",
    log:
        "{study}/logs/train_network_{fidelity}_w{weight}.log",
    benchmark:
        "{study}/benchmarks/train_network_{fidelity}_w{weight}.tsv"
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
        network=weighted_network,
        N=config["N"],
    script:
        "../scripts/train_network.py"


rule fine_tune_network:
    """The network of a simulated set alone, fine-tuned on a study's real training pairs."""
    input:
        unpack(root_dataset),
        model=lambda wildcards: (
            f"{root_of(wildcards.study)}/models/network_{wildcards.fidelity}_sim_only.pt"
        ),
        burner=root_burner_runs,
    output:
        model="{study}/models/network_{fidelity}_finetuned.pt",
        metrics="{study}/models/network_{fidelity}_finetuned.json",
    log:
        "{study}/logs/fine_tune_network_{fidelity}.log",
    benchmark:
        "{study}/benchmarks/fine_tune_network_{fidelity}.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: config["network"]["threads"]
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library(
            "learning.fine_tune",
            "learning.network",
            "learning.burner_data",
            "learning.training",
            "base.runtime",
        ),
        split=study_params,
        tasks=config["tasks"],
        systems=root_systems_param,
        fine_tune=fine_tune_settings,
    script:
        "../scripts/fine_tune_network.py"


rule fleet_data:
    """The fleet's data given a fair chance (default split): the network at each weight of the
    real pairs and fine-tuned on them, beside identified and drive_model, under the default
    prior and the priors that cost the network most."""
    input:
        unpack(fleet_data_inputs),
    output:
        csv=report(
            "results/evidence/reading/fleet_data.csv",
            caption="../report/fleet_data.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/fleet_data.md",
    log:
        "results/logs/fleet_data.log",
    benchmark:
        "results/benchmarks/fleet_data.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.fleet_data", "study.table1", "study.runfile", "base.runtime"),
        pairs=validation("results"),
        settings=FLEET_DATA_SETTINGS,
        weights=FLEET_DATA["real_weights"],
        bootstrap=EVIDENCE["bootstrap"],
    script:
        "../scripts/fleet_data.py"


rule wrong_priors:
    """The larger networks under wrong priors (default split): the consistent network of the
    largest simulated set and the parameter network under each prior of fleet_data/priors,
    beside today's consistent network and identified under the same prior."""
    input:
        unpack(lambda wildcards: study_runs("results", WRONG_PRIOR_METHODS)),
    output:
        csv=report(
            "results/evidence/reading/wrong_priors.csv",
            caption="../report/wrong_priors.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/wrong_priors.md",
    log:
        "results/logs/wrong_priors.log",
    benchmark:
        "results/benchmarks/wrong_priors.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.wrong_priors", "study.table1", "study.runfile", "base.runtime"),
        pairs=validation("results"),
        settings=WRONG_PRIOR_SETTINGS,
        bootstrap=EVIDENCE["bootstrap"],
    script:
        "../scripts/wrong_priors.py"


rule consistent_fraction:
    """The consistent network against the training tasks per training system, beside the
    network of the simulated set alone: do more real pairs help it?"""
    input:
        tables=[f"{study_dir(seed, k)}/table1_evidence.csv" for k, seed in FRACTION_STUDIES],
    output:
        csv=report(
            "results/evidence/reading/consistent_fraction.csv",
            caption="../report/consistent_fraction.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/consistent_fraction.md",
    log:
        "results/logs/consistent_fraction.log",
    benchmark:
        "results/benchmarks/consistent_fraction.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.fleet_data", "study.reading", "learning.simulator", "base.runtime"),
        network=burner_method("consistent", FIDELITY),
        fidelity=FIDELITY,
        level=EVIDENCE["level"],
        scopes=CREDIT_SCOPES,
        n_pairs=len(SYSTEMS) * len(TASKS),
        covers=(
            "Over splits only the training tasks vary (the first evidence/fraction_splits "
            "split seeds, all of them at the default number): the machines, the network seed "
            "and the simulator seed stay; the network of the simulated set alone runs once per "
            "pair, so its values vary only by which pairs are validation pairs."
        ),
    script:
        "../scripts/consistent_fraction.py"


rule train_param_network:
    """The physics head: a network that reads a machine's parameters from its burner run,
    trained on a study root's consistent simulated set (under a prior of evidence/priors: its
    set under that prior)."""
    input:
        simulated=lambda wildcards: shard_files(
            wildcards.root, prior_fidelity(wildcards.prior.removeprefix("-"))
        ),
    output:
        model="{root}/models/param_network{prior}.pt",
        curves="{root}/models/param_network{prior}_loss.csv",
        metrics="{root}/models/param_network{prior}.json",
    log:
        "{root}/logs/train_param_network{prior}.log",
    benchmark:
        "{root}/benchmarks/train_param_network{prior}.tsv"
    wildcard_constraints:
        prior=PRIOR_SUFFIX,
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: config["network"]["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        code=library(
            "learning.param_network",
            "learning.identify",
            "learning.burner_data",
            "base.runtime",
        ),
        config=param_network_config,
        network=param_network_settings,
    script:
        "../scripts/train_param_network.py"


rule predict_param_network:
    """The physics head's start of every pair of a study root: the consistent labels' control
    step on each machine as the parameter network reads its burner run (at the delay of its
    prior)."""
    input:
        model=lambda wildcards: (
            f"{network_root(wildcards.root)}/models/param_network{wildcards.prior}.pt"
        ),
        burner=root_burner_runs,
        drive=lambda wildcards: drive_solver(
            param_network_config(wildcards)["simulator"]["consistent"]["delay_ticks"]
        ),
    output:
        "{root}/predictions/param_network{prior}.json",
    log:
        "{root}/logs/predict/param_network{prior}.log",
    benchmark:
        "{root}/benchmarks/predict/param_network{prior}.tsv"
    wildcard_constraints:
        prior=PRIOR_SUFFIX,
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library(
            "study.predict",
            "learning.param_network",
            "learning.identify",
            "learning.burner_data",
            "control.drive_ocp",
            "base.runtime",
        ),
        pairs=identified_pairs,
        tasks=config["tasks"],
        systems=root_systems_param,
        config=param_network_config,
    script:
        "../scripts/predict_param_network.py"


rule identify_simulated:
    """Every simulated machine of a shard of the consistent set identified from its burner run
    (at the simulator's one delay), the informed network's inputs."""
    input:
        shard=lambda wildcards: shard_files(wildcards.root, "consistent")[int(wildcards.shard)],
        control=ILC_SOLVERS["control"],
        rollouts=simulated_fit_rollouts,
        sensitivities=simulated_fit_sensitivities,
    output:
        "{root}/simulated/consistent/fits/shard{shard}.npz",
    log:
        "{root}/logs/identify_simulated/shard{shard}.log",
    benchmark:
        "{root}/benchmarks/identify_simulated/shard{shard}.tsv"
    priority: STAGE_PRIORITY["training data"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=800,
        runtime=60,
    params:
        code=library("learning.identify", "control.ocp", "learning.simulator", "base.runtime"),
        config=identification_config,
    script:
        "../scripts/identify_simulated.py"


rule train_network_informed:
    """The two-legged network given the identified parameters as extra inputs."""
    input:
        unpack(root_dataset),
        simulated=member_shards,
        fits=lambda wildcards: simulated_fits(wildcard_root(wildcards)),
        burner=root_burner_runs,
        machine_fits=lambda wildcards: [
            f"{wildcard_root(wildcards)}/identified/sys{s}.json"
            for s in root_systems(wildcard_root(wildcards))
        ],
    output:
        model="{study}/models/network_consistent_informed.pt",
        curves="{study}/models/network_loss_consistent_informed.csv",
        metrics="{study}/models/network_consistent_informed.json",
    log:
        "{study}/logs/train_network_consistent_informed.log",
    benchmark:
        "{study}/benchmarks/train_network_consistent_informed.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: config["network"]["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    params:
        code=library(
            "learning.informed", "learning.burner_data", "learning.training", "base.runtime"
        ),
        split=study_params,
        tasks=config["tasks"],
        systems=root_systems_param,
        network=root_network,
        N=config["N"],
    script:
        "../scripts/train_network_informed.py"


rule predict_informed:
    """The informed network's start for a study's validation pairs."""
    input:
        model=lambda wildcards: (
            f"{network_root(wildcards.study)}/models/network_consistent_informed.pt"
        ),
        metrics=lambda wildcards: (
            f"{network_root(wildcards.study)}/models/network_consistent_informed.json"
        ),
        burner=root_burner_runs,
        fits=lambda wildcards: [
            f"{root_of(wildcards.study)}/identified/sys{s}.json"
            for s in root_systems(root_of(wildcards.study))
        ],
    output:
        "{study}/predictions/{method}.json",
    log:
        "{study}/logs/predict/{method}.log",
    benchmark:
        "{study}/benchmarks/predict/{method}.tsv"
    wildcard_constraints:
        method="burner_consistent_informed",
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library("learning.informed", "learning.burner_data", "base.runtime"),
        pairs=ensemble_pairs,
        tasks=config["tasks"],
        systems=root_systems_param,
    script:
        "../scripts/predict_informed.py"


rule identification_summary:
    """The fitted parameters against the truth: the study's and the fleets' machines, and the
    held-out virtual machines; which parameters the burner run determines."""
    input:
        unpack(identification_inputs),
    output:
        rows="results/evidence/reading/identification.csv",
        summary=report(
            "results/evidence/reading/identification_summary.csv",
            caption="../report/identification.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/identification.md",
    log:
        "results/logs/identification_summary.log",
    benchmark:
        "results/benchmarks/identification_summary.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.reading", "learning.identify", "base.runtime"),
        machines=identification_truths,
        virtual_root=VIRTUAL_ROOT,
    script:
        "../scripts/identification_summary.py"


rule virtual_validation:
    """Every start on the held-out virtual machines, run through the ILC like a real pair:
    iterations saved and the label error against true_model."""
    input:
        unpack(virtual_inputs),
    output:
        csv=report(
            "results/evidence/reading/virtual_validation.csv",
            caption="../report/virtual_validation.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/virtual_validation.md",
    log:
        "results/logs/virtual_validation.log",
    benchmark:
        "results/benchmarks/virtual_validation.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.reading", "study.table1", "study.runfile", "base.runtime"),
        pairs=validation(VIRTUAL_ROOT),
        methods=VIRTUAL_METHODS,
        reference="true_model",
        network=burner_method("consistent", FIDELITY),
        bootstrap=EVIDENCE["bootstrap"],
    script:
        "../scripts/virtual_validation.py"


rule variant_choice:
    """The network variants the written choice rule picks from the virtual validation table,
    checked against the config's evidence/reading/chosen (a config that differs is refused)."""
    input:
        "results/evidence/reading/virtual_validation.csv",
    output:
        csv="results/evidence/reading/variant_choice.csv",
        md="results/evidence/reading/variant_choice.md",
    log:
        "results/logs/variant_choice.log",
    benchmark:
        "results/benchmarks/variant_choice.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.reading", "base.runtime"),
        candidates=VARIANT_CANDIDATES,
        chosen=EVIDENCE["reading"]["chosen"],
        network=burner_method("consistent", FIDELITY),
    script:
        "../scripts/variant_choice.py"


rule reading_study_table:
    """Table I of one study for the starts that read the machine (the gap table's rows)."""
    input:
        unpack(reading_study_inputs),
        choice=VARIANT_CHOICE,
    output:
        "{study}/table1_reading.csv",
    log:
        "{study}/logs/table1_reading.log",
    benchmark:
        "{study}/benchmarks/table1_reading.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.table1", "study.runfile", "learning.simulator"),
        split=study_params,
        methods=READING_METHODS,
        key=study_key,
        fidelity=FIDELITY,
        paper=study_paper,
    script:
        "../scripts/study_table.py"


rule gap_table:
    """How far each start is from true_model and from the consistent network, over the splits
    or over the fleets."""
    input:
        tables=gap_tables,
    output:
        rows="results/evidence/reading/gap_{unit}_rows.csv",
        csv=report(
            "results/evidence/reading/gap_{unit}.csv",
            caption="../report/gap.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/gap_{unit}.md",
    log:
        "results/logs/gap_table/{unit}.log",
    benchmark:
        "results/benchmarks/gap_table/{unit}.tsv"
    wildcard_constraints:
        unit="splits|fleets",
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.reading", "base.runtime"),
        methods=GAP_LABELS,
        reference="true_model",
        network="burner/consistent",
        scopes=CREDIT_SCOPES,
        level=EVIDENCE["level"],
        covers=gap_covers,
    script:
        "../scripts/gap_table.py"


rule fig_gap:
    """The gap figure: every start's saving over the splits and over the fleets."""
    input:
        splits="results/evidence/reading/gap_splits.csv",
        fleets="results/evidence/reading/gap_fleets.csv",
    output:
        png=report(
            "results/evidence/reading/gap.png",
            caption="../report/gap_figure.rst",
            category="Evidence",
        ),
        pdf="results/evidence/reading/gap.pdf",
    log:
        "results/logs/fig_gap.log",
    benchmark:
        "results/benchmarks/fig_gap.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.gap_figure", "study.figures"),
        methods=GAP_LABELS,
        reference="true_model",
        scope="average",
    script:
        "../scripts/fig_gap.py"


rule evidence_identified:
    """Sub-target: the identified start, its check against the truth, its Table I rows."""
    input:
        READING_OUTPUTS[:3],


rule evidence_virtual:
    """Sub-target: every start on the virtual validation set."""
    input:
        "results/evidence/reading/virtual_validation.md",


rule evidence_fleet_data:
    """Sub-target: the fleet's data given a fair chance (default split, three priors; the
    consistent network's training-fraction curve)."""
    input:
        "results/evidence/reading/fleet_data.md",
        "results/evidence/reading/consistent_fraction.md",


rule evidence_wrong_priors:
    """Sub-target: the larger networks under wrong priors."""
    input:
        "results/evidence/reading/wrong_priors.md",


rule evidence_reading:
    """Everything of the reading evidence (docs/evidence.md, "Reading the machine")."""
    input:
        READING_OUTPUTS,
