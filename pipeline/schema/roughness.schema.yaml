# The config's `roughness` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: >
  The roughness study (pipeline/rules/roughness.smk, docs/roughness_study.md), run by
  `snakemake roughness` and not part of the default target: self-affine joints of every
  Hurst exponent x upper offset x seed, and the paper's flat cut, each cut into the joint
  specimen (joint.width_m x joint.height_m), compressed through its own schedule (the
  joint.compression keys with n_increments below), probed for K_inc and crossed by P waves
  at joint.frequency_Hz at every joint.stresses_Pa. Limits that depend on joint.width_m are
  checked before any rule runs (pipeline/joint_profile_check.py).
type: object
additionalProperties: false
properties:
  hurst:
    description: The Hurst exponents of the self-affine profiles, each in (0, 1).
    unit: '1'
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
    default: [0.5, 0.7, 0.9]
  rms_height_m:
    description: The rms height of every profile about its mean line.
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 100.0
    default: 1.0e-3
  longest_wavelength_m:
    description: The longest wavelength of the profiles, at most joint.width_m.
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 100.0
    default: 0.09
  shortest_wavelength_m:
    description: The shortest wavelength of the profiles, at most longest_wavelength_m.
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 100.0
    default: 0.006
  upper_offsets_m:
    description: Horizontal shifts of the upper half (0, a matched joint), each at most joint.width_m.
    unit: m
    type: array
    minItems: 1
    items: {type: number, minimum: -100.0, maximum: 100.0}
    default: [0.0, 0.002]
  seeds:
    description: The seeds of the profiles' random phases; they give the scatter.
    unit: '1'
    type: array
    minItems: 1
    items: {type: integer, minimum: 0, maximum: 9007199254740992}
    default: [1, 2, 3]
  n_increments:
    description: Geometrically spaced stresses of each joint's compression (the wave stresses are added).
    unit: '1'
    type: integer
    minimum: 3
    maximum: 10000
    default: 12
  required_balance_Pa:
    description: 'The column balance of every joint''s wave-stress states (joint.compression''s
      key of that name): 1 kPa released as a plane wave moves the balls at 1e3 / (rho c_p),
      about 9e-5 m/s, the quiet limit of the transition (docs/roughness_study.md#balanced-states-short-transitions).'
    unit: Pa
    type: number
    exclusiveMinimum: 0
    maximum: 10000000000.0
    default: 1000.0
  transition_steps_per_stage:
    description: joint.transition.steps_per_stage for the study's wave runs, which start from balanced states.
    unit: '1'
    type: integer
    minimum: 1
    maximum: 10000000
    default: 250
  transition_decay_steps:
    description: joint.transition.decay_steps for the study's wave runs.
    unit: '1'
    type: integer
    minimum: 0
    maximum: 10000000
    default: 1000
  frequency_series:
    description: 'Also run every joint at the frequencies of joint.frequency_series, at its stresses,
      from the states the main frequency''s runs settled (pipeline/rules/roughness_series.smk).'
    type: boolean
    default: true
