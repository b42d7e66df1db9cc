# Evidence beyond one Table I (not in `all`): `snakemake --cores 2 evidence`, or one of its
# sub-targets evidence_precision, evidence_splits, evidence_fidelity, evidence_fraction.


rule study_table:
    """Table I of one study (split) for the methods the evidence compares."""
    input:
        unpack(study_table_inputs),
    output:
        "{study}/table1_evidence.csv",
    log:
        "{study}/logs/table1_evidence.log",
    benchmark:
        "{study}/benchmarks/table1_evidence.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.table1", "study.runfile", "learning.simulator"),
        split=study_params,
        methods=study_methods,
        key=study_key,
        fidelity=FIDELITY,
        paper=study_paper,
    script:
        "../scripts/study_table.py"


rule table1_splits:
    """Table I over the evidence splits: every split's rows, and mean, spread and interval."""
    input:
        tables=[f"{study_dir(seed, DEFAULT_K)}/table1_evidence.csv" for seed in SPLIT_SEEDS],
    output:
        rows="results/evidence/table1_splits.csv",
        summary="results/evidence/table1_summary.csv",
        md="results/evidence/table1_summary.md",
        html=report(
            "results/evidence/table1_summary.html",
            caption="../report/table1_summary.rst",
            category="Evidence",
        ),
        rst="results/evidence/table1_summary.rst",
    log:
        "results/logs/table1_splits.log",
    benchmark:
        "results/benchmarks/table1_splits.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.evidence", "study.table1", "base.runtime"),
        level=EVIDENCE["level"],
    script:
        "../scripts/table1_splits.py"


rule precision_curve:
    """Iterations saved against initial motion for starts between benchmark and converged."""
    input:
        benchmark=validation_runs("benchmark"),
        segments=[run for m in ["oracle", *SEGMENTS] for run in validation_runs(m)],
        table="results/table1_evidence.csv",
        mean="results/table1.csv",
    output:
        report(
            "results/evidence/precision_curve.csv",
            caption="../report/precision_curve.rst",
            category="Evidence",
        ),
    log:
        "results/logs/precision_curve.log",
    benchmark:
        "results/benchmarks/precision_curve.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.evidence", "study.table1", "study.runfile"),
        split=SPLIT,
        lams=EVIDENCE["precision_lams"],
    script:
        "../scripts/precision_curve.py"


rule training_fraction:
    """Table I against the number of training tasks per training system."""
    input:
        tables=[f"{study_dir(seed, k)}/table1_evidence.csv" for k, seed in FRACTION_STUDIES],
    output:
        report(
            "results/evidence/training_fraction.csv",
            caption="../report/training_fraction.rst",
            category="Evidence",
        ),
    log:
        "results/logs/training_fraction.log",
    benchmark:
        "results/benchmarks/training_fraction.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.evidence", "base.runtime"),
        level=EVIDENCE["level"],
        n_pairs=len(SYSTEMS) * len(TASKS),
        untrained=UNTRAINED_SYSTEMS,
        fidelity=FIDELITY,
    script:
        "../scripts/training_fraction.py"


rule fidelity_labels:
    """Do the simulator's labels agree with its machines? The label check of each fidelity."""
    input:
        **ILC_SOLVERS,
        label=solver("control_step", config["simulator"]["ocp_substeps"]),
        drive=drive_solver(config["simulator"]["plant_extras"]["delay_ticks"]),
        rollouts=FIDELITY_ROLLOUTS,
    output:
        rows="results/evidence/fidelity_labels.csv",
        summary=report(
            "results/evidence/fidelity_summary.csv",
            caption="../report/fidelity_summary.rst",
            category="Evidence",
        ),
    log:
        "results/logs/fidelity_labels.log",
    benchmark:
        "results/benchmarks/fidelity_labels.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        code=library(
            "study.fidelity",
            "control.drive_ocp",
            "learning.simulator",
            "control.ilc",
            "control.ocp",
            "control.plant",
            "control.model",
            "control.codegen",
        ),
        config={k: config[k] for k in ("N", "dt", "model", "ilc", "simulation", "simulator")},
        machines=EVIDENCE["fidelity_machines"],
    script:
        "../scripts/fidelity_labels.py"


for figure in EVIDENCE_FIGURES:

    rule:
        name:
            f"fig_{figure}"
        input:
            **EVIDENCE_FIGURE_INPUTS[figure],
        output:
            png=report(
                f"results/evidence/{figure}.png",
                caption=f"../report/{figure}.rst",
                category="Evidence",
            ),
            pdf=f"results/evidence/{figure}.pdf",
        log:
            f"results/logs/fig_{figure}.log",
        benchmark:
            f"results/benchmarks/fig_{figure}.tsv"
        conda:
            STUDY_ENV
        threads: 1
        resources:
            mem_mb=500,
            runtime=5,
        params:
            code=library("study.figures", "study.runfile", "study.table1"),
            figure=figure,
            level=EVIDENCE["level"],
        script:
            "../scripts/figure.py"


rule hybrid_predict:
    """A method's predictions with p or theta_ref replaced by the converged one (diagnosis)."""
    input:
        predictions="{study}/predictions/{method}.json",
        oracle="results/predictions/oracle.json",
    output:
        "{study}/predictions/hybrid_{part}_{method}.json",
    log:
        "{study}/logs/hybrid_predict/{part}_{method}.log",
    benchmark:
        "{study}/benchmarks/hybrid_predict/{part}_{method}.tsv"
    wildcard_constraints:
        part="p|theta",
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.diagnosis", "study.runfile"),
    script:
        "../scripts/hybrid_predict.py"


rule hybrid_table:
    """Table I of each method beside its hybrid starts and the oracle (default split)."""
    input:
        **study_runs("results", HYBRID_METHODS),
    output:
        report(
            "results/evidence/hybrid.csv",
            caption="../report/hybrid.rst",
            category="Evidence",
        ),
    log:
        "results/logs/hybrid_table.log",
    benchmark:
        "results/benchmarks/hybrid_table.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.table1", "study.runfile"),
        split=SPLIT,
        methods=HYBRID_METHODS,
        paper=PAPER_FLEET,
    script:
        "../scripts/hybrid_table.py"


rule evidence_diagnosis:
    """Sub-target: which part of a hot start (p or theta_ref) costs the iterations."""
    input:
        "results/evidence/hybrid.csv",


rule evidence_precision:
    """Sub-target: the precision curve with every method on it."""
    input:
        expand("results/evidence/precision_curve.{ext}", ext=["csv", "png", "pdf"]),


rule evidence_splits:
    """Sub-target: Table I over the splits, with intervals."""
    input:
        "results/evidence/table1_splits.csv",
        "results/evidence/table1_summary.md",
        expand("results/evidence/table1_intervals.{ext}", ext=["png", "pdf"]),


rule evidence_fidelity:
    """Sub-target: the label check of the simulator fidelities."""
    input:
        "results/evidence/fidelity_summary.csv",


rule evidence_fraction:
    """Sub-target: the training-fraction curve."""
    input:
        expand("results/evidence/training_fraction.{ext}", ext=["csv", "png", "pdf"]),


rule evidence:
    """Everything of the evidence: precision curve, splits, fidelity check, fraction curve, the
    hybrid diagnosis, who earns the saving (credit, priors, fleets, the rule), how hard the
    benchmark is, its calibration, Table I at the calibrated difficulty and along the
    difficulty once they are configured, and how far each start is from reading the machine."""
    input:
        rules.evidence_precision.input,
        rules.evidence_splits.input,
        rules.evidence_fidelity.input,
        rules.evidence_fraction.input,
        rules.evidence_diagnosis.input,
        "results/evidence/credit.md",
        "results/evidence/consistency_summary.md",
        "results/evidence/transient_summary.md",
        "results/evidence/burner_use.md",
        "results/evidence/prior_shift.md",
        expand("results/evidence/prior_shift.{ext}", ext=["png", "pdf"]),
        "results/evidence/fleets_summary.md",
        "results/evidence/fleets_credit.md",
        expand("results/evidence/fleets_intervals.{ext}", ext=["png", "pdf"]),
        "results/evidence/rule_sensitivity.md",
        "results/evidence/benchmark_difficulty.md",
        "results/evidence/calibration.md",
        "results/evidence/unmodelled_levels.md",
        unmodelled_outputs(),
        hardness_outputs(),
        READING_OUTPUTS,
        FINDINGS_OUTPUTS,
