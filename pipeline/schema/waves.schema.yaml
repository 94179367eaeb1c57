# The config's `waves` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: Ricker-wavelet injection at the bottom strip and wave extraction.
type: object
additionalProperties: false
properties:
  frequencies_Hz:
    description: Central frequencies of the Ricker wavelets; one run each.
    unit: Hz
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, minimum: 100, maximum: 1.0e+6}
    default: [5000, 10000, 20000, 30000, 40000, 80000, 120000, 150000, 200000]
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
