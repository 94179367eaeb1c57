# The config's `joint.compression` section, referenced from joint.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: 'Static schedule of compress mode joint (JointCompressParams keys); the wave stresses
  are added to its required_Pa.

  '
type: object
additionalProperties: false
properties:
  stress_min_Pa:
    description: First normal stress of the schedule.
    unit: Pa
    type: number
    minimum: 1.0
    maximum: 10000000000.0
    default: 500000.0
  stress_max_Pa:
    description: Last normal stress of the schedule.
    unit: Pa
    type: number
    minimum: 1.0
    maximum: 10000000000.0
    default: 120000000.0
  n_increments:
    description: Geometrically spaced stresses between min and max (denser at low stress).
    unit: '1'
    type: integer
    minimum: 2
    maximum: 10000
    default: 12
  equilibrium_ratio:
    description: 'Static equilibrium: mean unbalanced / mean contact force below this.'
    unit: '1'
    type: number
    minimum: 1.0e-12
    maximum: 0.1
    default: 0.0001
  required_equilibrium_ratio:
    description: 'Equilibrium ratio at the required (wave) stresses and at stress_min, at most
      equilibrium_ratio: a tighter static state shortens the wave runs'' quiet transition, and
      every closure is measured from the stress_min state (JointCompressParams,
      docs/joint_static.md#the-closures-zero).'
    unit: '1'
    type: number
    minimum: 1.0e-09
    maximum: 0.1
    default: 0.0001
  required_balance_Pa:
    description: 'Optional, none when absent: at the required (wave) stresses every section
      of the column must carry the applied load to within this stress, the residual the
      mean force ratio cannot see (kernels/include/bpm/scenarios/column_balance.hpp,
      docs/static_solver.md#the-column-balance). The roughness study sets it.'
    unit: Pa
    type: number
    exclusiveMinimum: 0
    maximum: 10000000000.0
    no_default_reason: absent means no balance, and the joint chain's states keep their bytes
  max_steps_per_increment:
    description: Relaxation steps allowed per increment.
    unit: '1'
    type: integer
    minimum: 100
    maximum: 100000000
    default: 200000
  damping:
    description: PFC local damping of the relaxation.
    unit: '1'
    type: number
    minimum: 0.0
    maximum: 0.99
    default: 0.7
  static_solver:
    description: "Every increment and the incremental probes: the static solver (docs/static_solver.md): fire (FIRE with local
      damping 0.3 under it) or local_damping (PFC local damping with the damping key)."
    type: string
    enum: [fire, local_damping]
    default: fire
  load_predictor:
    description: "Each increment from the third on, and each probe, starts from a predicted
      displacement (docs/static_solver.md#the-load-predictor); false starts them from the
      last equilibrium, as before the predictor."
    type: boolean
    default: true
  gauge_half_length_m:
    description: >
      Half length g of the closure gauge: two thin bands of balls at +-g from the
      joint plane (docs/joint_static.md). 10 mm is about seven diameters: long enough
      that the bands lie in intact rock, short enough that the rock inside the gauge
      deforms far less than the joint.
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 1.0
    default: 0.01
  gauge_band_half_width_m:
    description: Half width of each gauge band (balls whose centres lie within it).
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
    default: 0.001
  probe_stress_Pa:
    description: >
      Incremental probe +-dsigma around each wave stress, K_inc = 2 dsigma /
      (closure(+) - closure(-)); of the order of the wave's 0.1 MPa. At most half
      the smallest wave stress.
    unit: Pa
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+8
    default: 200000.0
  probe_equilibrium_ratio:
    description: >
      Force ratio each probe is relaxed to, against the probe's own load per ball
      (probe_stress_Pa 2 r_mean t, or the mean contact force if smaller); it is then
      relaxed to half of it and the change in K_inc reported as its equilibrium noise.
      At most required_equilibrium_ratio.
    unit: "1"
    type: number
    minimum: 1.0e-10
    maximum: 0.1
    default: 1.0e-05
  probe_depth_m:
    description: >
      The probes run on the part of the specimen above a cut this far below the joint
      plane, held at the cut (docs/joint_static.md, "The probe block"); 0 probes the
      whole specimen. The cut's effect on K_inc decays as exp(-4 depth / width):
      1.5 widths leave about 0.1 %. At least twice gauge_half_length_m.
    unit: m
    type: number
    minimum: 0
    maximum: 100
    default: 0.0
  required_Pa:
    description: Stresses always in the schedule (the wave stresses are added).
    unit: Pa
    type: array
    items:
      type: number
      exclusiveMinimum: 0
      maximum: 10000000000.0
    default: []
