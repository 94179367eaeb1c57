# The config's `resolution` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: >
  The resolution study (Sect. 2.10-2.13): how many particles per wavelength
  each packing needs (pipeline/rules/resolution.smk).
type: object
additionalProperties: false
properties:
  shear_waves:
    description: >
      S waves at every study frequency in each packing with shear springs (ks_over_kn
      > 0): c_s and lambda/d at the loss threshold, in Table 1 and the table
      resolution_shear (pipeline/rules/shear_resolution.smk).
    type: boolean
    default: true
  calibration_frequency_Hz:
    description: >
      Ricker frequency of the calibration run that measures c_p of a kind bpm
      packing before its study runs.
    unit: Hz
    type: number
    minimum: 100
    maximum: 1.0e+6
    default: 20000
  loss_threshold:
    description: >
      Relative peak-amplitude loss between the reference and the last section
      at which lambda/d is reported (the paper's 5 %).
    unit: "1"
    type: number
    exclusiveMinimum: 0
    maximum: 1
    default: 0.05
  figure_frequency_Hz:
    description: Ricker frequency drawn in Fig. 11 (velocity, displacement, |FFT|).
    unit: Hz
    type: number
    minimum: 100
    maximum: 1.0e+6
    default: 10000
