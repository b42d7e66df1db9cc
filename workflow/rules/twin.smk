# The twin start (evidence, not in `all`; docs/evidence/twin.md): the benchmark ILC run in
# simulation on the machine as read from its burner run, and the ILC on the machine started where
# it ended. Target: evidence_twin (part of evidence_reading).


rule twin_ilc:
    """The benchmark ILC run of one pair on its machine's digital twin: the machine as the fit
    of its burner run reads it (twin), or as the parameter network reads it
    (twin_param_network), simulated noise-free (the twin start's source)."""
    input:
        **ILC_SOLVERS,
        fit=twin_fit,
        rollouts=IDENTIFICATION_ROLLOUTS,
    output:
        "{root}/{twin}/sys{system}/task{task}.json",
    log:
        "{root}/logs/{twin}_ilc/sys{system}_task{task}.log",
    benchmark:
        "{root}/benchmarks/{twin}_ilc/sys{system}_task{task}.tsv"
    wildcard_constraints:
        twin="twin|twin_param_network",
    priority: STAGE_PRIORITY["predictions"]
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
            "study.twin",
            "study.twin_job",
            "learning.identify",
            "base.runtime",
            "control.codegen",
            script="twin_ilc",
        ),
        pair=twin_pair_json,
        python=PYTHON,
        script=f"{SCRIPTS}/twin_ilc.py",
    shell:  # as benchmark_ilc
        "{params.python} {params.script:q} --pair {params.pair:q} --fit {input.fit:q}"
        " --control {input.control:q} --correction {input.correction:q}"
        " --rollout {input.rollouts:q} --output {output:q} --threads {threads} 2> {log:q}"


rule predict_twin_reading:
    """The twin start of the parameter network's reading: the last iteration of the ILC run on
    the twin of each machine as that network reads it, alpha included."""
    input:
        runs=lambda wildcards: [
            f"{wildcard_root(wildcards)}/twin_param_network/sys{s}/task{int(t):02d}.json"
            for s, t in twin_reading_pairs(wildcards)
        ],
    output:
        "{study}/predictions/twin_param_network.json",
    log:
        "{study}/logs/predict/twin_param_network.log",
    benchmark:
        "{study}/benchmarks/predict/twin_param_network.tsv"
    priority: STAGE_PRIORITY["predictions"]
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.twin", "study.runfile", "base.runtime"),
        pairs=twin_reading_pairs,
    script:
        "../scripts/predict_twin_reading.py"


rule twin_table:
    """What the twin start, its p and theta_ref without its alpha and the oracle with its alpha
    reach against the benchmark: trials to converge, the last J and nu, per scope."""
    input:
        unpack(twin_inputs),
    output:
        rows="results/evidence/reading/twin_rows.csv",
        csv=report(
            "results/evidence/reading/twin.csv",
            caption="../report/twin.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/twin.md",
    log:
        "results/logs/twin_table.log",
    benchmark:
        "results/benchmarks/twin_table.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.outcome", "study.table1", "study.runfile"),
        scopes=twin_studies,
        captions=TWIN_CAPTIONS,
        level=EVIDENCE["level"],
    script:
        "../scripts/outcome_table.py"


rule evidence_twin:
    """Sub-target: the twin start against the benchmark, the oracle and identified."""
    input:
        "results/evidence/reading/twin.md",
