# Where the simulator is wrong or the machines vary (evidence, not in `all`;
# docs/evidence/conditions.md): the starts on the machines the simulator cannot be and the fit's
# misfit, repeated burner runs, and the finding in one table. Targets: evidence_unmodelled,
# evidence_repeats, evidence_conditions (parts of evidence_reading).


rule unmodelled_table:
    """What the starts that read the machine reach against the benchmark on the machines the
    simulator cannot be: trials to converge, the last J and nu, per level and scope."""
    input:
        unpack(unmodelled_inputs),
        choice=VARIANT_CHOICE if set(UNMODELLED_METHODS) & set(VARIANT_CANDIDATES) else [],
    output:
        rows="results/evidence/unmodelled_rows.csv",
        csv=report(
            "results/evidence/unmodelled.csv",
            caption="../report/unmodelled.rst",
            category="Evidence",
        ),
        md="results/evidence/unmodelled.md",
    log:
        "results/logs/unmodelled_table.log",
    benchmark:
        "results/benchmarks/unmodelled_table.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.outcome", "study.table1", "study.runfile"),
        scopes=unmodelled_studies,
        captions={scope: caption for scope, (caption, _) in UNMODELLED_SCOPES.items()},
        level=EVIDENCE["level"],
    script:
        "../scripts/outcome_table.py"


rule unmodelled_misfit:
    """The fit's misfit as a warning on the machines the simulator cannot be: each machine's
    misfit beside what its identified start saves and loses."""
    input:
        rows="results/evidence/unmodelled_rows.csv",
        fits=[f"{root}/identified/sys{s}.json" for _, _, root, s in UNMODELLED_MACHINES],
    output:
        csv="results/evidence/unmodelled_misfit.csv",
        md="results/evidence/unmodelled_misfit.md",
    log:
        "results/logs/unmodelled_misfit.log",
    benchmark:
        "results/benchmarks/unmodelled_misfit.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.misfit", "control.identification"),
        machines=[[scope, j, s] for scope, j, _, s in UNMODELLED_MACHINES],
        cpr=config["simulator"]["plant_extras"]["cpr"],
        l1=config["model"]["l1"],
    script:
        "../scripts/unmodelled_misfit.py"


rule repeats_table:
    """What averaging k burner runs and weighting the fit by their spread gives the identified
    start where the machines vary from trial to trial: trials to converge, the last J and nu."""
    input:
        unpack(repeat_inputs),
        fits=repeat_fits,
    output:
        rows="results/evidence/reading/repeats_rows.csv",
        csv=report(
            "results/evidence/reading/repeats.csv",
            caption="../report/repeats.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/repeats.md",
        fits="results/evidence/reading/repeats_fits.csv",
    log:
        "results/logs/repeats_table.log",
    benchmark:
        "results/benchmarks/repeats_table.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library(
            "study.outcome", "study.table1", "study.runfile", "study.repeats", "learning.identify"
        ),
        scopes=repeat_studies,
        captions={scope: caption for scope, (caption, _) in REPEAT_SCOPES.items()},
        level=EVIDENCE["level"],
        fits=[[scope, root, fit, m] for scope, root, fit, m in REPEAT_FITS],
        rounding_std=rounding_std(identification_settings()),
    script:
        "../scripts/repeats_table.py"


rule conditions_table:
    """The finding in one table: each start's iterations saved under each condition, on the
    study's machines and over fleets, with its paired differences to the references."""
    input:
        unpack(condition_inputs),
    output:
        rows="results/evidence/reading/conditions_rows.csv",
        csv=report(
            "results/evidence/reading/conditions.csv",
            caption="../report/conditions.rst",
            category="Evidence",
        ),
        md="results/evidence/reading/conditions.md",
    log:
        "results/logs/conditions_table.log",
    benchmark:
        "results/benchmarks/conditions_table.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.conditions", "study.outcome", "study.table1", "study.runfile"),
        scopes=condition_studies,
        conditions=CONDITION_NAMES,
        references=list(CONDITIONS["references"]),
        labels=CONDITION_LABELS,
        level=EVIDENCE["level"],
    script:
        "../scripts/conditions_table.py"


rule fig_conditions:
    """The finding in one figure: each start's saving under each condition."""
    input:
        csv="results/evidence/reading/conditions.csv",
    output:
        png=report(
            "results/evidence/reading/conditions.png",
            caption="../report/conditions_figure.rst",
            category="Evidence",
        ),
        pdf="results/evidence/reading/conditions.pdf",
    log:
        "results/logs/fig_conditions.log",
    benchmark:
        "results/benchmarks/fig_conditions.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.conditions", "study.figures"),
        conditions=CONDITION_NAMES,
        labels=CONDITION_LABELS,
    script:
        "../scripts/fig_conditions.py"


rule evidence_conditions:
    """Sub-target: the finding in one table and its figure."""
    input:
        "results/evidence/reading/conditions.md",
        "results/evidence/reading/conditions.png",


rule evidence_repeats:
    """Sub-target: repeated burner runs, averaged and the fit weighted by their spread."""
    input:
        "results/evidence/reading/repeats.md",


rule evidence_unmodelled:
    """Sub-target: the starts that read the machine on the machines the simulator cannot be."""
    input:
        "results/evidence/unmodelled.md",
        "results/evidence/unmodelled_misfit.md",
