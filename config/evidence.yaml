# The evidence around the paper's study (`snakemake --cores 2 evidence`, not in `all`; its
# pages: docs/evidence.md). Read by the Snakefile after config/config.yaml and validated against
# workflow/schemas/evidence.schema.yaml with it before any job runs; `--configfile` overrides
# either file's keys. Every setting here was fixed before any of its hot-start results existed;
# what they measured, and the reasons for choices made after results, are in the docs pages.
# One part serves the study itself: `identified` and `twin` (hotstart/methods) fit the burner
# run with evidence/reading/identification.
evidence:
  split_seeds: [2022, 1, 2, 3, 4, 5, 6, 7, 8, 9]  # Table I over 10 splits (split/seed first)
  fidelities: [approximate, plant, consistent]    # simulator variants of the burner-run method
  precision_lams: [0.0, 0.1, 0.2, 0.35, 0.5, 0.75]  # (1 - lam) converged + lam benchmark
  fraction_tasks: [4, 7, 14, 22]   # training tasks per training system: 10, 20, 40, 60% of 72
  fraction_splits: 5               # splits per fraction: the first 5 split seeds
  fidelity_machines: 20            # virtual machines of the label check
  level: 0.95                      # Student-t intervals of the mean over splits
  # Who earns the saved iterations (evidence_credit): starts that know what the consistent
  # simulator knows without learning (drive_model), the machine itself (true_model, a
  # reference), the converged alpha of the copy donor (transfer) and the consistent network
  # trained on the simulated set alone (burner_sim_only), each beside the learned methods.
  credit_methods: [transfer, drive_model, true_model, burner_sim_only]
  # Priors that can be wrong (evidence_priors, default split): each entry changes
  # simulator/consistent; each gets its own simulated set, consistent network, burner runs and
  # drive_model start.
  priors:
    lag2: {T_lag: [2.0e-3, 0.5e-3]}
    lag5: {T_lag: [5.0e-3, 0.5e-3]}
    delay1: {delay_ticks: 1}
    delay3: {delay_ticks: 3}
    friction_half: {friction_mean: {tau_c: 0.125, f_c: 2.5}, friction_std: {tau_c: 0.05, f_c: 1.0}}
    friction_double: {friction_mean: {tau_c: 0.5, f_c: 10.0}, friction_std: {tau_c: 0.2, f_c: 4.0}}
  # Fleets never seen (evidence_fleets): generated fleets of `machines` machines drawn from
  # fleet/distribution, one per seed; each runs the paper's protocol (`train_systems` train,
  # split/tasks_per_system tasks each, the other machines held out) with its seed as fleet/seed, split/seed, network/seed and
  # simulator/seed; the simulator's priors stay this config's.
  fleets: {machines: 3, train_systems: [2, 3], seeds: [101, 102, 103, 104, 105]}
  # How much the verdict depends on the convergence rule (evidence_rules): Table I recomputed
  # from the stored runs of every split on this grid of tolerances (ilc/nu_tolerance,
  # ilc/cost_tolerance).
  rule_grid: {nu_tolerance: [0.01, 0.015, 0.02, 0.03], cost_tolerance: [0.02, 0.05, 0.10]}
  # Bootstrap intervals of the rank correlations (evidence_credit's consistency table).
  bootstrap: {samples: 2000, seed: 2022, level: 0.95}
  # What slows the ILC down (evidence_benchmark_difficulty; docs/evidence.md): the benchmark
  # alone, on this config's machines, at each setting of fleet/mismatch and fleet/variation
  # below (a key not set is neutral: a scale of 1, no extra delay, no variation; not this
  # config's own value). One property at a time, then together. Benchmark runs only: no hot
  # start runs on these machines.
  difficulty:
    settings:
      base: {}
      mechanics_x2: {mismatch: {mechanics: 2.0}}
      mechanics_x3: {mismatch: {mechanics: 3.0}}
      k_t_x3: {mismatch: {k_t: 3.0}}
      friction_x2: {mismatch: {friction: 2.0}}
      friction_x3: {mismatch: {friction: 3.0}}
      play_x2: {mismatch: {play: 2.0}}
      play_x3: {mismatch: {play: 3.0}}
      lag_x0.5: {mismatch: {T_lag: 0.5}}
      lag_x1.1: {mismatch: {T_lag: 1.1}}
      lag_x1.2: {mismatch: {T_lag: 1.2}}
      lag_x1.3: {mismatch: {T_lag: 1.3}}
      lag_x1.5: {mismatch: {T_lag: 1.5}}
      lag_x2: {mismatch: {T_lag: 2.0}}
      lag_x3: {mismatch: {T_lag: 3.0}}
      delay_plus1: {mismatch: {extra_delay_ticks: 1}}
      delay_plus2: {mismatch: {extra_delay_ticks: 2}}
      all_x1.05: {mismatch: {mechanics: 1.05, k_t: 1.05, friction: 1.05, play: 1.05, T_lag: 1.05}}
      all_x1.1: {mismatch: {mechanics: 1.1, k_t: 1.1, friction: 1.1, play: 1.1, T_lag: 1.1}}
      all_x1.15: {mismatch: {mechanics: 1.15, k_t: 1.15, friction: 1.15, play: 1.15, T_lag: 1.15}}
      all_x1.2: {mismatch: {mechanics: 1.2, k_t: 1.2, friction: 1.2, play: 1.2, T_lag: 1.2}}
      all_x1.25: {mismatch: {mechanics: 1.25, k_t: 1.25, friction: 1.25, play: 1.25, T_lag: 1.25}}
      all_x1.3: {mismatch: {mechanics: 1.3, k_t: 1.3, friction: 1.3, play: 1.3, T_lag: 1.3}}
      all_x1.35: {mismatch: {mechanics: 1.35, k_t: 1.35, friction: 1.35, play: 1.35, T_lag: 1.35}}
      all_x1.4: {mismatch: {mechanics: 1.4, k_t: 1.4, friction: 1.4, play: 1.4, T_lag: 1.4}}
      all_x1.45: {mismatch: {mechanics: 1.45, k_t: 1.45, friction: 1.45, play: 1.45, T_lag: 1.45}}
      all_x1.5: {mismatch: {mechanics: 1.5, k_t: 1.5, friction: 1.5, play: 1.5, T_lag: 1.5}}
      all_x2: {mismatch: {mechanics: 2.0, k_t: 2.0, friction: 2.0, play: 2.0, T_lag: 2.0}}
      encoder_2e-4: {variation: {encoder_std: 2.0e-4}}
      encoder_1e-3: {variation: {encoder_std: 1.0e-3}}
      current_0.1: {variation: {current_std: 0.1}}
      current_0.3: {variation: {current_std: 0.3}}
      load_0.1: {variation: {load_std: 0.1}}
      load_0.3: {variation: {load_std: 0.3}}
      friction_var_0.1: {variation: {friction_std: 0.1}}
      friction_var_0.3: {variation: {friction_std: 0.3}}
      rig_variation: {variation: {encoder_std: 2.0e-4, current_std: 0.1, load_std: 0.1,
                                  friction_std: 0.1}}
      # For Table I along the difficulty (levels below): half the mismatch, and the calibrated
      # mismatch with a quarter and a half of rig_variation.
      all_x0.5: {mismatch: {mechanics: 0.5, k_t: 0.5, friction: 0.5, play: 0.5, T_lag: 0.5}}
      all_x1.3_rig0.25: {mismatch: {mechanics: 1.3, k_t: 1.3, friction: 1.3, play: 1.3,
                                    T_lag: 1.3},
                         variation: {encoder_std: 5.0e-5, current_std: 0.025, load_std: 0.025,
                                     friction_std: 0.025}}
      all_x1.3_rig0.5: {mismatch: {mechanics: 1.3, k_t: 1.3, friction: 1.3, play: 1.3,
                                   T_lag: 1.3},
                        variation: {encoder_std: 1.0e-4, current_std: 0.05, load_std: 0.05,
                                    friction_std: 0.05}}
      # Machines the simulator cannot be (fleet/unmodelled; docs/method.md): three strengths of
      # each kind on the study's machines, written before any run on them; evidence/unmodelled
      # picks two levels of each from their benchmark runs alone.
      stribeck_0.5: {unmodelled: {stribeck: 0.5}}
      stribeck_1: {unmodelled: {stribeck: 1.0}}
      stribeck_2: {unmodelled: {stribeck: 2.0}}
      shaft_400hz: {unmodelled: {shaft_hz: 400.0}}
      shaft_200hz: {unmodelled: {shaft_hz: 200.0}}
      shaft_100hz: {unmodelled: {shaft_hz: 100.0}}
      cogging_0.02: {unmodelled: {cogging: 0.02}}
      cogging_0.05: {unmodelled: {cogging: 0.05}}
      cogging_0.1: {unmodelled: {cogging: 0.1}}
      delay_frac0.25: {unmodelled: {delay_fraction: 0.25}}
      delay_frac0.5: {unmodelled: {delay_fraction: 0.5}}
      delay_frac0.75: {unmodelled: {delay_fraction: 0.75}}
    # Table I along the difficulty (evidence_difficulty): the study's machines and generated
    # fleets of these seeds at each level (a setting above), chosen from benchmark runs alone
    # (results/evidence/benchmark_difficulty.md) before any hot start on them: half the
    # mismatch, the study's machines, 1.15, the calibrated 1.3 and 1.5 times the mismatch, and
    # the calibrated mismatch with a quarter of rig_variation (docs/evidence.md's difficulty page
    # says what the benchmark needs at each, and why not half of it).
    levels: [all_x0.5, base, all_x1.15, all_x1.3, all_x1.3_rig0.25, all_x1.5]
    fleet_seeds: [101, 102, 103]
  # The fleet calibrated to the paper's benchmark (evidence_calibration; docs/evidence.md, "A
  # fleet as hard as the paper's rigs"), chosen from benchmark runs alone, before any hot start
  # on it. Target: the paper's example pair needs 7 benchmark iterations (Sec. V-A; here system 1,
  # task 11). Candidates: the whole mismatch (mechanics, k_t, friction, play, drive lag) scaled
  # together on a grid of 0.05, every machine's distance from P-hat by the same factor, so that
  # the three machines stay units of one product whose spread is that factor wider; no
  # trial-to-trial variation (the paper reports none of its rigs; the difficulty evidence has it
  # as an axis of its own), no extra delay (a whole tick is one coarse step). Rule: the first
  # candidate on which the example needs exactly target_iterations, else the first on which it
  # needs at least as many and converges. `chosen` is the pick, copied here from
  # results/evidence/calibration.md before any hot start on it; rule calibration refuses a
  # `chosen` that is not the pick.
  calibration:
    target_iterations: 7
    candidates: [base, all_x1.05, all_x1.1, all_x1.15, all_x1.2, all_x1.25, all_x1.3, all_x1.35,
                 all_x1.4, all_x1.45, all_x1.5]
    chosen: all_x1.3
    # Table I at the calibrated difficulty (evidence_calibrated) on the study's machines and on
    # generated fleets of these seeds at the chosen setting: the seeds of evidence/fleets, so
    # that each fleet's machines are those of its seed there, stretched (paired by fleet).
    fleet_seeds: [101, 102, 103, 104, 105]
  # Machines the simulator cannot be (evidence_unmodelled_levels; docs/evidence.md, "How hard
  # the benchmark is"): per kind of fleet/unmodelled, its candidate settings of
  # evidence/difficulty/settings, weakest first. Rule, written before any run on them: the
  # strongest candidate on which the benchmark ILC converges on every pair and the candidate
  # below it (the two weakest when that is the weakest, or when no candidate converges on
  # every pair). `chosen`: the levels so picked, in this order, copied from
  # results/evidence/unmodelled_levels.md before any hot start on them; rule unmodelled_levels
  # refuses a `chosen` that is not the pick.
  unmodelled:
    candidates:
      stribeck: [stribeck_0.5, stribeck_1, stribeck_2]
      shaft: [shaft_400hz, shaft_200hz, shaft_100hz]
      cogging: [cogging_0.02, cogging_0.05, cogging_0.1]
      delay_fraction: [delay_frac0.25, delay_frac0.5, delay_frac0.75]
    chosen: [stribeck_1, stribeck_2, shaft_400hz, shaft_200hz, cogging_0.05, cogging_0.1,
             delay_frac0.5, delay_frac0.75]
    # The starts measured at each chosen level (evidence_unmodelled), on the study's machines
    # (the default split) and on the generated fleets of `fleet_seeds` at that level (the seeds
    # of evidence/difficulty/fleet_seeds: each fleet's machines are those of its seed there).
    # `true_model` there: the model class's parameters at the machine's true values, the
    # unmodelled part left out.
    methods: [direct, burner, burner_consistent, burner_sim_only, identified, twin,
              twin_no_alpha, true_model, oracle, oracle_alpha]
    fleet_seeds: [101, 102, 103]
  # Half the way to the true model (evidence_reading; docs/evidence.md, "Reading the machine"):
  # how much of what reading a machine's burner run is worth (true_model) each start gets.
  reading:
    # `identified`: the consistent simulator's parameters (mechanics, k_t, Coulomb friction,
    # drive lag, play) fitted to a machine's burner run by maximum a posteriori least squares
    # under simulator/consistent's priors, within `sigmas` prior standard deviations of the prior
    # mean (clipped where the simulator clips its draws), at most `max_evaluations` simulated runs
    # per delay besides the finite-difference Jacobians'; the delay by fitting every integer of
    # `delay_ticks` (inclusive; it must contain the prior's). Then the consistent labels' control
    # step on the fitted machine, per task.
    identification: {delay_ticks: [0, 4], sigmas: 5.0, max_evaluations: 400}
    # The virtual validation set: held-out virtual machines of the consistent simulator, the fit
    # held against their known truth and every start run through the ILC on them like a real
    # pair, on these tasks of `tasks` (numbers; the example task among them). Machine i
    # (1..virtual_machines) from the stream SeedSequence([simulator/seed, i, 2]), which neither
    # the simulated set ([seed, i]) nor the label check ([seed, i, 1]) uses.
    virtual_machines: 24
    virtual_tasks: [1, 11, 24]
    # Variants of the consistent network measured on the virtual validation set, each trained on
    # the default split as today's: a simulated set of each size in `samples` (its first 1000
    # samples are the default set's) and an ensemble of `ensemble` network seeds (network/seed +
    # 0..ensemble-1; the start is the mean of their p and theta_ref); beside them always the
    # physics head, param_network: a network trained on the simulated set to read a machine's
    # parameters from its burner run, whose start is the consistent labels' control step on the
    # machine so read (learning/param_network.py; the two-legged network's training settings,
    # its burner leg's width as hidden layers). How one is chosen, written
    # before any variant's result existed: a variant enters the evidence (Table I over splits
    # and fleets) when the lower end of the bootstrap interval of its paired difference to
    # today's network on the virtual validation set (iterations saved, pooled) is above 0; of
    # several, all. `chosen`: the variants so chosen (method names), copied from
    # results/evidence/reading/virtual_validation.md.
    variants: {samples: [3000, 10000], ensemble: 5}
    chosen: [burner_consistent_n3000, burner_consistent_n10000, burner_consistent_ensemble5,
             param_network, burner_consistent_informed]
    # The twin start (evidence_twin): beside the study's machines, the fleets and the virtual
    # machines, the twin table runs at these difficulty settings (the calibrated one, and the
    # level with trial-to-trial variation), on the study's machines and the setting's fleets.
    twin_settings: [all_x1.3, all_x1.3_rig0.25]
    # Repeated burner runs (evidence_repeats): at each setting of `settings` (with trial-to-trial
    # variation), identified_k{k} fits the average of k burner runs, weighted by the error of
    # that average as their spread estimates it (learning/repeats.py), beside identified (one
    # run, the encoder's rounding assumed). Written before any of its results.
    repeats: {k: [2, 4], settings: [all_x1.3_rig0.25]}
    # The finding in one table (evidence_conditions; docs/evidence.md, "The finding in one
    # table"): each start of `methods` under today's machines (the default split and the fleets
    # of evidence/fleets) and under each difficulty setting of `settings` (its study's machines,
    # the default split, and its fleets: the calibration's at the calibrated setting,
    # evidence/unmodelled/fleet_seeds at a chosen level of the machines the simulator cannot be,
    # evidence/difficulty/fleet_seeds at a level), with each start's paired difference to each
    # of `references`. The starts: the paper's two approaches, today's consistent network, the
    # network of the simulated set alone, the fleet's data weighted 100 times and fine-tuned on,
    # the larger networks, the parameter network, identified, the twin, true_model, the oracle.
    # Written before any of its results (docs/evidence.md says when the third reference, a
    # pairing and no setting, came).
    conditions:
      settings: [all_x1.3, all_x1.3_rig0.25, stribeck_1, stribeck_2, shaft_400hz, shaft_200hz,
                 cogging_0.05, cogging_0.1, delay_frac0.5, delay_frac0.75]
      methods: [direct, burner, burner_consistent, burner_sim_only, burner_consistent_w100,
                burner_consistent_finetuned, burner_consistent_n3000, burner_consistent_n10000,
                param_network, identified, twin, true_model, oracle]
      # identified, true_model, and the network of the simulated set alone, against which the
      # fleet's data (the real pairs weighted, fine-tuned on) is paired
      references: [identified, true_model, burner_sim_only]
      # The starts of the findings table (rule findings: the README's first table and the
      # report's opening page), in its order.
      findings: [direct, burner, burner_consistent, burner_consistent_n10000, param_network,
                 identified, twin, true_model, oracle]
    # The fleet's data, given a fair chance (evidence_fleet_data): the consistent network at each
    # weight of the real pairs in `real_weights` (relative to a simulated sample; 0 is the network
    # of the simulated set alone, burner_sim_only; network/real_weight is today's network), and
    # the network of the simulated set alone fine-tuned on the real pairs: full-batch Adam at
    # `learning_rate`, the number of epochs (0 to `max_epochs`) chosen by leaving one training
    # system out, on the training pairs alone (learning/fine_tune.py). At the default prior on
    # the default split, over splits and over fleets (the gap tables); at each prior of `priors`
    # (names of evidence/priors: the two that cost today's network most) on the default split,
    # beside identified and drive_model under the same prior. Written before any of their results.
    fleet_data:
      real_weights: [0, 10, 100]
      fine_tune: {max_epochs: 300, learning_rate: 1.0e-4}
      priors: [lag2, delay1]
