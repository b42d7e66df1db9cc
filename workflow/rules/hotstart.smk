rule predict:
    """One method's hot-start p and theta_ref for every validation pair (no torch in ILC jobs)."""
    input:
        unpack(predict_inputs),
    output:
        "results/predictions/{method}.json",
    log:
        "results/logs/predict/{method}.log",
    benchmark:
        "results/benchmarks/predict/{method}.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        split=SPLIT,
        tasks=config["tasks"],
        systems=SYSTEMS,
    script:
        "../scripts/predict.py"


rule hotstart_ilc:
    """The ILC run of one validation pair hot-started by one method (Sec. IV, V)."""
    input:
        **ILC_SOLVERS,
        rollout=pair_rollout,
        predictions="results/predictions/{method}.json",
        code=library(
            "model", "tasks", "plant", "ocp", "ilc", "study", "runfile", "runtime", "codegen"
        ),
    output:
        "results/hotstart/{method}/sys{system}/task{task}.json",
    log:
        "results/logs/hotstart_ilc/{method}_sys{system}_task{task}.log",
    benchmark:
        "results/benchmarks/hotstart_ilc/{method}_sys{system}_task{task}.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
    params:
        pair=benchmark_pair,
    script:
        "../scripts/hotstart_ilc.py"


rule table1:
    """Table I: iterations saved and initial-motion improvement per method and system."""
    input:
        benchmark=validation_runs("benchmark"),
        hotstart=[run for m in METHODS for run in validation_runs(m)],
        code=library("table1", "runfile"),
    output:
        csv=report("results/table1.csv", caption="../report/table1.rst", category="Table I"),
        md="results/table1.md",
    log:
        "results/logs/table1.log",
    benchmark:
        "results/benchmarks/table1.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        split=SPLIT,
        methods=METHODS,
    script:
        "../scripts/table1.py"


rule diagnostics:
    """Prediction errors next to first-iteration violation and iterations, per method and pair."""
    input:
        predictions=expand("results/predictions/{method}.json", method=METHODS),
        benchmark=validation_runs("benchmark"),
        hotstart=[run for m in METHODS for run in validation_runs(m)],
        dataset="results/benchmark/dataset.csv",
        code=library("diagnostics", "table1", "runfile"),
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
    params:
        split=SPLIT,
        methods=METHODS,
    script:
        "../scripts/diagnostics.py"
