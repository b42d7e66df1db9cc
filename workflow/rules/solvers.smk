rule build_solver:
    """Compile the NLP of one ILC step (control or correction) to a shared library."""
    input:
        code=library("model", "ocp"),
    output:
        "results/solvers/{step}_rk{substeps}.so",
    log:
        "results/logs/build_solver/{step}_rk{substeps}.log",
    benchmark:
        "results/benchmarks/build_solver/{step}_rk{substeps}.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1500,
    params:
        N=config["N"],
        dt=config["dt"],
    script:
        "../scripts/build_solver.py"
