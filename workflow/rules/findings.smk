# The finding in one table (rule findings): the README's first table and the report's opening
# page, with the gap figure and the difficulty figure. Target: evidence_findings, part of
# evidence.


rule findings:
    """The finding in one table: each start's iterations saved over the splits, over the fleets
    and along the machines the simulator cannot be, what it knows and the paper's value; and the
    report's opening page of it, with the gap and difficulty figures and their captions."""
    input:
        unpack(findings_inputs),
    output:
        csv=report(
            "results/evidence/findings.csv",
            caption="../report/findings.rst",
            category="Evidence",
        ),
        md="results/evidence/findings.md",
        html=report(
            "results/evidence/findings.html",
            caption="../report/findings.rst",
            category="Evidence",
        ),
        rst="results/evidence/findings.rst",
    log:
        "results/logs/findings.log",
    benchmark:
        "results/benchmarks/findings.tsv"
    conda:
        STUDY_ENV
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        code=library("study.findings", "study.evidence", "study.table1", "base.runtime"),
        methods=FINDINGS_METHODS,
        levels=list(UNMODELLED_LEVELS["chosen"] or []),
        fidelity=FIDELITY,
        level=EVIDENCE["level"],
        covers=FINDINGS_COVERS,
    script:
        "../scripts/findings.py"


rule evidence_findings:
    """Sub-target: the findings table and the report's opening page of it."""
    input:
        rules.findings.output,
