# The config's `specimen` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: Geometry and contact microproperties shared by every packing.
type: object
additionalProperties: false
properties:
  width_m:
    description: Specimen width.
    unit: m
    type: number
    minimum: 0.005
    maximum: 1.0
    default: 0.09
  height_m:
    description: Specimen height (the wave travels upwards along it).
    unit: m
    type: number
    minimum: 0.02
    maximum: 5.0
    default: 0.6
  radius_m:
    description: Radius of every disk in the organised packings.
    unit: m
    type: number
    minimum: 1.0e-5
    maximum: 0.01
    default: 0.000665
  kn_N_per_m:
    description: Normal contact stiffness (per contact, unit thickness).
    unit: N/m
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+14
    default: 6.2e+10
  friction:
    description: Contact friction coefficient (only acts once a bond breaks).
    unit: "1"
    type: number
    minimum: 0
    maximum: 10
    default: 0.5
  bond_normal_strength_N:
    description: Contact-bond normal (tensile) strength.
    unit: N
    type: number
    minimum: 0
    maximum: 1.0e+30
    default: 1.0e+30
  bond_shear_strength_N:
    description: Contact-bond shear strength.
    unit: N
    type: number
    minimum: 0
    maximum: 1.0e+30
    default: 1.0e+30
  strip_depth_m:
    description: >
      Depth of the boundary strips: a disk whose centre lies within this
      distance of an edge belongs to that edge's strip.
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 0.05
    default: 1.0e-3
