rule build_solver:
    """Compile the NLP of one ILC step (control or correction) to a shared library."""
    output:
        "results/solvers/{step}_rk{substeps}.so",
    log:
        "results/logs/build_solver/{step}_rk{substeps}.log",
    benchmark:
        "results/benchmarks/build_solver/{step}_rk{substeps}.tsv"
    priority: compile_priority
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1500,
        runtime=10,
    params:
        code=library("control.model", "control.ocp", "control.drive_ocp", "control.codegen"),
        N=config["N"],
        dt=config["dt"],
        tps=config["simulation"]["ticks_per_sample"],
        flags=solver_flags,
    script:
        "../scripts/build_solver.py"


rule build_rollout:
    """Compile the closed-loop rollout of one plant structure (machine and PID) to a library."""
    output:
        "results/solvers/rollout_{structure}.so",
    log:
        "results/logs/build_rollout/{structure}.log",
    benchmark:
        "results/benchmarks/build_rollout/{structure}.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("control.plant", "control.model", "control.codegen"),
        N=config["N"],
        dt=config["dt"],
        ticks_per_sample=config["simulation"]["ticks_per_sample"],
    script:
        "../scripts/build_rollout.py"


rule build_sensitivity:
    """Compile the exact forward sensitivities of the fit's run of one plant structure to the
    parameters the fit may read (``identified``)."""
    output:
        "results/solvers/sensitivity_{structure}.so",
    log:
        "results/logs/build_sensitivity/{structure}.log",
    benchmark:
        "results/benchmarks/build_sensitivity/{structure}.tsv"
    priority: 10
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library("control.sensitivity", "learning.identify", "control.codegen"),
        N=config["N"],
        dt=config["dt"],
        ticks_per_sample=config["simulation"]["ticks_per_sample"],
    script:
        "../scripts/build_sensitivity.py"
