$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  The evidence's settings (config/evidence.yaml: the key `evidence`), part of the config
  that workflow/schemas/config.schema.yaml validates; the shared definitions are its $defs.
type: object
additionalProperties: false
required: [split_seeds, fidelities, precision_lams, fraction_tasks, fraction_splits,
           fidelity_machines, level, credit_methods, priors, fleets, rule_grid, bootstrap,
           difficulty, calibration, unmodelled, reading]
properties:
  split_seeds:
    type: array
    items: {type: integer, minimum: 0}
    minItems: 1
    uniqueItems: true
    description: "seeds of the splits of Table I over splits; split/seed among them"
  fidelities:
    type: array
    items: {enum: [approximate, plant, consistent]}
    minItems: 1
    uniqueItems: true
  precision_lams:
    type: array
    items: {type: number, minimum: 0, maximum: 1}
    minItems: 1
    uniqueItems: true
    description: "points (1 - lam) converged + lam benchmark of the precision curve"
  fraction_tasks:
    type: array
    items: {type: integer, minimum: 1}
    minItems: 1
    uniqueItems: true
    description: "training tasks per training system of the training-fraction curve"
  fraction_splits: {type: integer, minimum: 1}
  fidelity_machines: {type: integer, minimum: 1}
  level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  credit_methods:
    type: array
    items: {enum: [transfer, drive_model, true_model, burner_sim_only]}
    uniqueItems: true
    description: "the baselines of the credit evidence, beside Table I over splits' methods"
  priors:
    type: object
    propertyNames: {pattern: "^[a-z0-9_]+$"}
    additionalProperties: {$ref: "config.schema.yaml#/$defs/drive_priors"}
    description: "named changes of simulator/consistent: the prior-shift sweep"
  fleets:
    type: object
    additionalProperties: false
    required: [machines, train_systems, seeds]
    properties:
      machines: {type: integer, minimum: 2}
      train_systems:
        type: array
        items: {type: integer, minimum: 1}
        minItems: 1
        uniqueItems: true
      seeds:
        type: array
        items: {type: integer, minimum: 0}
        uniqueItems: true
        description: "one generated fleet per seed (fleet, split, network and simulator)"
  difficulty:
    type: object
    additionalProperties: false
    required: [settings, levels, fleet_seeds]
    properties:
      levels:
        type: array
        items: {type: string}
        uniqueItems: true
        description: "settings of Table I along the difficulty, easiest first"
      fleet_seeds:
        type: array
        items: {type: integer, minimum: 0}
        uniqueItems: true
        description: "generated fleets at each level (seeds of fleet/seed)"
      benchmark:
        type: [array, "null"]
        items: {type: string}
        minItems: 1
        uniqueItems: true
        description: "settings of the benchmark-difficulty table (null or unset: every setting)"
      settings:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[a-z0-9][a-z0-9_.+-]*$"}
        description: "fleet/mismatch, fleet/variation and fleet/unmodelled per setting (unset keys neutral)"
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            mismatch: {$ref: "config.schema.yaml#/$defs/mismatch"}
            variation: {$ref: "config.schema.yaml#/$defs/variation"}
            unmodelled: {$ref: "config.schema.yaml#/$defs/unmodelled"}
  calibration:
    type: object
    additionalProperties: false
    required: [target_iterations, candidates, chosen, fleet_seeds]
    description: "the fleet calibrated to the paper's benchmark (docs/evidence.md)"
    properties:
      target_iterations:
        type: integer
        minimum: 1
        description: "benchmark iterations the example pair needs (paper: 7); at most ilc/iterations"
      candidates:
        type: array
        items: {type: string}
        minItems: 1
        uniqueItems: true
        description: "difficulty settings, in increasing difficulty; the rule takes the first match"
      chosen:
        type: [string, "null"]
        description: "the calibration's pick, written from results/evidence/calibration.md"
      fleet_seeds:
        type: array
        items: {type: integer, minimum: 0}
        uniqueItems: true
        description: "generated fleets at the chosen setting (seeds of fleet/seed)"
  unmodelled:
    type: object
    additionalProperties: false
    required: [candidates, chosen, methods, fleet_seeds]
    description: "the levels of the machines the simulator cannot be (docs/evidence.md)"
    properties:
      methods:
        type: array
        items:
          enum: [direct, burner, burner_consistent, burner_sim_only, drive_model, identified,
                 twin, twin_no_alpha, true_model, oracle, oracle_alpha]
        minItems: 1
        uniqueItems: true
        description: "the starts measured at each chosen level"
      fleet_seeds:
        type: array
        items: {type: integer, minimum: 0}
        uniqueItems: true
        description: "generated fleets at each chosen level (seeds of fleet/seed)"
      candidates:
        type: object
        minProperties: 1
        description: "per kind of fleet/unmodelled, difficulty settings, weakest first"
        additionalProperties:
          type: array
          items: {type: string}
          minItems: 2
          uniqueItems: true
      chosen:
        type: [array, "null"]
        items: {type: string}
        uniqueItems: true
        description: "the rule's pick, written from results/evidence/unmodelled_levels.md"
  rule_grid:
    type: object
    additionalProperties: false
    required: [nu_tolerance, cost_tolerance]
    properties:
      nu_tolerance: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
      cost_tolerance: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
  bootstrap:
    type: object
    additionalProperties: false
    required: [samples, seed, level]
    properties:
      samples: {type: integer, minimum: 10}
      seed: {type: integer, minimum: 0}
      level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  reading:
    type: object
    additionalProperties: false
    required: [identification, virtual_machines, virtual_tasks, variants, chosen,
               fleet_data]
    description: "reading a machine from its burner run (evidence_reading)"
    properties:
      identification:
        type: object
        additionalProperties: false
        required: [delay_ticks, sigmas, max_evaluations]
        properties:
          delay_ticks:
            type: array
            items: {type: integer, minimum: 0}
            minItems: 2
            maxItems: 2
            description: "[lowest, highest] delay tried, in controller ticks; contains the prior's"
          sigmas:
            type: number
            exclusiveMinimum: 0
            description: "search range: prior mean +- this many prior standard deviations"
          max_evaluations:
            type: integer
            minimum: 10
            description: "simulated runs per delay at most"
      virtual_machines:
        type: integer
        minimum: 1
        description: "held-out virtual machines of the consistent simulator"
      virtual_tasks:
        type: array
        items: {type: integer, minimum: 1}
        minItems: 1
        uniqueItems: true
        description: "task numbers the virtual machines do; the example task's among them"
      variants:
        type: object
        additionalProperties: false
        required: [samples, ensemble]
        properties:
          samples:
            type: array
            items: {type: integer, minimum: 1}
            uniqueItems: true
            description: "sizes of the larger simulated sets (whole shards, above simulator/samples)"
          ensemble:
            type: integer
            minimum: 1
            description: "network seeds of the ensemble"
      chosen:
        type: array
        items: {type: string, pattern: "^(burner_consistent_(n[0-9]+|ensemble[0-9]+|informed)|param_network)$"}
        uniqueItems: true
        description: "the variants the virtual validation chose for the evidence"
      twin_settings:
        type: array
        items: {type: string}
        uniqueItems: true
        description: "difficulty settings (the calibrated one or levels) at which the twin table also runs"
      conditions:
        type: object
        additionalProperties: false
        required: [settings, methods, references]
        description: "the finding in one table: each start under each condition (evidence_conditions)"
        properties:
          settings:
            type: array
            items: {type: string}
            uniqueItems: true
            description: "difficulty settings beside today's machines (the calibrated one, levels, chosen unmodelled levels)"
          methods:
            type: array
            items:
              type: string
              pattern: "^(direct|burner|burner_consistent(_sim_only|_finetuned|_w[0-9]+|_n[0-9]+)?|burner_sim_only|param_network|identified|twin|twin_no_alpha|true_model|oracle|oracle_alpha|drive_model)$"
            uniqueItems: true
            description: "the starts of the table"
          references:
            type: array
            items: {type: string}
            uniqueItems: true
            description: "starts of methods that every start is paired with"
          findings:
            type: array
            items:
              type: string
              pattern: "^(direct|burner|burner_consistent(_sim_only|_finetuned|_w[0-9]+|_n[0-9]+)?|burner_sim_only|param_network|identified|twin|twin_no_alpha|true_model|oracle|oracle_alpha|drive_model)$"
            uniqueItems: true
            description: "the starts of the findings table (rule findings), in its order; default: methods"
      repeats:
        type: object
        additionalProperties: false
        required: [k, settings]
        description: "repeated burner runs, averaged and the fit weighted by their spread (evidence_repeats)"
        properties:
          k:
            type: array
            items: {type: integer, minimum: 2}
            uniqueItems: true
            description: "burner runs per machine of each identified_k{k} start"
          settings:
            type: array
            items: {type: string}
            uniqueItems: true
            description: "difficulty settings with trial-to-trial variation it runs at"
      fleet_data:
        type: object
        additionalProperties: false
        required: [real_weights, fine_tune, priors]
        description: "the fleet's real pairs given a fair chance (evidence_fleet_data)"
        properties:
          real_weights:
            type: array
            items: {type: number, minimum: 0}
            minItems: 1
            uniqueItems: true
            description: "loss weights of a real pair relative to a simulated sample"
          fine_tune:
            type: object
            additionalProperties: false
            required: [max_epochs, learning_rate]
            properties:
              max_epochs:
                type: integer
                minimum: 1
                description: "most full-batch epochs on the real pairs"
              learning_rate: {type: number, exclusiveMinimum: 0}
          priors:
            type: array
            items: {type: string}
            uniqueItems: true
            description: "names of evidence/priors the fleet's data are tried under"
