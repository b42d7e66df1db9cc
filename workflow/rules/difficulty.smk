# How hard the benchmark is (docs/evidence.md, "How hard the benchmark is"): the benchmark ILC
# on the config's machines at each difficulty setting (evidence/difficulty/settings), benchmark
# runs only. Target: evidence_benchmark_difficulty.


rule benchmark_difficulty:
    """The benchmark's iterations and first-iteration violation per difficulty setting and
    system."""
    input:
        datasets=[f"{difficulty_root(name)}/benchmark/dataset.csv" for name in DIFFICULTY],
        fleets=[f"{difficulty_root(name)}/fleet.yaml" for name in DIFFICULTY],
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
        settings=list(DIFFICULTY),
        budget=config["ilc"]["iterations"],
        example_system=EXAMPLE_SYSTEM,
        example_task=int(EXAMPLE_TASK),
    script:
        "../scripts/benchmark_difficulty.py"


rule evidence_benchmark_difficulty:
    """Sub-target: what makes the benchmark ILC need more iterations, setting by setting."""
    input:
        "results/evidence/benchmark_difficulty.md",
