# Smoke study: the paper's shape (3 machines, the full ILC budget) on 4 tasks that include the
# example task, and every axis of the evidence at its smallest. Used by the tests and CI; the
# study runs end to end in well under 3 minutes, the study and the whole evidence in one call
# (tests/test_evidence_smoke.py) in about 10:
#   snakemake --cores 2 --configfile config/smoke.yaml
#   snakemake --cores 2 all evidence --configfile config/smoke.yaml
# Snakemake merges this file over config/config.yaml (nested keys are merged, lists replaced), so
# everything not set here is the paper study's config.
tasks:
  - {x_min: 0.070, k_left: 40, k_right: 40}   # 01
  - {x_min: 0.0745, k_left: 48, k_right: 48}  # 02 (the example task)
  - {x_min: 0.080, k_left: 44, k_right: 52}   # 03
  - {x_min: 0.080, k_left: 52, k_right: 44}   # 04

# The hot-start half at toy size: 2 + 2 training pairs, a tiny forest, network and simulated set.
split:
  tasks_per_system: 2
forest:
  n_estimators: 10
  restarts: 2
simulator:
  samples: 40
  shards: 2
network:
  epochs: 30
  batch_size: 16
evidence:
  split_seeds: [2022, 1]
  precision_lams: [0.0, 0.5]
  fraction_tasks: [1, 2, 3]
  fraction_splits: 2
  fidelity_machines: 2
  fleets: {seeds: [101, 102]}
  calibration: {candidates: [base, all_x1.3], fleet_seeds: [101, 102]}
  difficulty: {levels: [base, all_x1.3], fleet_seeds: [101],
               benchmark: [base, all_x1.3, rig_variation]}
  unmodelled: {candidates: {stribeck: [stribeck_0.5, stribeck_2], shaft: [shaft_400hz, shaft_100hz],
                            cogging: [cogging_0.02, cogging_0.1],
                            delay_fraction: [delay_frac0.25, delay_frac0.75]},
               chosen: [stribeck_0.5, stribeck_2, shaft_400hz, shaft_100hz, cogging_0.02,
                        cogging_0.1, delay_frac0.25, delay_frac0.75],
               methods: [identified, twin], fleet_seeds: []}
  reading: {virtual_machines: 3, virtual_tasks: [1, 2], variants: {samples: [80], ensemble: 2},
            chosen: [], twin_settings: [all_x1.3], repeats: {k: [2], settings: [rig_variation]},
            conditions: {settings: [all_x1.3, stribeck_2],
                         methods: [burner_consistent, burner_sim_only, identified, twin, true_model],
                         references: [identified, true_model]}}
