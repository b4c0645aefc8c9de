# Every key of the workflow's configuration: its type, unit (in brackets in the description) and
# allowed range. The Snakefile validates the merged configuration (config/config.yaml, then each
# --configfile, then --config) against it before any rule is defined, so that a misspelt key or a
# value out of range stops the dry run with its name instead of falling back to a default.
# Relations between keys (sweep.nu among nu_main, states inside shear.to, ...) are checked in
# rules/common.smk and rules/study_common.smk. docs/workflow.md shows this file as a table
# (scripts/config_keys.py prints it; tests/workflow/check_tables.py compares).
#
# The `options` mappings (title `tool options`) are extra command-line options of one tool,
# {option: value} without the leading "--" (true: a bare flag, false: left out); they list the
# options the rule does not set itself, with the range the tool checks (`<tool> --help`).

$schema: "http://json-schema.org/draft-07/schema#"
description: anisogran workflow configuration
type: object
additionalProperties: false

definitions:
  volume_fraction:
    description: volume fraction nu
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
  volume_fractions:
    type: array
    items: {$ref: "#/definitions/volume_fraction"}
  deviatoric_strain:
    description: deviatoric strain eps_dev of the shear path
    type: number
    exclusiveMinimum: 0
    maximum: 1
  strain_rate:
    description: true strain rate [1/s]
    type: number
    exclusiveMinimum: 0
  probe_amplitude:
    description: probe amplitude (3 d eps_v of an isotropic probe, d eps_dev of a deviatoric one)
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
  series_interval:
    description: time steps between two rows of the series; 0 the tool's default (~200-400 rows)
    type: integer
    minimum: 0
  seeds:
    description: realizations (generate --seed)
    type: array
    minItems: 1
    items: {type: integer, minimum: 0}
  positive_integer:
    type: integer
    minimum: 1
  positive_number:
    type: number
    exclusiveMinimum: 0
  flag:
    description: true gives the bare flag, false leaves it out
    type: boolean

properties:
  name:
    description: results go to <results_root>/<name>/
    type: string
    pattern: "^[A-Za-z0-9_.-]+$"
  results_root:
    description: folder of the results of every configuration
    type: string
    minLength: 1
  bin:
    description: folder of the built tools (scripts/build.sh)
    type: string
    minLength: 1
  scene:
    description: scene YAML given to generate and stored in every state (contact law, damping, time step)
    type: string
    minLength: 1
  threads:
    type: object
    additionalProperties: false
    properties:
      simulation:
        description: --threads of generate, compress and shear
        $ref: "#/definitions/positive_integer"
      probe:
        description: --threads of relax and probe
        $ref: "#/definitions/positive_integer"

  particles:
    description: number of spheres N
    type: integer
    minimum: 2
  polydispersity:
    description: w = r_max / r_min of the main runs
    type: number
    minimum: 1
    maximum: 10
  radius:
    description: mean radius <r> [m]
    $ref: "#/definitions/positive_number"
  density:
    description: particle density [kg/m^3]
    $ref: "#/definitions/positive_number"
  seed:
    description: generate --seed of the main runs (of the first realization)
    type: integer
    minimum: 0
  realizations:
    description: >-
      independent preparations run through the whole chain (realization k: generate --seed
      seed + k - 1); figures show their mean ± standard error, fit the pooled value ± the
      standard error of the per-realization values (1: a single run)
    type: integer
    minimum: 1
  gas:
    type: object
    additionalProperties: false
    properties:
      nu:
        description: volume fraction of the generated granular gas (below compression.nu0)
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 0.64
      velocity:
        description: root-mean-square velocity per component of the gas [m/s]
        type: number
        minimum: 0

  compression:
    type: object
    additionalProperties: false
    properties:
      nu0:
        description: volume fraction the gas is compressed to, relaxed, where loading starts and unloading ends
        $ref: "#/definitions/volume_fraction"
      nu_max:
        description: volume fraction at the end of the loading branch
        $ref: "#/definitions/volume_fraction"
      gas_rate:
        description: true volumetric strain rate of the gas -> nu0 compression [1/s]
        $ref: "#/definitions/strain_rate"
      rate:
        description: true volumetric strain rate of loading and unloading [1/s] (paper 28.39)
        $ref: "#/definitions/strain_rate"
      series_interval:
        $ref: "#/definitions/series_interval"
      options:
        description: options of every compress
        title: tool options
        type: object
        additionalProperties: false
        properties: &relax_options
          relax-method:
            description: relaxation, damped (the scene's dynamics), fire (FIRE minimisation) or hybrid (damped down to switch-kinetic-ratio, then FIRE)
            enum: [damped, fire, hybrid]
          switch-kinetic-ratio:
            description: hybrid relaxation, the scene's dynamics until E_kin/E_el is below this, then FIRE
            $ref: "#/definitions/positive_number"
          kinetic-tolerance:
            description: equilibrium when E_kin/E_el is below this
            $ref: "#/definitions/positive_number"
          force-tolerance:
            description: and max|f_i| / mean contact force is below this
            $ref: "#/definitions/positive_number"
          reference-overlap:
            description: floor of both denominators below jamming, a contact overlap [<r>]
            $ref: "#/definitions/positive_number"
          max-relax-steps:
            description: give up relaxing after this many time steps
            $ref: "#/definitions/positive_integer"
          check-interval:
            description: time steps between two checks of the equilibrium criterion
            $ref: "#/definitions/positive_integer"
          relax-time-step-fraction:
            description: damped phase, time step as a fraction of the smallest pair's contact duration (0, the scene's)
            type: number
            minimum: 0
            maximum: 0.2
          skin:
            description: Verlet skin of the neighbour list [<r>] (speed only)
            $ref: "#/definitions/positive_number"
      initial_options:
        description: options of the gas -> nu0 compression (after `options`)
        title: tool options
        type: object
        additionalProperties: false
        properties: *relax_options

  shear:
    type: object
    additionalProperties: false
    properties:
      rate:
        description: shear rate [1/s] (paper 28.39; eps_dev grows at sqrt(2) x rate)
        $ref: "#/definitions/strain_rate"
      to:
        description: final eps_dev of the shear tests
        $ref: "#/definitions/deviatoric_strain"
      series_interval:
        $ref: "#/definitions/series_interval"
      options:
        description: options of every shear (also the cyclic one)
        title: tool options
        type: object
        additionalProperties: false
        properties:
          skin:
            description: Verlet skin of the neighbour list [<r>] (speed only)
            $ref: "#/definitions/positive_number"
  nu_main:
    description: volume fractions sheared with states relaxed and probed (F1, F3, F10-F13, Table 1)
    $ref: "#/definitions/volume_fractions"
  nu_change:
    description: further volume fractions sheared only (F2; nu_main are included)
    $ref: "#/definitions/volume_fractions"

  states:
    type: object
    additionalProperties: false
    properties:
      strains:
        description: eps_dev of the states relaxed and probed at every nu_main
        type: array
        items: {$ref: "#/definitions/deviatoric_strain"}
      initial_up_to:
        description: initial (nearly isotropic) states have eps_dev up to this
        $ref: "#/definitions/deviatoric_strain"
      steady_from:
        description: steady-state averages over eps_dev from this
        $ref: "#/definitions/deviatoric_strain"
  relax:
    description: options of relax
    title: tool options
    type: object
    additionalProperties: false
    properties: &relax_tool_options
      <<: *relax_options
      require-equilibrium:
        description: fail when the step limit is reached before equilibrium
        $ref: "#/definitions/flag"
      perturb-velocities:
        description: relative size of a seeded perturbation of the velocities before relaxing (reproducibility, 0 none)
        type: number
        minimum: 0
      perturb-seed:
        description: seed of perturb-velocities
        type: integer
        minimum: 0
  moduli:
    type: object
    additionalProperties: false
    properties:
      amplitude:
        description: probe --moduli amplitude of every probed state
        $ref: "#/definitions/probe_amplitude"
      options:
        description: options of probe --moduli
        title: tool options
        type: object
        additionalProperties: false
        properties:
          <<: *relax_options
          rate: &probe_rate
            description: rate of the applied probe strain [1/s] (replaces probe-steps)
            $ref: "#/definitions/strain_rate"
          probe-steps: &probe_steps
            description: time steps over which a probe strain is applied (replaces rate)
            $ref: "#/definitions/positive_integer"
          no-linear-response:
            description: leave out the linear-response columns
            $ref: "#/definitions/flag"
  probe:
    type: object
    additionalProperties: false
    properties:
      options:
        description: options of every probe --mode (sweeps, path probes, load-unload probes)
        title: tool options
        type: object
        additionalProperties: false
        properties: &probe_options
          <<: *relax_options
          rate: *probe_rate
          probe-steps: *probe_steps

  sweep:
    type: object
    additionalProperties: false
    properties:
      nu:
        description: volume fraction of the amplitude sweeps and the path probes (one of nu_main)
        $ref: "#/definitions/volume_fraction"
      strains:
        description: eps_dev of the states swept in amplitude (F6-F8)
        type: array
        items: {$ref: "#/definitions/deviatoric_strain"}
      amplitudes:
        description: amplitudes of the sweeps
        type: array
        minItems: 1
        items: {$ref: "#/definitions/probe_amplitude"}
      signs:
        description: signs of the sweeps' probes
        type: array
        minItems: 1
        items: {enum: ["+", "-"]}
      path_amplitudes:
        description: amplitudes of the probes of every state at sweep.nu (panels (a) of F10-F13; empty draws the states' moduli)
        type: array
        items: {$ref: "#/definitions/probe_amplitude"}
  load_unload:
    type: object
    additionalProperties: false
    properties:
      nu:
        description: volume fractions of the load-unload probes (F9; each one of nu_main)
        $ref: "#/definitions/volume_fractions"
      strain:
        description: eps_dev of the probed (steady) state
        $ref: "#/definitions/deviatoric_strain"
      amplitudes:
        type: object
        additionalProperties: false
        required: [small, medium, large]
        properties:
          small:
            description: amplitude below the elastic limit
            $ref: "#/definitions/probe_amplitude"
          medium:
            description: amplitude near the elastic limit
            $ref: "#/definitions/probe_amplitude"
          large:
            description: amplitude above the elastic limit
            $ref: "#/definitions/probe_amplitude"
      options:
        description: options of these probes, over probe.options (rate or probe-steps replaces the other)
        title: tool options
        type: object
        additionalProperties: false
        properties: *probe_options
  fabric_comparison:
    type: object
    additionalProperties: false
    properties:
      nu:
        description: volume fraction of the fabric comparison (F4)
        $ref: "#/definitions/volume_fraction"
      w:
        description: polydispersities prepared and sheared at fabric_comparison.nu (polydispersity among them)
        type: array
        minItems: 1
        items: {type: number, minimum: 1, maximum: 10}
  cyclic_independent:
    description: a second cyclic shear test the paper did not run (F15), predicted with the same calibration; its rate, series interval and predict options are the cyclic test's
    type: object
    additionalProperties: false
    required: [nu, turning_points]
    properties:
      nu:
        description: volume fraction of the test (another than cyclic.nu)
        $ref: "#/definitions/volume_fraction"
      turning_points:
        description: eps_dev the test turns at, in order
        type: array
        minItems: 1
        items: {type: number, minimum: -1, maximum: 1}
  cyclic:
    type: object
    additionalProperties: false
    properties:
      nu:
        description: volume fraction of the cyclic shear test (F14)
        $ref: "#/definitions/volume_fraction"
      turning_points:
        description: eps_dev the cyclic shear turns at, in order
        type: array
        minItems: 1
        items: {type: number, minimum: -1, maximum: 1}
      rate:
        description: shear rate of the cyclic test [1/s] (default shear.rate)
        $ref: "#/definitions/strain_rate"
      series_interval:
        description: as shear.series_interval, for the cyclic test (default shear.series_interval)
        $ref: "#/definitions/series_interval"
      model_path:
        description: predict --path of the model's cyclic test (default from turning_points)
        type: string
        pattern: "^(dev|vol):[+-]?[0-9.eE+-]+(,(dev|vol):[+-]?[0-9.eE+-]+)*$"
      predict_options:
        description: options of predict along the cyclic path
        title: tool options
        type: object
        additionalProperties: false
        properties:
          steps-per-unit-strain:
            description: output points per unit strain
            $ref: "#/definitions/positive_integer"
          tolerance:
            description: local error bound per step, relative; 0 fixed steps
            type: number
            minimum: 0
          isotropy-floor:
            description: floor on the reference isotropies S_sigma^I, S_F^I
            $ref: "#/definitions/positive_number"
          sdev-max:
            description: s_dev^max instead of the fitted one
            $ref: "#/definitions/positive_number"
          fdev-max:
            description: F_dev^max instead of the fitted one
            $ref: "#/definitions/positive_number"
          beta-f:
            description: beta_F instead of the fitted one
            $ref: "#/definitions/positive_number"
  fit:
    type: object
    additionalProperties: false
    properties:
      options:
        description: options of fit
        title: tool options
        type: object
        additionalProperties: false
        properties:
          g3:
            description: fix g3 of Eq. (Fveqn) instead of fitting it
            $ref: "#/definitions/positive_number"
          initial-strain-limit:
            description: probed states with |eps_dev| up to this start the Eq. (iso_GB) fit
            $ref: "#/definitions/positive_number"
      shear_nu:
        description: shear series given to fit (default nu_main; each one of nu_main or nu_change)
        $ref: "#/definitions/volume_fractions"
  figures:
    description: the figures drawn, ids of workflow/figures.yaml (default all)
    type: array
    uniqueItems: true
    items: {type: string, pattern: "^F[0-9]{2}$"}

  study:
    description: the accuracy-cost study (config/accuracy.yaml, docs/accuracy.md); when set, the run makes the study's outputs only
    type: object
    additionalProperties: false
    required: [reference, relaxations, sweeps]
    properties:
      nu:
        description: volume fraction of the studied shear test
        $ref: "#/definitions/volume_fraction"
      strain:
        description: eps_dev of the sheared state that is relaxed and probed
        $ref: "#/definitions/deviatoric_strain"
      steady_from:
        description: steady-state averages of the shear series over eps_dev from this
        $ref: "#/definitions/deviatoric_strain"
      seeds:
        description: realizations of every setting (generate --seed)
        $ref: "#/definitions/seeds"
      reference:
        description: the reference setting, every knob
        type: object
        additionalProperties: false
        required: &knobs [particles, compression_rate, time_step, shear_rate, relaxation, amplitude, probe_steps]
        properties:
          particles:
            description: number of spheres N
            type: integer
            minimum: 2
          compression_rate:
            description: true volumetric strain rate of loading and unloading [1/s]
            $ref: "#/definitions/strain_rate"
          time_step:
            description: dt / t_c of the smallest pair (scene time_step.fraction_of_contact_duration)
            type: number
            exclusiveMinimum: 0
            maximum: 1
          shear_rate:
            description: shear rate [1/s]
            $ref: "#/definitions/strain_rate"
          relaxation:
            description: a key of study.relaxations
            type: string
          amplitude:
            description: probe --moduli amplitude
            $ref: "#/definitions/probe_amplitude"
          probe_steps:
            description: time steps over which a probe strain is applied
            $ref: "#/definitions/positive_integer"
      relaxations:
        description: relaxation protocols by name
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            options:
              description: options of relax
              title: tool options
              type: object
              additionalProperties: false
              properties: *relax_tool_options
            background_damping:
              description: gamma_b of the relaxation's scene [kg/s] (default the scene's)
              type: number
              minimum: 0
      sweeps:
        description: one sweep per knob (a key of study.reference)
        type: object
        propertyNames: {enum: *knobs}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [values, most_accurate]
          properties:
            values:
              description: the knob's values, the reference's among them
              type: array
              minItems: 1
              items: {type: [number, string]}
            most_accurate:
              description: the value deviations are measured from (one of values)
              type: [number, string]
            seeds:
              description: "realizations of every value of the sweep (a list), or per value, {value: seeds} (default study.seeds)"
              type: [array, object]
              oneOf:
                - $ref: "#/definitions/seeds"
                - type: object
                  additionalProperties: {$ref: "#/definitions/seeds"}
            repeats:
              description: values that are most_accurate run again from perturbed inputs; their spread is its reproducibility, against which every other value is tested (docs/accuracy.md)
              type: array
              items: {type: [number, string]}
