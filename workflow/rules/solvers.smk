rule build_solver:
    """Compile the NLP of one ILC step (control or correction) to a shared library."""
    input:
        code=library("model", "ocp"),
    output:
        "results/solvers/{step}.so",
    params:
        N=config["N"],
        dt=config["dt"],
        substeps=config["ilc"]["model_substeps"],
    log:
        "results/logs/build_solver/{step}.log",
    benchmark:
        "results/benchmarks/build_solver/{step}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
    conda:
        STUDY_ENV
    script:
        "../scripts/build_solver.py"
