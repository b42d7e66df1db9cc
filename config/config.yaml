# The paper's study (Willems et al., CCTA 2022) in simulation: 3 machines x 24 tasks.
# Validated against workflow/schemas/config.schema.yaml before any job runs.
# Units are SI (m, kg, s, rad, N, N m). Every value below is an assumption of this study,
# documented in docs/method.md ("The simulated machines"); none is tuned toward the paper's
# results.

seed: 2022            # root of every random choice (per-pair noise streams, later the split)
N: 150                # samples per task (paper Sec. III-D)
dt: 0.001             # sample time [s]

# The task shown in the paper's Fig. 6 and 8 (x_min = 0.0745, k_left = k_right = 48) and the
# system it is shown on. Must be one of `tasks` and one of `systems`.
example_task: {x_min: 0.0745, k_left: 48, k_right: 48}
example_system: 1

# Tasks in the spirit of the paper's Fig. 5, numbered 01..24 in this order.
tasks:
  - {x_min: 0.070, k_left: 40, k_right: 40}   # 01
  - {x_min: 0.070, k_left: 44, k_right: 44}   # 02
  - {x_min: 0.070, k_left: 48, k_right: 48}   # 03
  - {x_min: 0.070, k_left: 52, k_right: 52}   # 04
  - {x_min: 0.070, k_left: 40, k_right: 48}   # 05
  - {x_min: 0.070, k_left: 48, k_right: 40}   # 06
  - {x_min: 0.070, k_left: 44, k_right: 52}   # 07
  - {x_min: 0.070, k_left: 52, k_right: 44}   # 08
  - {x_min: 0.0745, k_left: 40, k_right: 40}  # 09
  - {x_min: 0.0745, k_left: 44, k_right: 44}  # 10
  - {x_min: 0.0745, k_left: 48, k_right: 48}  # 11 (the example task)
  - {x_min: 0.0745, k_left: 52, k_right: 52}  # 12
  - {x_min: 0.0745, k_left: 40, k_right: 48}  # 13
  - {x_min: 0.0745, k_left: 48, k_right: 40}  # 14
  - {x_min: 0.0745, k_left: 44, k_right: 52}  # 15
  - {x_min: 0.0745, k_left: 52, k_right: 44}  # 16
  - {x_min: 0.080, k_left: 40, k_right: 40}   # 17
  - {x_min: 0.080, k_left: 44, k_right: 44}   # 18
  - {x_min: 0.080, k_left: 48, k_right: 48}   # 19
  - {x_min: 0.080, k_left: 52, k_right: 52}   # 20
  - {x_min: 0.080, k_left: 40, k_right: 48}   # 21
  - {x_min: 0.080, k_left: 48, k_right: 40}   # 22
  - {x_min: 0.080, k_left: 44, k_right: 52}   # 23
  - {x_min: 0.080, k_left: 52, k_right: 44}   # 24

# The approximate model P-hat used by the ILC (Appendix): crank and rod lengths from Sec. III-C,
# masses and inertias of a lab-scale rig driven by a 3 kW servo. k_t = 1 and no Coulomb friction:
# P-hat knows neither the drive's torque-constant error nor friction.
model:
  l1: 0.05      # crank length (paper)
  l2: 0.3       # rod length (paper)
  m1: 0.4       # crank mass, centre of mass at l1 / 2
  J1: 1.0e-4    # crank inertia about its centre (~ m1 l1^2 / 12 with hub)
  m2: 0.6       # rod mass
  J2: 4.5e-3    # rod inertia about its centre (= m2 l2^2 / 12)
  m3: 1.0       # slider mass
  Jm: 6.0e-4    # rotor inertia of a 3 kW servo (catalogue range 3e-4 .. 8e-4)
  b_m: 0.01     # motor viscous damping [N m s/rad]
  b_s: 5.0      # slider viscous damping [N s/m]
  g: 9.81
  k_t: 1.0
  tau_c: 0.0
  f_c: 0.0
  eps_omega: 0.05
  eps_v: 0.005

# The two-step ILC (Sec. II-A) and its cost and convergence rule (Sec. III-B).
ilc:
  iterations: 10        # experiments per run; iteration 1 is the initialization (paper: 10)
  gamma: 1.0e+3          # weight of sum(nu) in J (Eq. 7; not given in the paper)
  sigma_theta: 1.0e-3   # correction step: angle residual scale [rad]
  sigma_alpha: 0.3      # correction step: pull toward the previous alpha [N m]
  sigma_dalpha: 0.3     # correction step: change of alpha between samples [N m]
  cost_tolerance: 0.05  # J within 5% of its final value ...
  nu_tolerance: 0.02    # ... and every nu entry below 2e-2 (paper)
  model_substeps: 1     # RK4 steps per sample in P-hat
  ipopt_max_iter: 3000
  ipopt_tol: 1.0e-8
  warm_start: primal_dual  # each solve starts from the previous iteration's primal and dual
                           # solution (primal: IPOPT's own initialization of the duals)

# How the "real" machines are simulated (shared by all systems).
simulation:
  ticks_per_sample: 2       # PID at 2 kHz on 1 ms samples (paper Sec. III-C)
  substeps_per_tick: 10     # RK4 steps per 0.5 ms tick (the play contact is stiff)
  reference_hold: linear    # theta_ref between samples: linear (default) or zoh

# The fleet: three units of one product. Mechanics deviate from P-hat by a few to 20 percent;
# each has Coulomb friction, play between motor shaft and crank, a drive with a torque-constant
# error, a torque lag and a delay of one sample (two 0.5 ms fieldbus cycles: the frame that
# carries the command and the drive's own synchronization cycle), the PID and the encoder.
systems:
  - id: 1
    mechanics: {l1: 0.05, l2: 0.3, m1: 0.42, J1: 1.05e-4, m2: 0.66, J2: 4.9e-3, m3: 1.15,
                Jm: 6.3e-4, b_m: 0.012, b_s: 6.0, g: 9.81}
    friction: {tau_c: 0.25, f_c: 5.0, eps_omega: 0.05, eps_v: 0.005}
    drive: {k_t: 0.94, T_lag: 4.0e-3, delay_ticks: 2}
    play: {width: 3.5e-3, stiffness: 1.0e+4, damping: 1.0}
    pid: {Kp: 10.0, Ki: 0.0, Kd: 0.15}
    encoder: {cpr: 8192, noise_std: 0.0}
  - id: 2
    mechanics: {l1: 0.05, l2: 0.3, m1: 0.38, J1: 0.95e-4, m2: 0.57, J2: 4.3e-3, m3: 1.20,
                Jm: 5.8e-4, b_m: 0.011, b_s: 5.5, g: 9.81}
    friction: {tau_c: 0.30, f_c: 6.0, eps_omega: 0.05, eps_v: 0.005}
    drive: {k_t: 0.96, T_lag: 3.5e-3, delay_ticks: 2}
    play: {width: 2.5e-3, stiffness: 1.0e+4, damping: 1.0}
    pid: {Kp: 10.0, Ki: 0.0, Kd: 0.15}
    encoder: {cpr: 8192, noise_std: 0.0}
  - id: 3
    mechanics: {l1: 0.05, l2: 0.3, m1: 0.44, J1: 1.10e-4, m2: 0.63, J2: 4.7e-3, m3: 0.90,
                Jm: 6.6e-4, b_m: 0.013, b_s: 4.5, g: 9.81}
    friction: {tau_c: 0.20, f_c: 4.0, eps_omega: 0.05, eps_v: 0.005}
    drive: {k_t: 0.92, T_lag: 3.0e-3, delay_ticks: 2}
    play: {width: 4.5e-3, stiffness: 1.0e+4, damping: 1.0}
    pid: {Kp: 10.0, Ki: 0.0, Kd: 0.15}
    encoder: {cpr: 8192, noise_std: 0.0}

# A generated fleet (`config/fleet100.yaml`): with `machines` set, `systems` above is replaced by
# that many machines with ids 1..machines, drawn from the product's own spread below: each
# parameter uniform in [low, high] (integers: uniform over the integers in it), rounded to 5
# significant digits; each parameter of machine i from its own stream SeedSequence([seed, i,
# part, key]), so a larger fleet keeps the machines of a smaller one and a change to one range
# leaves the other draws alone. The ranges enclose the three machines above with some margin;
# they are not the randomized simulator's assumptions (`simulator`), which are normal around
# P-hat. The PID is the rigs' known controller (`simulator/pid`). What was drawn is written to
# results/fleet.yaml. Table I shows the paper's values only beside the hand-written machines.
fleet:
  machines: null
  seed: 2022
  # How hard the fleet is, for the written machines above and drawn ones alike (docs/method.md,
  # "How hard the machines are"). Each scale stretches every machine's distance from P-hat:
  # mechanics (masses, inertias, damping), k_t and Coulomb friction about P-hat's values (no
  # friction), play and drive lag about zero (P-hat has neither); extra_delay_ticks adds
  # controller ticks to every drive's delay.
  # Scales of 1 and no extra delay: the machines as written or drawn.
  mismatch: {mechanics: 1.0, k_t: 1.0, friction: 1.0, play: 1.0, T_lag: 1.0, extra_delay_ticks: 0}
  # Trial-to-trial variation of every machine, each kind drawn per trial from its own stream
  # seeded [seed, system, task, iteration, kind]: white noise on the encoder angle [rad] and on
  # the motor torque [N m] at every tick, a load torque on the motor constant over a trial
  # [N m], a per-trial factor on the Coulomb friction (relative). 0: every trial the same.
  variation: {encoder_std: 0.0, current_std: 0.0, load_std: 0.0, friction_std: 0.0}
  # Machines the simulator cannot be (docs/method.md, "Machines the simulator cannot be"):
  # dynamics that neither P-hat, the consistent simulator nor the fit has, the same strength for
  # every machine; 0 leaves a kind out. stribeck: the motor's friction at rest above its Coulomb
  # level, relative to it, decaying over stribeck_speed [rad/s]; shaft_hz: the resonance [Hz] of
  # the motor and a hub (hub_fraction of the motor's inertia, taken from it) on a compliant shaft
  # of damping ratio shaft_damping_ratio, between the motor and the play; cogging: a cogging
  # torque [N m] of cogging_periods periods per motor revolution, each machine's phase drawn
  # from [seed, id, 5, 0]; delay_fraction: a part of a tick added to every drive's delay.
  unmodelled: {stribeck: 0.0, stribeck_speed: 1.0, shaft_hz: 0.0, hub_fraction: 0.25,
               shaft_damping_ratio: 0.05, cogging: 0.0, cogging_periods: 24,
               delay_fraction: 0.0}
  distribution:
    mechanics: {l1: [0.0498, 0.0502], l2: [0.2995, 0.3005], m1: [0.36, 0.46],
                J1: [0.90e-4, 1.15e-4], m2: [0.54, 0.69], J2: [4.1e-3, 5.1e-3], m3: [0.85, 1.25],
                Jm: [5.6e-4, 6.8e-4], b_m: [0.010, 0.014], b_s: [4.0, 6.5], g: [9.81, 9.81]}
    friction: {tau_c: [0.15, 0.35], f_c: [3.0, 7.0], eps_omega: [0.05, 0.05],
               eps_v: [0.005, 0.005]}
    drive: {k_t: [0.90, 0.98], T_lag: [2.5e-3, 4.5e-3], delay_ticks: [2, 2]}
    play: {width: [2.0e-3, 5.0e-3], stiffness: [1.0e+4, 1.0e+4], damping: [1.0, 1.0]}
    encoder: {cpr: [8192, 8192], noise_std: [0.0, 0.0]}

# ---------------------------------------------------------------------------------------------
# Hot-starting (Sec. IV-B, IV-C, V)

# Training pairs (Sec. V-A): tasks_per_system random tasks of each training system, drawn
# independently; every other pair is a validation pair and informs no choice of model or setting.
split:
  train_systems: [2, 3]
  tasks_per_system: 7
  seed: 2022

# Direct approach (Sec. IV-B): forest 1 maps [x_min, k_left, k_right, s] to p, forest 2 maps p to
# theta_ref. Each tree is grown on a bootstrap sample and a random subset of features_per_tree
# inputs (the paper's per-tree feature subset psi_j); the restart with the lowest out-of-bag MSE
# is kept.
forest:
  n_estimators: 50
  max_depth: 5
  min_samples_split: 2
  features_per_tree: 3      # of 4 inputs for forest 1, of the 4 entries of p for forest 2
  restarts: 10
  seed: 2022
  theta_ref_inputs: converged  # forest 2 learns from the converged p (or forest 1's out-of-bag p:
                              # oob); chosen by leave-one-out on the training pairs, docs/method.md

# Burner-run approach (Sec. IV-C). The burner run's default parameters are the benchmark
# initialization of the example task.
simulator:
  samples: 1000             # virtual machines in the randomized simulated set
  shards: 4                 # jobs of rule simulate
  seed: 2022
  fidelity: approximate     # approximate: P-hat + smooth Coulomb friction + the PID; plant: also
                            # the drive lag and delay, the play and the encoder (an ablation)
  ocp_substeps: 2           # RK4 steps per sample in the labels' OCP (friction is stiff at rest)
  # Normal noise on P-hat's parameters, relative standard deviations (the paper perturbs arm
  # lengths, gravity, friction, torque, ...). The real machines lie within 2.5 sigma.
  relative_std: {l1: 0.01, l2: 0.01, m1: 0.1, J1: 0.1, m2: 0.1, J2: 0.1, m3: 0.12, Jm: 0.1,
                 b_m: 0.15, b_s: 0.15, g: 0.01, k_t: 0.04}
  # Coulomb friction, absent from P-hat: normal with these means and standard deviations,
  # clipped at zero.
  friction_mean: {tau_c: 0.25, f_c: 5.0}
  friction_std: {tau_c: 0.1, f_c: 2.0}
  # Tasks of the virtual machines: x_min uniform, k_left and k_right uniform integers.
  task_ranges: {x_min: [0.070, 0.080], k_left: [40, 52], k_right: [40, 52]}
  # Used by fidelity plant (the approximate simulator has none of these): drive lag and play as
  # [mean, standard deviation], normal (the lag floored at 3 RK4 steps, the play at 0); the play
  # contact's stiffness and damping and the encoder are the rigs' (fidelity consistent too).
  plant_extras: {T_lag: [3.5e-3, 0.5e-3], delay_ticks: 2, play: [3.5e-3, 1.0e-3],
                 stiffness: 1.0e+4, damping: 1.0, cpr: 8192}
  # The priors of fidelity consistent, its own keys: drive lag and play [mean, standard
  # deviation], the drive's delay in controller ticks, Coulomb friction means and standard
  # deviations. Their means are also the drive knowledge of the drive_model start (evidence).
  # They are the fleet's own statistics (the machines' lag 4.0 / 3.5 / 3.0 ms, play 3.5 / 2.5 /
  # 4.5 mrad, delay 2 ticks, friction means 0.25 N m and 5 N): the evidence's prior-shift sweep
  # (evidence/priors) and its drive_model baseline say how much of a result rests on them.
  consistent:
    T_lag: [3.5e-3, 0.5e-3]
    delay_ticks: 2
    play: [3.5e-3, 1.0e-3]
    friction_mean: {tau_c: 0.25, f_c: 5.0}
    friction_std: {tau_c: 0.1, f_c: 2.0}
  pid: {Kp: 10.0, Ki: 0.0, Kd: 0.15}   # the rigs' PID, known to the engineer

# The two-legged network (Fig. 7).
network:
  burner_hidden: 64         # burner leg: 150 -> burner_hidden -> 16
  burner_features: 16
  trunk_hidden: 64          # [16 burner features, 3 task parameters] -> trunk_hidden
  bottleneck: 16            # trunk -> 16 -> theta_ref (150)
  epochs: 300
  batch_size: 64
  learning_rate: 1.0e-3
  real_weight: 10.0         # loss weight of a real training pair relative to a simulated sample
  holdout_fraction: 0.1     # of the simulated set, for the validation loss and learning curve
  seed: 2022
  threads: 1                # torch threads of a network job: the same weights as with 2
                            # (docs/performance.md), and two networks train side by side

# The hot-started ILC runs (Sec. V): same budget and convergence rule as the benchmark.
# "mean" is a diagnostic baseline that predicts the training pairs' mean p and theta_ref;
# "copy" the baseline without learning: the converged p and theta_ref of the most similar
# training pair; "oracle" the ceiling: each pair's own converged p and theta_ref (it uses the
# answer, so it is no method of the paper). The study's answer, which uses no learning and no
# fleet data: "identified", the control step on the machine as the fit of its burner run reads
# it, and "twin", the ILC started where the ILC on that machine's digital twin ended (its last
# p, theta_ref and alpha; docs/commissioning.md does it for a machine of one's own).
hotstart:
  methods: [direct, burner, mean, copy, oracle, identified, twin]

# ---------------------------------------------------------------------------------------------
# Evidence (`snakemake --cores 2 evidence`, not in `all`): fixed before any of its hot-start
# results were seen.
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
    # mismatch, the study's machines, 1.15, the calibrated 1.3 and 1.5 times the mismatch (mean
    # benchmark iterations 2.68, 3.79, 5.38, 6.40 and 9.15: the rise up to 25 of 72 runs never
    # converging), and the calibrated mismatch with a quarter of rig_variation (6.90, 8 of 72
    # never converging; with half of it 24 of 72 never converge, and the table would measure
    # the budget's cap rather than the starts).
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
  # `chosen` that is not the pick. The example needs 5, 6, 6, 8, 8, 8, 7, 11, 11, 11, 10
  # iterations on the candidates in turn: all_x1.3 (system 1's mean 8.92, the fleet's 6.40).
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
    # The benchmark's mean iterations (not converged of 72) on the candidates in turn:
    # stribeck 3.79 (0), 3.82 (0), 3.81 (0); shaft 3.86 (0), 6.17 (18), 10.21 (45); cogging
    # 3.85 (0), 3.83 (0), 3.85 (0); delay_fraction 4.03 (0), 4.42 (0), 5.08 (0).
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
    # The pick (virtual_validation.md, paired difference to today's network [bootstrap 95%]):
    # 3000 samples 21 [18, 25], 10000 samples 23 [20, 27], the ensemble of 5 seeds 2 [0.3, 4];
    # measured after them, the physics head 22 [19, 26], the informed network 10 [6, 14]
    # (13 [9, 17] with the fits' exact Jacobian: docs/evidence.md, "The physics-aware variants").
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
    # Written before any of its results; the third reference (a pairing, no setting) after its
    # first table.
    conditions:
      settings: [all_x1.3, all_x1.3_rig0.25, stribeck_1, stribeck_2, shaft_400hz, shaft_200hz,
                 cogging_0.05, cogging_0.1, delay_frac0.5, delay_frac0.75]
      methods: [direct, burner, burner_consistent, burner_sim_only, burner_consistent_w100,
                burner_consistent_finetuned, burner_consistent_n3000, burner_consistent_n10000,
                param_network, identified, twin, true_model, oracle]
      # identified, true_model, and the network of the simulated set alone, against which the
      # fleet's data (the real pairs weighted, fine-tuned on) is paired
      references: [identified, true_model, burner_sim_only]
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
