$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Configuration of the bpmwave pipeline. Defaults are the paper study
  (configs/paper.yaml). `unit` names the SI unit of each physical value
  ("1" = dimensionless); it is documentation, not checked by the validator.
type: object
additionalProperties: false
properties:
  name:
    description: Study name; outputs go to results/<name>/.
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    default: paper
  bin_dir:
    description: >
      Folder holding the packing, dynamic-inject and extract-waves executables;
      a relative path is taken from the repository root.
    type: string
    minLength: 1
    default: build/bin

  specimen:
    description: Geometry and contact microproperties shared by every packing.
    type: object
    additionalProperties: false
    default: {}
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

  packings:
    description: >
      Packings to study, keyed by case name (used in result paths).
      Each gives its lattice kind, shear/normal stiffness ratio and disk density.
    type: object
    minProperties: 1
    additionalProperties: false
    default:
      rectangular: {kind: rectangular, ks_over_kn: 0.0, rho_ball_kg_m3: 3438.0}
      hexa_kn_ks: {kind: hexagonal, ks_over_kn: 1.0, rho_ball_kg_m3: 2977.0}
      hexa_kn_2.5ks: {kind: hexagonal, ks_over_kn: 0.4, rho_ball_kg_m3: 2977.0}
    patternProperties:
      "^[A-Za-z0-9_.-]+$":
        type: object
        additionalProperties: false
        required: [kind, ks_over_kn, rho_ball_kg_m3]
        properties:
          kind:
            description: Lattice of the organised packing.
            type: string
            enum: [rectangular, hexagonal]
            default: hexagonal
          ks_over_kn:
            description: Shear contact stiffness as a fraction of kn_N_per_m.
            unit: "1"
            type: number
            minimum: 0
            maximum: 10
            default: 1.0
          rho_ball_kg_m3:
            description: Density of the disk material (not of the continuum).
            unit: kg/m^3
            type: number
            minimum: 100
            maximum: 30000
            default: 2977.0

  waves:
    description: Ricker-wavelet injection at the bottom strip and wave extraction.
    type: object
    additionalProperties: false
    default: {}
    properties:
      frequencies_Hz:
        description: Central frequencies of the Ricker wavelets; one run each.
        unit: Hz
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 100, maximum: 1.0e+6}
        default: [5000, 10000, 20000, 40000]
      amplitude_m_s:
        description: Peak vertical velocity prescribed on the bottom strip.
        unit: m/s
        type: number
        exclusiveMinimum: 0
        maximum: 10
        default: 8.8e-3
      shift_periods:
        description: Ricker time shift t0 in periods (t0 = shift_periods / f).
        unit: "1"
        type: number
        minimum: 0.5
        maximum: 10
        default: 1.5
      dt_s:
        description: Explicit integration timestep.
        unit: s
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-5
        default: 5.0e-8
      duration_height_factor:
        description: >
          Simulated time beyond the wavelet (2 t0) in units of one P transit
          of the specimen: duration = 2 t0 + factor * height / c_p.
        unit: "1"
        type: number
        minimum: 0.5
        maximum: 20
        default: 1.3
      sections_m:
        description: Heights above the bottom of the probe sections (ascending).
        unit: m
        type: array
        minItems: 2
        items: {type: number, minimum: 0, maximum: 5.0}
        default: [0.006, 0.18, 0.30, 0.42, 0.45]
      probes_per_section:
        description: Disks averaged across each section.
        unit: "1"
        type: integer
        minimum: 1
        maximum: 100
        default: 5
      record_every:
        description: Timesteps between two recorded samples.
        unit: "1"
        type: integer
        minimum: 1
        maximum: 10000
        default: 2
      speed_sections:
        description: The two 0-based section indices between which c_p is measured.
        unit: "1"
        type: array
        minItems: 2
        maxItems: 2
        items: {type: integer, minimum: 0, maximum: 99}
        default: [1, 3]
      reference_section:
        description: 0-based index of the section that amplitude ratios refer to.
        unit: "1"
        type: integer
        minimum: 0
        maximum: 99
        default: 0
