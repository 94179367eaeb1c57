# The config's `joint.transition` section, referenced from joint.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: Static -> dynamic transition (TransitionSettings, kernels/include/bpm/scenarios/joint_dynamic.hpp).
type: object
additionalProperties: false
properties:
  mass_scale_start:
    description: Mass factor at the start of the static-to-dynamic transition.
    unit: '1'
    type: number
    minimum: 1.0
    maximum: 1000000.0
    default: 100.0
  stages:
    description: Stages over which the mass factor returns to 1.
    unit: '1'
    type: integer
    minimum: 1
    maximum: 1000
    default: 5
  steps_per_stage:
    description: Damped steps per stage.
    unit: '1'
    type: integer
    minimum: 1
    maximum: 10000000
    default: 400
  damping:
    description: Local damping during the transition.
    unit: '1'
    type: number
    minimum: 0.0
    maximum: 0.99
    default: 0.7
  decay_steps:
    description: Steps over which the damping decays to zero.
    unit: '1'
    type: integer
    minimum: 0
    maximum: 10000000
    default: 1000
  quiet_steps:
    description: Undamped steps before the quiet check.
    unit: '1'
    type: integer
    minimum: 0
    maximum: 10000000
    default: 400
  quiet_fraction:
    description: Quiet when the RMS ball velocity is below this fraction of the pulse amplitude.
    unit: '1'
    type: number
    minimum: 1.0e-09
    maximum: 1.0
    default: 0.01
  max_rounds:
    description: Damped rounds tried before the run is refused.
    unit: '1'
    type: integer
    minimum: 1
    maximum: 1000
    default: 12
