# How hard the benchmark is (docs/evidence.md, "How hard the benchmark is"): the benchmark ILC
# on the config's machines at each difficulty setting (evidence/difficulty/settings), benchmark
# runs only. Target: evidence_benchmark_difficulty. The fleet calibrated to the paper's
# benchmark (evidence/calibration) is picked from some of these settings' runs (target
# evidence_calibration); Table I at that setting (evidence_calibrated) and along the difficulty
# (evidence_difficulty, evidence/difficulty/levels) runs the hot starts on those machines.


rule benchmark_difficulty:
    """The benchmark's iterations and first-iteration violation per difficulty setting and
    system."""
    input:
        datasets=[f"{level_root(name)}/benchmark/dataset.csv" for name in BENCHMARK_SETTINGS],
        fleets=[f"{level_root(name)}/fleet.yaml" for name in BENCHMARK_SETTINGS],
    output:
        csv=report(
            "results/evidence/benchmark_difficulty.csv",
            caption="../report/benchmark_difficulty.rst",
            category="Evidence",
        ),
        md="results/evidence/benchmark_difficulty.md",
    log:
        "results/logs/benchmark_difficulty.log",
    benchmark:
        "results/benchmarks/benchmark_difficulty.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.difficulty", "base.runtime"),
        settings=BENCHMARK_SETTINGS,
        budget=config["ilc"]["iterations"],
        example_system=EXAMPLE_SYSTEM,
        example_task=int(EXAMPLE_TASK),
    script:
        "../scripts/benchmark_difficulty.py"


rule evidence_benchmark_difficulty:
    """Sub-target: what makes the benchmark ILC need more iterations, setting by setting."""
    input:
        "results/evidence/benchmark_difficulty.md",


rule calibration:
    """The calibration's pick among its candidates (the example pair's benchmark iterations
    against the paper's), checked against the config's choice."""
    input:
        datasets=[f"{level_root(name)}/benchmark/dataset.csv" for name in CALIBRATION["candidates"]],
    output:
        csv=report(
            "results/evidence/calibration.csv",
            caption="../report/calibration.rst",
            category="Evidence",
        ),
        md="results/evidence/calibration.md",
    log:
        "results/logs/calibration.log",
    benchmark:
        "results/benchmarks/calibration.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.difficulty", "base.runtime"),
        candidates=list(CALIBRATION["candidates"]),
        target=CALIBRATION["target_iterations"],
        chosen=CALIBRATION["chosen"] or "",
        budget=config["ilc"]["iterations"],
        example_system=EXAMPLE_SYSTEM,
        example_task=int(EXAMPLE_TASK),
    script:
        "../scripts/calibration.py"


rule evidence_calibration:
    """Sub-target: the fleet calibrated to the paper's benchmark, from benchmark runs alone."""
    input:
        "results/evidence/calibration.md",


rule unmodelled_levels:
    """The levels of each kind of unmodelled dynamics, picked from the candidates' benchmark
    runs and checked against the config's choice."""
    input:
        datasets=[
            f"{level_root(name)}/benchmark/dataset.csv"
            for kind in UNMODELLED_LEVELS["candidates"].values()
            for name in kind
        ],
        fleets=[
            f"{level_root(name)}/fleet.yaml"
            for kind in UNMODELLED_LEVELS["candidates"].values()
            for name in kind
        ],
    output:
        csv=report(
            "results/evidence/unmodelled_levels.csv",
            caption="../report/unmodelled_levels.rst",
            category="Evidence",
        ),
        md="results/evidence/unmodelled_levels.md",
    log:
        "results/logs/unmodelled_levels.log",
    benchmark:
        "results/benchmarks/unmodelled_levels.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.difficulty", "base.runtime"),
        candidates=UNMODELLED_LEVELS["candidates"],
        chosen=UNMODELLED_LEVELS["chosen"] or [],
        budget=config["ilc"]["iterations"],
        example_system=EXAMPLE_SYSTEM,
        example_task=int(EXAMPLE_TASK),
    script:
        "../scripts/unmodelled_levels.py"


rule evidence_unmodelled_levels:
    """Sub-target: the levels of the machines the simulator cannot be, from benchmark runs
    alone."""
    input:
        "results/evidence/unmodelled_levels.md",


rule calibrated_summary:
    """Table I at the calibrated difficulty: the study's machines beside the paper's values,
    and over the generated fleets drawn from the calibrated spread."""
    input:
        unpack(calibrated_inputs),
    output:
        rows="results/evidence/calibrated_rows.csv",
        summary=report(
            "results/evidence/calibrated_summary.csv",
            caption="../report/calibrated_summary.rst",
            category="Evidence",
        ),
        md="results/evidence/calibrated.md",
    log:
        "results/logs/calibrated_summary.log",
    benchmark:
        "results/benchmarks/calibrated_summary.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.credit", "study.evidence", "base.runtime"),
        setting=CALIBRATED or "",
        seeds=CALIBRATION["fleet_seeds"],
        machines=FLEETS["machines"],
        level=EVIDENCE["level"],
    script:
        "../scripts/calibrated_summary.py"


rule evidence_calibrated:
    """Sub-target: Table I at the calibrated difficulty, on the study's machines and over
    fleets."""
    input:
        "results/evidence/calibrated.md",


rule difficulty_summary:
    """Table I along the difficulty: each method's saving and initial motion against the
    benchmark's mean iterations, level by level, over fleets and on the study's machines."""
    input:
        unpack(along_inputs),
    output:
        rows="results/evidence/difficulty_rows.csv",
        table=report(
            "results/evidence/difficulty_summary.csv",
            caption="../report/difficulty_summary.rst",
            category="Evidence",
        ),
        md="results/evidence/difficulty_summary.md",
    log:
        "results/logs/difficulty_summary.log",
    benchmark:
        "results/benchmarks/difficulty_summary.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.along", "study.evidence", "learning.simulator", "base.runtime"),
        levels=LEVELS,
        methods=LEVEL_METHODS,
        fidelity=FIDELITY,
        seeds=EVIDENCE["difficulty"]["fleet_seeds"],
        budget=config["ilc"]["iterations"],
        level=EVIDENCE["level"],
    script:
        "../scripts/difficulty_summary.py"


rule fig_difficulty:
    """Figure of Table I along the difficulty."""
    input:
        table="results/evidence/difficulty_summary.csv",
    output:
        png=report(
            "results/evidence/difficulty_savings.png",
            caption="../report/difficulty_savings.rst",
            category="Evidence",
        ),
        pdf="results/evidence/difficulty_savings.pdf",
    log:
        "results/logs/fig_difficulty.log",
    benchmark:
        "results/benchmarks/fig_difficulty.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.along", "study.figures", "base.runtime"),
        calibrated=CALIBRATED or "",
        level=EVIDENCE["level"],
    script:
        "../scripts/fig_difficulty.py"


rule evidence_difficulty:
    """Sub-target: Table I along the difficulty, as a table and a figure."""
    input:
        "results/evidence/difficulty_summary.md",
        expand("results/evidence/difficulty_savings.{ext}", ext=["png", "pdf"]),
