# The config's `rock_seeds` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: >
  The rock's realization scatter, on request only (`snakemake rock_seeds`;
  pipeline/rules/rock_seeds.smk, docs/genesis.md#realization-scatter): every kind bpm
  packing is built again with each of these seeds, its other keys unchanged, and given the
  uniaxial test of `uniaxial` and the resolution study's P runs (waves.frequencies_Hz).
type: object
additionalProperties: false
properties:
  seeds:
    description: >
      Seeds of the rebuilt rocks, other than the packings' own seed (their rock is the
      study's and is listed beside them).
    unit: "1"
    type: array
    minItems: 1
    uniqueItems: true
    items:
      type: integer
      minimum: 0
      maximum: 9007199254740992
    default: [2, 3, 4, 5]
