# Half the way to the true model (evidence, not in `all`): how much of what reading a machine's
# burner run is worth (true_model) each start gets. Targets: evidence_identified (the fit, its
# check on virtual machines, its Table I rows), evidence_reading (everything of it).


ruleorder: predict_ensemble > predict


rule identify:
    """Fit the consistent simulator's parameters to one machine's burner run (``identified``)."""
    input:
        burner="{root}/burner/sys{system}.csv",
        control=ILC_SOLVERS["control"],
        rollouts=IDENTIFICATION_ROLLOUTS,
    output:
        "{root}/identified/sys{system}.json",
    log:
        "{root}/logs/identify/sys{system}.log",
    benchmark:
        "{root}/benchmarks/identify/sys{system}.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        code=library("learning.identify", "control.ocp", "base.runtime"),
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
            f"{wildcards.root}/identified/sys{s}.json" for s in root_systems(wildcards.root)
        ],
    output:
        "{root}/predictions/identified.json",
    log:
        "{root}/logs/predict/identified.log",
    benchmark:
        "{root}/benchmarks/predict/identified.tsv"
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


rule reading_study_table:
    """Table I of one study for the starts that read the machine (the gap table's rows)."""
    input:
        unpack(reading_study_inputs),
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


rule evidence_identified:
    """Sub-target: the identified start, its check against the truth, its Table I rows."""
    input:
        READING_OUTPUTS[:3],


rule evidence_virtual:
    """Sub-target: every start on the virtual validation set."""
    input:
        "results/evidence/reading/virtual_validation.md",


rule evidence_reading:
    """Everything of the reading evidence (docs/evidence.md, "Reading the machine")."""
    input:
        READING_OUTPUTS,
