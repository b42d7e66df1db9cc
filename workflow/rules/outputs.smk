# What `all` and the evidence produce, and the rules that run in the submitting process.

FIDELITY_ROLLOUTS = sorted(
    {
        rollout(s)
        for f in ("approximate", "plant")
        for s in rollout_structures({**config, "simulator": {**config["simulator"], "fidelity": f}})
    }
)


EVIDENCE_FIGURE_INPUTS = {  # what each evidence figure is drawn from
    "table1_intervals": {
        "rows": "results/evidence/table1_splits.csv",
        "summary": "results/evidence/table1_summary.csv",
    },
    "precision_curve": {"table": "results/evidence/precision_curve.csv"},
    "training_fraction": {"table": "results/evidence/training_fraction.csv"},
}
EVIDENCE_FIGURES = list(EVIDENCE_FIGURE_INPUTS)


FIGURES = [
    "fig3_input_parametrization",
    "fig5_tasks",
    "fig6_benchmark_ilc",
    "fig7_network",
    "fig8_hotstart",
    "network_loss",
]


READING_OUTPUTS = [  # the reading evidence (reading.smk), also part of `evidence`
    "results/evidence/reading/identification.md",
    "results/evidence/reading/gap_splits.md",
    "results/evidence/reading/gap_fleets.md",
    "results/evidence/reading/virtual_validation.md",
    "results/evidence/reading/variant_choice.md",
    "results/evidence/reading/fleet_data.md",
    "results/evidence/reading/wrong_priors.md",
    "results/evidence/reading/consistent_fraction.md",
    "results/evidence/reading/gap.png",
    "results/evidence/reading/twin.md",
    *(["results/evidence/reading/repeats.md"] if EVIDENCE["reading"].get("repeats") else []),
    *(
        [
            "results/evidence/reading/conditions.md",
            "results/evidence/reading/conditions.png",
        ]
        if (EVIDENCE["reading"].get("conditions") or {}).get("methods")
        else []
    ),
]

FINDINGS_OUTPUTS = [  # the findings table (findings.smk), part of `evidence` with the conditions
    f"results/evidence/findings.{ext}"
    for ext in ("csv", "md", "html", "rst")
    if (EVIDENCE["reading"].get("conditions") or {}).get("methods")
]


def final_outputs():
    """Everything the study produces: Table I, the diagnostics and every figure."""
    return [
        "results/benchmark/dataset.csv",
        "results/benchmark/theta_ref.npz",
        "results/fleet.yaml",
        "results/split.json",
        "results/table1.csv",
        "results/table1.md",
        "results/table1.rst",
        "results/table1.html",
        "results/predictions.csv",
        *expand("results/figures/{name}.{ext}", name=FIGURES, ext=["png", "pdf"]),
    ]


# On a cluster these run in the submitting Snakemake process: each is seconds of work that a
# cluster job (two Snakemake starts, a queue) would cost more than.
localrules:
    all,
    fleet,
    split,
    benchmark_dataset,
    table1,
    diagnostics,
    study_table,
    table1_splits,
    precision_curve,
    training_fraction,
    fig3_input_parametrization,
    fig5_tasks,
    fig6_benchmark_ilc,
    fig7_network,
    fig8_hotstart,
    network_loss,
    fig_learning_curve,
    fig_table1_intervals,
    fig_precision_curve,
    fig_training_fraction,
    evidence_precision,
    evidence_splits,
    evidence_fidelity,
    evidence_fraction,
    evidence_diagnosis,
    hybrid_table,
    evidence,
    consistency,
    rule_sensitivity,
    burner_use,
    credit_splits,
    prior_shift,
    fig_prior_shift,
    fleets_summary,
    credit_fleets,
    fig_fleets,
    evidence_credit,
    evidence_priors,
    evidence_fleets,
    benchmark_difficulty,
    evidence_benchmark_difficulty,
    calibration,
    evidence_calibration,
    unmodelled_levels,
    evidence_unmodelled_levels,
    unmodelled_table,
    evidence_unmodelled,
    calibrated_summary,
    evidence_calibrated,
    difficulty_summary,
    fig_difficulty,
    evidence_difficulty,
    evidence_rules,
    findings,
    evidence_findings,
