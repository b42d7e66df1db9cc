rule split:
    """The training and validation pairs (paper Sec. V-A), as the workflow computed them."""
    output:
        "results/split.json",
    log:
        "results/logs/split.log",
    benchmark:
        "results/benchmarks/split.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=200,
    params:
        split=SPLIT,
    script:
        "../scripts/split.py"


rule train_forest:
    """The direct approach (Sec. IV-B): forest 1 (task, s -> p) and forest 2 (p -> theta_ref)."""
    input:
        dataset="results/benchmark/dataset.csv",
        theta_ref="results/benchmark/theta_ref.npz",
        code=library("forest", "training", "dataset"),
    output:
        model="results/models/forest.joblib",
        info="results/models/forest.json",
    log:
        "results/logs/train_forest.log",
    benchmark:
        "results/benchmarks/train_forest.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
    params:
        split=SPLIT,
        tasks=config["tasks"],
        forest=config["forest"],
    script:
        "../scripts/train_forest.py"
