# The config's `verification` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: >
  The absorbing top's reflection and the DDT fit on linear interfaces of known stiffness,
  in narrow columns of the rectangular packing (pipeline/verification_params.py); needs
  packings.rectangular.
type: object
additionalProperties: false
properties:
  enabled:
    description: Run the verification stage.
    type: boolean
    default: true
  stiffness_over_omega_Z:
    description: Imposed interface stiffnesses, as K / (omega Z) at 15 kHz (0.1 to 3 spans soft to stiff joints).
    unit: '1'
    type: array
    items:
      type: number
      exclusiveMinimum: 0
      maximum: 100.0
    default: [0.1, 1.0, 3.0]
