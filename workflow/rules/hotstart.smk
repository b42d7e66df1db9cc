rule predict:
    """One method's hot-start p and theta_ref for a study's validation pairs (no torch in ILC
    jobs)."""
    input:
        unpack(predict_inputs),
    output:
        "{study}/predictions/{method}.json",
    log:
        "{study}/logs/predict/{method}.log",
    benchmark:
        "{study}/benchmarks/predict/{method}.tsv"
    wildcard_constraints:
        method=r"direct|burner(_[a-z0-9_]+(-[a-z0-9_]+)?)?|mean|copy|oracle|segment[0-9.]+|transfer"
        + r"|drive_model(-[a-z0-9_]+)?|true_model|oracle_alpha|twin(_no_alpha)?",
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=predict_code,
        split=study_params,
        pairs=prediction_pairs,
        tasks=config["tasks"],
        systems=root_systems_param,
        extra=predict_extra,
    script:
        "../scripts/predict.py"


rule hotstart_ilc:
    """The ILC run of one validation pair hot-started by one method (Sec. IV, V)."""
    input:
        **ILC_SOLVERS,
        rollout=pair_rollout,
        predictions="{study}/predictions/{method}.json",
    output:
        "{study}/hotstart/{method}/sys{system}/task{task}.json",
    log:
        "{study}/logs/hotstart_ilc/{method}_sys{system}_task{task}.log",
    benchmark:
        "{study}/benchmarks/hotstart_ilc/{method}_sys{system}_task{task}.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library(
            "control.model",
            "control.tasks",
            "control.plant",
            "control.ocp",
            "control.ilc",
            "study.pairs",
            "study.runfile",
            "base.runtime",
            "control.codegen",
            "study.ilc_job",
            script="hotstart_ilc",
        ),
        pair=pair_json,
        python=PYTHON,  # the interpreter (inputs.smk): provenance, as the packages are
        script=f"{SCRIPTS}/hotstart_ilc.py",
    shell:  # as benchmark_ilc
        "{params.python} {params.script:q} {wildcards.method} --pair {params.pair:q}"
        " --control {input.control:q} --correction {input.correction:q}"
        " --rollout {input.rollout:q} --predictions {input.predictions:q} --output {output:q}"
        " --threads {threads} 2> {log:q}"


rule table1:
    """Table I: iterations saved and initial-motion improvement per method and system."""
    input:
        **study_runs("results", METHODS),
    output:
        csv="results/table1.csv",
        md="results/table1.md",
        html=report("results/table1.html", caption="../report/table1.rst", category="Table I"),
        rst="results/table1.rst",
    log:
        "results/logs/table1.log",
    benchmark:
        "results/benchmarks/table1.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.table1", "study.runfile"),
        split=SPLIT,
        methods=METHODS,
        fidelity=FIDELITY,
        systems=SYSTEMS,
        paper=PAPER_FLEET,
    script:
        "../scripts/table1.py"


rule diagnostics:
    """Prediction errors next to first-iteration violation and iterations, per method and pair."""
    input:
        **study_runs("results", METHODS),
        predictions=expand("results/predictions/{method}.json", method=METHODS),
        dataset="results/benchmark/dataset.csv",
    output:
        report("results/predictions.csv", caption="../report/predictions.rst", category="Table I"),
    log:
        "results/logs/diagnostics.log",
    benchmark:
        "results/benchmarks/diagnostics.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.diagnostics", "study.table1", "study.runfile"),
        split=SPLIT,
        methods=METHODS,
    script:
        "../scripts/diagnostics.py"
