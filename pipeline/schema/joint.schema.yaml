# The config's `joint` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: 'Waves across the compressed joint (Sect. 2.8, 3-4; pipeline/rules/joint.smk):
  the joint''s own packing, compress mode joint, dynamic-inject mode joint per stress, extract-waves
  mode joint, fit-ddt, Figs. 16-21. Defaults in configs/paper.yaml.

  '
type: object
additionalProperties: false
properties:
  enabled:
    description: Run the joint stages.
    type: boolean
    default: false
  case:
    description: Packing (kind bpm) whose microproperties the jointed specimen uses.
    type: string
    default: bpm
  width_m:
    description: Jointed specimen width.
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 10
    default: 0.09
  height_m:
    description: 'Jointed specimen height (the paper''s is 0.6; see joint.smk for why the study uses
      a taller one: the bottom strip''s echo of the reflected wave).

      '
    unit: m
    type: number
    exclusiveMinimum: 0
    maximum: 10
    default: 0.8
  cut:
    default:
      height_fraction: 0.5
      band_half_width_m: 0.0
      wall_gap_m: 0.00133
      deletion: fewest
      d_ki: 0.01
      d_kf: 1.0
      d_radius: 0.1
      friction: 0.5
    $ref: joint_cut.schema.yaml
  compression:
    default:
      stress_min_Pa: 500000.0
      stress_max_Pa: 120000000.0
      n_increments: 12
      equilibrium_ratio: 0.0001
      max_steps_per_increment: 200000
      required_equilibrium_ratio: 0.0001
      damping: 0.7
      gauge_half_length_m: 0.01
      gauge_band_half_width_m: 0.001
      probe_stress_Pa: 200000.0
      probe_equilibrium_ratio: 1.0e-05
      probe_depth_m: 0.0
      static_solver: fire
      load_predictor: true
    $ref: joint_compression.schema.yaml
  frequency_series:
    description: >
      The dynamic stiffness against frequency (Fig. 21b): at each of stresses_Pa (which
      must be wave stresses) a wave run at each of frequencies_Hz; the main
      frequency's runs are the six-stress series' own. The windows are in periods, so the
      lowest frequency sets how far the joint must be from the held bottom (joint.cut).
    type: object
    additionalProperties: false
    default:
      stresses_Pa: [2.5e+7, 1.2e+8]
      frequencies_Hz: [8000, 15000, 30000, 60000]
    properties:
      stresses_Pa:
        description: Wave stresses of the series.
        unit: Pa
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+10}
        default: [2.5e+7, 1.2e+8]
      frequencies_Hz:
        description: Ricker peak frequencies of the series.
        unit: Hz
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7}
        default: [8000, 15000, 30000, 60000]
  stresses_Pa:
    description: Normal stresses at which the wave is injected.
    unit: Pa
    type: array
    minItems: 1
    items:
      type: number
      exclusiveMinimum: 0
      maximum: 10000000000.0
    default:
    - 1000000.0
    - 5000000.0
    - 17500000.0
    - 25000000.0
    - 80000000.0
    - 120000000.0
  frequency_Hz:
    description: Ricker central frequency.
    unit: Hz
    type: number
    exclusiveMinimum: 0
    default: 15000
    maximum: 100000000.0
  amplitude_m_s:
    description: 'Peak strip velocity (Eq. 10: 0.1 MPa / (rho c_p)).'
    unit: m/s
    type: number
    exclusiveMinimum: 0
    default: 0.0088
    maximum: 100.0
  shift_periods:
    description: Ricker shift t0 in periods.
    unit: '1'
    type: number
    minimum: 0.5
    default: 1.5
    maximum: 100.0
  duration_height_factor:
    description: 'Recorded time: 2 t0 + factor * height / c_p.'
    unit: '1'
    type: number
    exclusiveMinimum: 0
    default: 1.3
    maximum: 100.0
  input_height_m:
    description: Input section above the bottom.
    unit: m
    type: number
    minimum: 0
    default: 0.006
    maximum: 10.0
  reflected_offset_m:
    description: Reflected section below the joint (paper 0.135).
    unit: m
    type: number
    exclusiveMinimum: 0
    default: 0.135
    maximum: 10.0
  top_offset_m:
    description: Transmitted section below the specimen top.
    unit: m
    type: number
    minimum: 0
    default: 0.006
    maximum: 10.0
  record_every:
    description: Timesteps between samples.
    unit: '1'
    type: integer
    minimum: 1
    default: 2
    maximum: 1000000
  snapshot_half_band_m:
    description: 'Fig. 16: balls within this of the joint line.'
    unit: m
    type: number
    minimum: 0
    default: 0.02
    maximum: 10.0
  c_p_m_s:
    description: Absorbing c_p when joint.case's calibration does not run (packing disabled).
    unit: m/s
    type: number
    exclusiveMinimum: 0
    default: 4191.0
    maximum: 100000.0
  c_s_m_s:
    description: Absorbing c_s in the same case.
    unit: m/s
    type: number
    exclusiveMinimum: 0
    default: 2560.0
    maximum: 100000.0
  transition:
    default:
      mass_scale_start: 100.0
      stages: 5
      steps_per_stage: 400
      damping: 0.7
      decay_steps: 1000
      quiet_steps: 400
      quiet_fraction: 0.01
      max_rounds: 12
    $ref: joint_transition.schema.yaml
  window_pre_periods:
    description: Extraction window start before the expected peak, in periods.
    unit: '1'
    type: number
    exclusiveMinimum: 0
    default: 0.9
    maximum: 100.0
  window_length_periods:
    description: Extraction window length, in periods.
    unit: '1'
    type: number
    exclusiveMinimum: 0
    default: 1.8
    maximum: 100.0
  taper:
    description: Tukey taper fraction (Sect. 4 5 %).
    unit: '1'
    type: number
    minimum: 0
    maximum: 1
    default: 0.05
  pad_factor:
    description: FFT zero-padding factor.
    unit: '1'
    type: integer
    minimum: 1
    default: 8
    maximum: 64
  f_max_Hz:
    description: Highest frequency written.
    unit: Hz
    type: number
    exclusiveMinimum: 0
    default: 60000
    maximum: 100000000.0
  allow_window_overlap:
    description: >
      Keep an extraction whose window reaches the next arrival at its section (the
      reflection's return, the bottom's echo), as a warning in waves.json. By default
      extract-waves refuses it: the next pulse inside the window changes the spectrum the DDT
      fits (docs/build.md#what-a-run-refuses-to-report). For specimens too short for their
      wavelength, such as the paper's own 600 mm.
    type: boolean
    default: false
  band_fraction:
    description: 'fit-ddt band: |I| above this fraction of its maximum.'
    unit: '1'
    type: number
    exclusiveMinimum: 0
    maximum: 0.99
    default: 0.1
  shear_waves:
    description: >
      S waves across the joint at every wave stress (pipeline/rules/joint_shear.smk,
      docs/joint_shear.md): K_s from the S runs beside the static shear probe's K_s,inc,
      Figs. 2b and 22. The runs use the P series' states, frequency and windows.
    type: object
    additionalProperties: false
    default: {enabled: true}
    properties:
      enabled:
        description: Run the S waves across the joint.
        type: boolean
        default: true
