$schema: "http://json-schema.org/draft-07/schema#"
# The config schema, one file per section (pipeline/schema/<section>.schema.yaml,
# and joint_<part>.schema.yaml for the joint's larger parts), each pulled in by a
# `$ref` relative to the file that names it. Two rules keep Snakemake's
# validate (7.21) filling in every default:
# - a section's `default` stays here, beside its `$ref`: the validator takes a
#   missing key's default from the parent's list of properties;
# - a section file carries no `$schema` key: with one, jsonschema validates the
#   section with its plain validator, which fills in none of its defaults.
# tests/python/test_config.py follows the `$ref`s to check that every key is
# documented and bounded, and that the defaults fill in.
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
    default: {}
    $ref: specimen.schema.yaml

  packings:
    default:
      rectangular: {kind: rectangular, ks_over_kn: 0.0, rho_ball_kg_m3: 3438.0}
      hexa_kn_ks: {kind: hexagonal, ks_over_kn: 1.0, rho_ball_kg_m3: 2977.0}
      hexa_kn_2.5ks: {kind: hexagonal, ks_over_kn: 0.4, rho_ball_kg_m3: 2977.0}
    $ref: packings.schema.yaml

  resolution:
    default: {}
    $ref: resolution.schema.yaml

  verification:
    default: {}
    $ref: verification.schema.yaml

  rock_seeds:
    default: {}
    $ref: rock_seeds.schema.yaml

  uniaxial:
    default: {}
    $ref: uniaxial.schema.yaml

  waves:
    default: {}
    $ref: waves.schema.yaml

  joint:
    default: {}
    $ref: joint.schema.yaml

  roughness:
    default: {}
    $ref: roughness.schema.yaml
