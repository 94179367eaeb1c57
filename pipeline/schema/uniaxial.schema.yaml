# The config's `uniaxial` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: >
  Uniaxial compression of every kind bpm packing (Sect. 2.3, Fig. 4;
  pipeline/rules/rock.smk, executable compress, mode uniaxial).
type: object
additionalProperties: false
properties:
  stresses_Pa:
    description: Vertical stresses applied in turn on the top strip (increasing).
    unit: Pa
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+10}
    default: [1.0e+7, 2.0e+7, 4.0e+7, 6.0e+7, 8.0e+7, 1.0e+8, 1.2e+8]
  equilibrium_ratio:
    description: Mean unbalanced / mean contact force that ends each increment's relaxation.
    unit: "1"
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
    default: 1.0e-4
  damping:
    description: PFC local damping of the relaxation.
    unit: "1"
    type: number
    minimum: 0
    maximum: 0.99
    default: 0.7
  static_solver:
    description: "Every increment: the static solver (docs/static_solver.md): fire (FIRE with local
      damping 0.3 under it) or local_damping (PFC local damping with the damping key)."
    type: string
    enum: [fire, local_damping]
    default: fire
  load_predictor:
    description: "Each increment from the second on starts from the last increment's displacement
      scaled to the new load (docs/static_solver.md#the-load-predictor); false starts it from the
      last equilibrium, as before the predictor."
    type: boolean
    default: true
  allow_unconverged:
    description: "An increment that does not reach equilibrium_ratio in max_steps_per_increment
      stops the run (exit 3) unless this is true; the run then goes on and every metric is
      marked unconverged (in its unit, in the results database too)."
    type: boolean
    default: false
  max_steps_per_increment:
    description: Relaxation steps after which an increment stops unconverged.
    unit: "1"
    type: integer
    minimum: 100
    maximum: 100000000
    default: 100000
