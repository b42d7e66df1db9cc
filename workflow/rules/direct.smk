rule fleet:
    """The study's machines, as the workflow built them: drawn from the fleet's distribution or
    the hand-written systems."""
    output:
        "{root}/fleet.yaml",
    log:
        "{root}/logs/fleet.log",
    benchmark:
        "{root}/benchmarks/fleet.tsv"
    priority: STAGE_PRIORITY["training data"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=200,
        runtime=2,
    params:
        code=library("base.runtime"),
        fleet=root_fleet_document,
    script:
        "../scripts/fleet.py"


rule split:
    """The training and validation pairs of a study (paper Sec. V-A), as the workflow computed them."""
    output:
        "{study}/split.json",
    log:
        "{study}/logs/split.log",
    benchmark:
        "{study}/benchmarks/split.tsv"
    priority: STAGE_PRIORITY["training data"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=200,
        runtime=2,
    params:
        code=library("base.runtime"),
        split=study_params,
    script:
        "../scripts/split.py"


rule train_forest:
    """The direct approach (Sec. IV-B): forest 1 (task, s -> p) and forest 2 (p -> theta_ref)."""
    input:
        unpack(root_dataset),
    output:
        model="{study}/models/forest.joblib",
        info="{study}/models/forest.json",
    log:
        "{study}/logs/train_forest.log",
    benchmark:
        "{study}/benchmarks/train_forest.tsv"
    priority: STAGE_PRIORITY["models"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library("learning.forest", "learning.training", "study.dataset"),
        split=study_params,
        tasks=config["tasks"],
        forest=config["forest"],
    script:
        "../scripts/train_forest.py"
