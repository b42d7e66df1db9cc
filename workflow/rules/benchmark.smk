rule benchmark_ilc:
    """The benchmark ILC run of one machine-task pair (paper Sec. IV-A)."""
    input:
        **ILC_SOLVERS,
        rollout=pair_rollout,
    output:
        "{root}/benchmark/sys{system}/task{task}.json",
    log:
        "{root}/logs/benchmark_ilc/sys{system}_task{task}.log",
    benchmark:
        "{root}/benchmarks/benchmark_ilc/sys{system}_task{task}.tsv"
    priority: STAGE_PRIORITY["training data"]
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
            script="benchmark_ilc",
        ),
        pair=pair_json,
        python=PYTHON,  # the interpreter (inputs.smk): provenance, as the packages are
        script=f"{SCRIPTS}/benchmark_ilc.py",
    shell:  # no script preamble: the job's start-up is Python, numpy, casadi and the library
        "{params.python} {params.script:q} --pair {params.pair:q} --control {input.control:q}"
        " --correction {input.correction:q} --rollout {input.rollout:q} --output {output:q}"
        " --threads {threads} 2> {log:q}"


rule benchmark_dataset:
    """All benchmark runs as one table (dataset.csv) and the last theta_ref of each run."""
    input:
        runs=benchmark_runs,
    output:
        table=report(
            "{root}/benchmark/dataset.csv",
            caption="../report/dataset.rst",
            category="Benchmark",
        ),
        theta_ref="{root}/benchmark/theta_ref.npz",
    log:
        "{root}/logs/benchmark_dataset.log",
    benchmark:
        "{root}/benchmarks/benchmark_dataset.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.dataset", "study.runfile"),
    script:
        "../scripts/benchmark_dataset.py"
