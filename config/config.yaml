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
# p, theta_ref and alpha; docs/commissioning.md does it for a machine of one's own). The fit's
# settings are evidence/reading/identification, in config/evidence.yaml.
hotstart:
  methods: [direct, burner, mean, copy, oracle, identified, twin]
