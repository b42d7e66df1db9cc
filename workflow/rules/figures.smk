rule fig3_input_parametrization:
    """Fig. 3: the input parametrization tau(p), on the example run's last p."""
    input:
        run=example_run,
    output:
        png=report(
            "results/figures/fig3_input_parametrization.png",
            caption="../report/fig3.rst",
            category="Figures",
        ),
        pdf="results/figures/fig3_input_parametrization.pdf",
    log:
        "results/logs/fig3_input_parametrization.log",
    benchmark:
        "results/benchmarks/fig3_input_parametrization.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "control.tasks", "study.runfile"),
        figure="fig3",
    script:
        "../scripts/figure.py"


rule fig5_tasks:
    """Fig. 5: the tasks' x_min, k_left and k_right."""
    input:
        run=example_run,
    output:
        png=report(
            "results/figures/fig5_tasks.png", caption="../report/fig5.rst", category="Figures"
        ),
        pdf="results/figures/fig5_tasks.pdf",
    log:
        "results/logs/fig5_tasks.log",
    benchmark:
        "results/benchmarks/fig5_tasks.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "control.tasks", "study.runfile"),
        figure="fig5",
        tasks=config["tasks"],
        N=config["N"],
    script:
        "../scripts/figure.py"


rule fig6_benchmark_ilc:
    """Fig. 6: torque, slider displacement and J over the benchmark ILC iterations."""
    input:
        run=example_run,
    output:
        png=report(
            "results/figures/fig6_benchmark_ilc.png",
            caption="../report/fig6.rst",
            category="Figures",
        ),
        pdf="results/figures/fig6_benchmark_ilc.pdf",
    log:
        "results/logs/fig6_benchmark_ilc.log",
    benchmark:
        "results/benchmarks/fig6_benchmark_ilc.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "control.tasks", "study.runfile"),
        figure="fig6",
    script:
        "../scripts/figure.py"


rule fig7_network:
    """Fig. 7: the network's architecture, read from the saved weights."""
    input:
        model=f"results/models/network_{FIDELITY}.pt",
    output:
        png=report(
            "results/figures/fig7_network.png", caption="../report/fig7.rst", category="Figures"
        ),
        pdf="results/figures/fig7_network.pdf",
    log:
        "results/logs/fig7_network.log",
    benchmark:
        "results/benchmarks/fig7_network.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "study.runfile"),
        figure="fig7",
    script:
        "../scripts/figure.py"


rule fig8_hotstart:
    """Fig. 8: benchmark and hot starts on the example task of the example system."""
    input:
        run=example_run,
        hotstart=expand(
            "results/hotstart/{method}/sys{system}/task{task}.json",
            method=["direct", "burner", "oracle"],
            system=EXAMPLE_SYSTEM,
            task=EXAMPLE_TASK,
        ),
    output:
        png=report(
            "results/figures/fig8_hotstart.png", caption="../report/fig8.rst", category="Figures"
        ),
        pdf="results/figures/fig8_hotstart.pdf",
    log:
        "results/logs/fig8_hotstart.log",
    benchmark:
        "results/benchmarks/fig8_hotstart.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "control.tasks", "study.runfile"),
        figure="fig8",
    script:
        "../scripts/figure.py"


rule network_loss:
    """The network's training and held-out loss per epoch."""
    input:
        curves=f"results/models/network_loss_{FIDELITY}.csv",
        metrics=f"results/models/network_{FIDELITY}.json",
    output:
        png=report(
            "results/figures/network_loss.png",
            caption="../report/network_loss.rst",
            category="Hot-start models",
        ),
        pdf="results/figures/network_loss.pdf",
    log:
        "results/logs/network_loss.log",
    benchmark:
        "results/benchmarks/network_loss.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "study.runfile"),
        figure="network_loss",
    script:
        "../scripts/figure.py"


rule fig_learning_curve:
    """The network's held-out loss against the size of the simulated set (not in `all`)."""
    input:
        table="results/models/learning_curve.csv",
    output:
        png="results/figures/learning_curve.png",
    log:
        "results/logs/fig_learning_curve.log",
    benchmark:
        "results/benchmarks/fig_learning_curve.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "study.runfile"),
        figure="learning_curve",
    script:
        "../scripts/figure.py"
