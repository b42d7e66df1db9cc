$schema: "https://json-schema.org/draft/2020-12/schema"
description: Config of the hot-starting study (config/config.yaml, with config/evidence.yaml).
type: object
additionalProperties: false
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  range:
    type: array
    items: {type: number, minimum: 0}
    minItems: 2
    maxItems: 2
    description: "[low, high] of a uniform draw"
  integer_range:
    type: array
    items: {type: integer, minimum: 0}
    minItems: 2
    maxItems: 2
    description: "[low, high] of a uniform draw of an integer"
  ranges:
    type: object
    additionalProperties: {$ref: "#/$defs/range"}
  positive_normal:
    type: array
    prefixItems: [{$ref: "#/$defs/positive"}, {$ref: "#/$defs/nonnegative"}]
    minItems: 2
    maxItems: 2
    description: "[mean, standard deviation] of a normal prior of a positive quantity"
  nonnegative_normal:
    type: array
    prefixItems: [{$ref: "#/$defs/nonnegative"}, {$ref: "#/$defs/nonnegative"}]
    minItems: 2
    maxItems: 2
    description: "[mean, standard deviation] of a normal prior of a quantity >= 0"
  friction_prior:
    type: object
    additionalProperties: false
    required: [tau_c, f_c]
    properties:
      tau_c: {$ref: "#/$defs/nonnegative", description: "motor Coulomb friction [N m]"}
      f_c: {$ref: "#/$defs/nonnegative", description: "slider Coulomb friction [N]"}
  drive_priors:
    type: object
    additionalProperties: false
    properties:
      T_lag: {$ref: "#/$defs/positive_normal", description: "drive lag [s]: mean > 0, sd"}
      delay_ticks: {type: integer, minimum: 0, maximum: 20,
                    description: "the drive's delay in controller ticks"}
      play: {$ref: "#/$defs/nonnegative_normal", description: "play [rad]: mean, sd"}
      friction_mean: {$ref: "#/$defs/friction_prior"}
      friction_std: {$ref: "#/$defs/friction_prior"}
  task:
    type: object
    additionalProperties: false
    required: [x_min, k_left, k_right]
    properties:
      x_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.1,
              description: "slider height to clear (m); the stroke is 2 l1 = 0.1 m"}
      k_left: {type: integer, minimum: 2}
      k_right: {type: integer, minimum: 2}
  mechanics:
    type: object
    additionalProperties: false
    required: [l1, l2, m1, J1, m2, J2, m3, Jm, b_m, b_s, g]
    properties:
      l1: {$ref: "#/$defs/positive"}
      l2: {$ref: "#/$defs/positive"}
      m1: {$ref: "#/$defs/positive"}
      J1: {$ref: "#/$defs/positive"}
      m2: {$ref: "#/$defs/positive"}
      J2: {$ref: "#/$defs/positive"}
      m3: {$ref: "#/$defs/positive"}
      Jm: {$ref: "#/$defs/positive"}
      b_m: {$ref: "#/$defs/nonnegative"}
      b_s: {$ref: "#/$defs/nonnegative"}
      g: {$ref: "#/$defs/nonnegative"}
  mismatch:
    type: object
    additionalProperties: false
    properties:
      mechanics: {$ref: "#/$defs/positive", description: "masses, inertias, damping, lengths about P-hat's"}
      k_t: {$ref: "#/$defs/positive", description: "torque constant about P-hat's 1"}
      friction: {$ref: "#/$defs/positive", description: "Coulomb friction (P-hat: none)"}
      play: {$ref: "#/$defs/positive", description: "play width (P-hat: none)"}
      T_lag: {$ref: "#/$defs/positive", description: "drive torque lag (P-hat: none)"}
      extra_delay_ticks: {type: integer, minimum: -20, maximum: 20, description: "controller ticks added to every drive's delay"}
  variation:
    type: object
    additionalProperties: false
    properties:
      encoder_std: {$ref: "#/$defs/nonnegative", description: "angle noise before quantization, per tick [rad]"}
      current_std: {$ref: "#/$defs/nonnegative", description: "white motor-torque noise per tick [N m]"}
      load_std: {$ref: "#/$defs/nonnegative", description: "load torque, constant over a trial [N m]"}
      friction_std: {$ref: "#/$defs/nonnegative", description: "relative per-trial factor on Coulomb friction"}
  unmodelled:
    type: object
    additionalProperties: false
    description: "dynamics neither P-hat, the simulators nor the fit has (0: absent; docs/method.md)"
    properties:
      stribeck: {$ref: "#/$defs/nonnegative", description: "motor friction at rest above its Coulomb level, relative to it"}
      stribeck_speed: {$ref: "#/$defs/positive", description: "speed over which the Stribeck excess decays [rad/s]"}
      shaft_hz: {$ref: "#/$defs/nonnegative", description: "torsional resonance of motor and hub on a compliant shaft [Hz] (0: rigid)"}
      hub_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "the hub's share of the motor's inertia"}
      shaft_damping_ratio: {$ref: "#/$defs/nonnegative", description: "the shaft mode's damping ratio"}
      cogging: {$ref: "#/$defs/nonnegative", description: "cogging torque amplitude [N m]"}
      cogging_periods: {type: integer, minimum: 1, description: "cogging periods per motor revolution"}
      delay_fraction: {type: number, minimum: 0, exclusiveMaximum: 1, description: "part of a tick added to every drive's delay"}
  system:
    type: object
    additionalProperties: false
    required: [id, mechanics, friction, drive, play, pid, encoder]
    properties:
      id: {type: integer, minimum: 1, description: "system identifier s"}
      mechanics: {$ref: "#/$defs/mechanics"}
      friction:
        type: object
        additionalProperties: false
        required: [tau_c, f_c, eps_omega, eps_v]
        properties:
          tau_c: {$ref: "#/$defs/nonnegative", description: "motor Coulomb friction [N m]"}
          f_c: {$ref: "#/$defs/nonnegative", description: "slider Coulomb friction [N]"}
          eps_omega: {$ref: "#/$defs/positive", description: "tanh regularization [rad/s]"}
          eps_v: {$ref: "#/$defs/positive", description: "tanh regularization [m/s]"}
      drive:
        type: object
        additionalProperties: false
        required: [k_t, T_lag, delay_ticks]
        properties:
          k_t: {$ref: "#/$defs/positive", description: "torque produced per torque commanded"}
          T_lag: {$ref: "#/$defs/positive", description: "first-order torque lag [s]"}
          delay_ticks: {type: integer, minimum: 0, maximum: 20, description: "delay in controller ticks"}
      play:
        type: object
        additionalProperties: false
        required: [width, stiffness, damping]
        properties:
          width: {$ref: "#/$defs/nonnegative", description: "backlash between motor and crank [rad]"}
          stiffness: {$ref: "#/$defs/positive", description: "contact stiffness [N m/rad]"}
          damping: {$ref: "#/$defs/nonnegative", description: "contact damping [N m s/rad]"}
      pid:
        type: object
        additionalProperties: false
        required: [Kp, Ki, Kd]
        properties:
          Kp: {$ref: "#/$defs/nonnegative"}
          Ki: {$ref: "#/$defs/nonnegative"}
          Kd: {$ref: "#/$defs/nonnegative"}
      encoder:
        type: object
        additionalProperties: false
        required: [cpr, noise_std]
        properties:
          cpr: {type: integer, minimum: 4, description: "counts per revolution"}
          noise_std: {$ref: "#/$defs/nonnegative", description: "angle noise before quantization [rad]"}
      variation:
        type: object
        additionalProperties: false
        required: [current_std, load_std, friction_std]
        description: "trial-to-trial variation besides the encoder noise (optional; none if absent)"
        properties:
          current_std: {$ref: "#/$defs/nonnegative", description: "white motor-torque noise per tick [N m]"}
          load_std: {$ref: "#/$defs/nonnegative", description: "load torque, constant over a trial [N m]"}
          friction_std: {$ref: "#/$defs/nonnegative", description: "relative per-trial factor on Coulomb friction"}
      unmodelled:
        type: object
        additionalProperties: false
        description: "the machine's unmodelled dynamics (optional; none if absent; control/plant.py)"
        properties:
          stribeck_torque: {$ref: "#/$defs/nonnegative", description: "motor friction at rest above Coulomb [N m]"}
          stribeck_speed: {$ref: "#/$defs/positive", description: "[rad/s]"}
          shaft_stiffness: {$ref: "#/$defs/nonnegative", description: "motor-hub shaft [N m/rad]"}
          shaft_damping: {$ref: "#/$defs/nonnegative", description: "[N m s/rad]"}
          hub_inertia: {$ref: "#/$defs/nonnegative", description: "[kg m^2]"}
          cogging_torque: {$ref: "#/$defs/nonnegative", description: "[N m]"}
          cogging_periods: {type: integer, minimum: 0, description: "per motor revolution"}
          cogging_phase: {type: number, description: "[rad]"}
          delay_fraction: {type: number, minimum: 0, exclusiveMaximum: 1, description: "of a tick"}
required: [seed, N, dt, example_task, example_system, tasks, model, ilc, simulation, systems,
           fleet, split, forest, simulator, network, hotstart, evidence]
properties:
  seed: {type: integer, minimum: 0}
  N: {type: integer, minimum: 10, description: "samples per task"}
  dt: {$ref: "#/$defs/positive", description: "sample time [s]"}
  example_task: {$ref: "#/$defs/task"}
  example_system: {type: integer, minimum: 1}
  tasks:
    type: array
    minItems: 1
    maxItems: 99
    items: {$ref: "#/$defs/task"}
  model:
    description: "the approximate model P-hat: mechanics, torque constant, smooth Coulomb friction"
    type: object
    additionalProperties: false
    required: [l1, l2, m1, J1, m2, J2, m3, Jm, b_m, b_s, g, k_t, tau_c, f_c, eps_omega, eps_v]
    properties:
      l1: {$ref: "#/$defs/positive"}
      l2: {$ref: "#/$defs/positive"}
      m1: {$ref: "#/$defs/positive"}
      J1: {$ref: "#/$defs/positive"}
      m2: {$ref: "#/$defs/positive"}
      J2: {$ref: "#/$defs/positive"}
      m3: {$ref: "#/$defs/positive"}
      Jm: {$ref: "#/$defs/positive"}
      b_m: {$ref: "#/$defs/nonnegative"}
      b_s: {$ref: "#/$defs/nonnegative"}
      g: {$ref: "#/$defs/nonnegative"}
      k_t: {$ref: "#/$defs/positive"}
      tau_c: {$ref: "#/$defs/nonnegative"}
      f_c: {$ref: "#/$defs/nonnegative"}
      eps_omega: {$ref: "#/$defs/positive"}
      eps_v: {$ref: "#/$defs/positive"}
  ilc:
    type: object
    additionalProperties: false
    required: [iterations, gamma, sigma_theta, sigma_alpha, sigma_dalpha, cost_tolerance,
               nu_tolerance, model_substeps, ipopt_max_iter, ipopt_tol, warm_start]
    properties:
      iterations: {type: integer, minimum: 1}
      gamma: {$ref: "#/$defs/nonnegative"}
      sigma_theta: {$ref: "#/$defs/positive"}
      sigma_alpha: {$ref: "#/$defs/positive"}
      sigma_dalpha: {$ref: "#/$defs/positive"}
      cost_tolerance: {$ref: "#/$defs/positive"}
      nu_tolerance: {$ref: "#/$defs/positive"}
      model_substeps: {type: integer, minimum: 1}
      ipopt_max_iter: {type: integer, minimum: 1}
      ipopt_tol: {$ref: "#/$defs/positive"}
      warm_start: {enum: [primal_dual, primal]}
  simulation:
    type: object
    additionalProperties: false
    required: [ticks_per_sample, substeps_per_tick, reference_hold]
    properties:
      ticks_per_sample: {type: integer, minimum: 1}
      substeps_per_tick: {type: integer, minimum: 1}
      reference_hold: {enum: [linear, zoh]}
  systems:
    type: array
    minItems: 1
    items: {$ref: "#/$defs/system"}
  fleet:
    description: "a generated fleet; machines null: the hand-written systems"
    type: object
    additionalProperties: false
    required: [machines, seed, mismatch, variation, distribution]
    properties:
      machines:
        type: [integer, "null"]
        minimum: 1
        description: "machines drawn (ids 1..machines); replaces systems when set"
      seed: {type: integer, minimum: 0}
      mismatch:
        allOf: [{$ref: "#/$defs/mismatch"}]
        required: [mechanics, k_t, friction, play, T_lag, extra_delay_ticks]
        description: "every machine's distance from P-hat, scaled (1: as written or drawn)"
      variation:
        allOf: [{$ref: "#/$defs/variation"}]
        required: [encoder_std, current_std, load_std, friction_std]
        description: "trial-to-trial variation of every machine (0: every trial the same)"
      unmodelled:
        allOf: [{$ref: "#/$defs/unmodelled"}]
        description: "dynamics no model of the study has, for every machine (optional; 0: none)"
      distribution:
        type: object
        additionalProperties: false
        required: [mechanics, friction, drive, play, encoder]
        properties:
          mechanics:
            allOf: [{$ref: "#/$defs/ranges"}]
            required: [l1, l2, m1, J1, m2, J2, m3, Jm, b_m, b_s, g]
            propertyNames: {enum: [l1, l2, m1, J1, m2, J2, m3, Jm, b_m, b_s, g]}
          friction:
            allOf: [{$ref: "#/$defs/ranges"}]
            required: [tau_c, f_c, eps_omega, eps_v]
            propertyNames: {enum: [tau_c, f_c, eps_omega, eps_v]}
          drive:
            type: object
            additionalProperties: false
            required: [k_t, T_lag, delay_ticks]
            properties:
              k_t: {$ref: "#/$defs/range"}
              T_lag: {$ref: "#/$defs/range"}
              delay_ticks: {$ref: "#/$defs/integer_range"}
          play:
            allOf: [{$ref: "#/$defs/ranges"}]
            required: [width, stiffness, damping]
            propertyNames: {enum: [width, stiffness, damping]}
          encoder:
            type: object
            additionalProperties: false
            required: [cpr, noise_std]
            properties:
              cpr: {$ref: "#/$defs/integer_range"}
              noise_std: {$ref: "#/$defs/range"}
  split:
    type: object
    additionalProperties: false
    required: [train_systems, tasks_per_system, seed]
    properties:
      train_systems: {type: array, items: {type: integer}, minItems: 1, uniqueItems: true}
      tasks_per_system: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
  forest:
    type: object
    additionalProperties: false
    required: [n_estimators, max_depth, min_samples_split, features_per_tree, restarts, seed,
               theta_ref_inputs]
    properties:
      n_estimators: {type: integer, minimum: 1}
      max_depth: {type: integer, minimum: 1}
      min_samples_split: {type: integer, minimum: 2}
      features_per_tree: {type: integer, minimum: 1, maximum: 4}
      restarts: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      theta_ref_inputs: {enum: [oob, converged]}
  simulator:
    type: object
    additionalProperties: false
    required: [samples, shards, seed, fidelity, ocp_substeps, relative_std, friction_mean,
               friction_std, task_ranges, plant_extras, consistent, pid]
    properties:
      samples: {type: integer, minimum: 1}
      shards: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      fidelity: {enum: [approximate, plant, consistent]}
      ocp_substeps: {type: integer, minimum: 1}
      relative_std:
        type: object
        propertyNames: {enum: [l1, l2, m1, J1, m2, J2, m3, Jm, b_m, b_s, g, k_t]}
        additionalProperties: {$ref: "#/$defs/nonnegative"}
      friction_mean: {$ref: "#/$defs/friction_prior"}
      friction_std: {$ref: "#/$defs/friction_prior"}
      task_ranges:
        type: object
        additionalProperties: false
        required: [x_min, k_left, k_right]
        properties:
          x_min: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          k_left: {type: array, items: {type: integer}, minItems: 2, maxItems: 2}
          k_right: {type: array, items: {type: integer}, minItems: 2, maxItems: 2}
      plant_extras:
        type: object
        additionalProperties: false
        required: [T_lag, delay_ticks, play, stiffness, damping, cpr]
        properties:
          T_lag: {$ref: "#/$defs/positive_normal", description: "mean and standard deviation (s)"}
          delay_ticks: {type: integer, minimum: 0, maximum: 20}
          play: {$ref: "#/$defs/nonnegative_normal",
                 description: "mean and standard deviation (rad)"}
          stiffness: {$ref: "#/$defs/positive"}
          damping: {$ref: "#/$defs/nonnegative"}
          cpr: {type: integer, minimum: 4}
      consistent:
        allOf:
          - {$ref: "#/$defs/drive_priors"}
          - required: [T_lag, delay_ticks, play, friction_mean, friction_std]
        description: "the consistent simulator's priors (and the drive_model start's means)"
      pid:
        type: object
        additionalProperties: false
        required: [Kp, Ki, Kd]
        properties:
          Kp: {$ref: "#/$defs/nonnegative"}
          Ki: {$ref: "#/$defs/nonnegative"}
          Kd: {$ref: "#/$defs/nonnegative"}
  network:
    type: object
    additionalProperties: false
    required: [burner_hidden, burner_features, trunk_hidden, bottleneck, epochs, batch_size,
               learning_rate, real_weight, holdout_fraction, seed, threads]
    properties:
      burner_hidden: {type: integer, minimum: 1}
      burner_features: {type: integer, minimum: 1}
      trunk_hidden: {type: integer, minimum: 1}
      bottleneck: {type: integer, minimum: 1}
      epochs: {type: integer, minimum: 1}
      batch_size: {type: integer, minimum: 1}
      learning_rate: {$ref: "#/$defs/positive"}
      real_weight: {$ref: "#/$defs/nonnegative"}
      holdout_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      seed: {type: integer, minimum: 0}
      threads: {type: integer, minimum: 1}
  hotstart:
    type: object
    additionalProperties: false
    required: [methods]
    properties:
      methods:
        type: array
        uniqueItems: true
        minItems: 1
        items: {enum: [direct, burner, mean, copy, oracle, identified, twin]}
  evidence: {$ref: "evidence.schema.yaml"}
