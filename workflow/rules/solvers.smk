rule build_solver:
    """Compile the NLP of one ILC step (control or correction) to a shared library."""
    input:
        code=library("model", "ocp"),
    output:
        "results/solvers/{step}_rk{substeps}.so",
    params:
        N=config["N"],
        dt=config["dt"],
    log:
        "results/logs/build_solver/{step}_rk{substeps}.log",
    benchmark:
        "results/benchmarks/build_solver/{step}_rk{substeps}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
    conda:
        STUDY_ENV
    script:
        "../scripts/build_solver.py"
