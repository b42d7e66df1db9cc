# Who earns the saved iterations? (evidence, not in `all`): baselines that know what the
# consistent simulator knows, priors that can be wrong, fleets never seen, the consistency of a
# start measured directly, and how much the verdict depends on the convergence rule.
# Targets: evidence_credit, evidence_priors, evidence_fleets, evidence_rules.


rule consistency:
    """The first iteration's PID share of every run, and its rank correlation with iterations."""
    input:
        unpack(consistency_inputs),
    output:
        rows="results/evidence/consistency.csv",
        summary=report(
            "results/evidence/consistency_summary.csv",
            caption="../report/consistency.rst",
            category="Evidence",
        ),
        md="results/evidence/consistency_summary.md",
    log:
        "results/logs/consistency.log",
    benchmark:
        "results/benchmarks/consistency.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library("study.credit", "study.diagnostics", "study.runfile", "study.table1"),
        split=SPLIT,
        methods=SPLIT_METHODS,
        bootstrap=EVIDENCE["bootstrap"],
    script:
        "../scripts/consistency.py"


rule transient:
    """How every run of the default split approaches convergence, per method."""
    input:
        unpack(transient_inputs),
    output:
        rows="results/evidence/transient.csv",
        summary=report(
            "results/evidence/transient_summary.csv",
            caption="../report/transient.rst",
            category="Evidence",
        ),
        md="results/evidence/transient_summary.md",
    log:
        "results/logs/transient.log",
    benchmark:
        "results/benchmarks/transient.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        code=library("study.credit", "study.table1", "study.runfile"),
        split=SPLIT,
        methods=SPLIT_METHODS,
        nu_tolerance=config["ilc"]["nu_tolerance"],
    script:
        "../scripts/transient.py"


rule rule_sensitivity:
    """Table I of every split recomputed from its stored runs on a grid of rule tolerances."""
    input:
        unpack(rule_grid_inputs),
    output:
        rows="results/evidence/rule_sensitivity_rows.csv",
        summary=report(
            "results/evidence/rule_sensitivity.csv",
            caption="../report/rule_sensitivity.rst",
            category="Evidence",
        ),
        md="results/evidence/rule_sensitivity.md",
    log:
        "results/logs/rule_sensitivity.log",
    benchmark:
        "results/benchmarks/rule_sensitivity.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    params:
        code=library("study.credit", "study.evidence", "study.table1", "base.runtime"),
        studies=RULE_STUDIES,
        methods=SPLIT_METHODS,
        grid=EVIDENCE["rule_grid"],
        level=EVIDENCE["level"],
    script:
        "../scripts/rule_sensitivity.py"


rule burner_use:
    """Does each network use its burner run? One row per burner-run network."""
    input:
        unpack(burner_use_inputs),
    output:
        csv=report(
            "results/evidence/burner_use.csv",
            caption="../report/burner_use.rst",
            category="Evidence",
        ),
        md="results/evidence/burner_use.md",
    log:
        "results/logs/burner_use.log",
    benchmark:
        "results/benchmarks/burner_use.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.credit", "study.diagnostics", "study.runfile"),
        split=SPLIT,
        methods=BURNER_METHODS,
        fidelities=[method_fidelity(m, FIDELITY) for m in BURNER_METHODS],
    script:
        "../scripts/burner_use.py"


rule credit_splits:
    """The consistent network minus the starts that share its knowledge, over the splits."""
    input:
        rows="results/evidence/table1_splits.csv",
    output:
        csv=report(
            "results/evidence/credit.csv",
            caption="../report/credit.rst",
            category="Evidence",
        ),
        md="results/evidence/credit.md",
    log:
        "results/logs/credit_splits.log",
    benchmark:
        "results/benchmarks/credit_splits.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.credit", "base.runtime"),
        unit="split",
        unit_column="split_seed",
        pairs=CREDIT_PAIRS,
        scopes=CREDIT_SCOPES,
        share=["drive_model", "burner/consistent"],
        level=EVIDENCE["level"],
        covers="Over splits only the training tasks vary: the network seeds, the simulator seed "
        "and the fleet are the same in every split, and the untrained system's validation pairs "
        "are the same pairs every time.",
    script:
        "../scripts/credit_summary.py"


rule prior_shift:
    """The consistent network and the drive_model start at every drive prior (default split)."""
    input:
        unpack(prior_shift_inputs),
    output:
        csv=report(
            "results/evidence/prior_shift.csv",
            caption="../report/prior_shift.rst",
            category="Evidence",
        ),
        md="results/evidence/prior_shift.md",
    log:
        "results/logs/prior_shift.log",
    benchmark:
        "results/benchmarks/prior_shift.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    params:
        code=library("study.credit", "study.table1", "base.runtime"),
        split=SPLIT,
        settings=PRIOR_SETTINGS,
        untrained=UNTRAINED_SYSTEMS,
        level=EVIDENCE["level"],
    script:
        "../scripts/prior_shift.py"


rule fig_prior_shift:
    """Figure of the prior-shift sweep."""
    input:
        table="results/evidence/prior_shift.csv",
    output:
        png=report(
            "results/evidence/prior_shift.png",
            caption="../report/prior_shift_figure.rst",
            category="Evidence",
        ),
        pdf="results/evidence/prior_shift.pdf",
    log:
        "results/logs/fig_prior_shift.log",
    benchmark:
        "results/benchmarks/fig_prior_shift.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "study.runfile", "study.table1"),
        figure="prior_shift",
        level=EVIDENCE["level"],
    script:
        "../scripts/figure.py"


rule fleets_summary:
    """Table I over the generated fleets: every fleet's rows, mean and interval over fleets."""
    input:
        tables=[f"{fleet_root(s)}/table1_evidence.csv" for s in FLEET_SEEDS],
    output:
        rows="results/evidence/fleets_rows.csv",
        summary=report(
            "results/evidence/fleets_summary.csv",
            caption="../report/fleets_summary.rst",
            category="Evidence",
        ),
        md="results/evidence/fleets_summary.md",
    log:
        "results/logs/fleets_summary.log",
    benchmark:
        "results/benchmarks/fleets_summary.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.credit", "study.evidence", "base.runtime"),
        seeds=FLEET_SEEDS,
        machines=FLEETS["machines"],
        level=EVIDENCE["level"],
    script:
        "../scripts/fleets_summary.py"


rule credit_fleets:
    """The consistent network minus the starts that share its knowledge, over the fleets."""
    input:
        rows="results/evidence/fleets_rows.csv",
    output:
        csv="results/evidence/fleets_credit.csv",
        md="results/evidence/fleets_credit.md",
    log:
        "results/logs/credit_fleets.log",
    benchmark:
        "results/benchmarks/credit_fleets.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.credit", "base.runtime"),
        unit="fleet",
        unit_column="fleet_seed",
        pairs=CREDIT_PAIRS,
        scopes=CREDIT_SCOPES,
        share=["drive_model", "burner/consistent"],
        level=EVIDENCE["level"],
        covers="Over fleets the machines, the split, the network seed and the simulator seed "
        "vary together; the simulator's priors are the config's in every fleet.",
    script:
        "../scripts/credit_summary.py"


rule fig_fleets:
    """Figure of Table I over the fleets."""
    input:
        rows="results/evidence/fleets_rows.csv",
        summary="results/evidence/fleets_summary.csv",
    output:
        png=report(
            "results/evidence/fleets_intervals.png",
            caption="../report/fleets_intervals.rst",
            category="Evidence",
        ),
        pdf="results/evidence/fleets_intervals.pdf",
    log:
        "results/logs/fig_fleets.log",
    benchmark:
        "results/benchmarks/fig_fleets.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.figures", "study.runfile", "study.table1"),
        figure="fleets",
        level=EVIDENCE["level"],
    script:
        "../scripts/figure.py"


rule evidence_credit:
    """Sub-target: the baselines beside the consistent network, over splits; consistency; the
    networks' use of their burner runs."""
    input:
        "results/evidence/credit.md",
        "results/evidence/consistency_summary.md",
        "results/evidence/transient_summary.md",
        "results/evidence/burner_use.md",


rule evidence_priors:
    """Sub-target: the prior-shift sweep."""
    input:
        "results/evidence/prior_shift.md",
        expand("results/evidence/prior_shift.{ext}", ext=["png", "pdf"]),


rule evidence_fleets:
    """Sub-target: Table I over the generated fleets and the paired differences over them."""
    input:
        "results/evidence/fleets_summary.md",
        "results/evidence/fleets_credit.md",
        expand("results/evidence/fleets_intervals.{ext}", ext=["png", "pdf"]),


rule evidence_rules:
    """Sub-target: Table I over the splits on a grid of the rule's tolerances."""
    input:
        "results/evidence/rule_sensitivity.md",
