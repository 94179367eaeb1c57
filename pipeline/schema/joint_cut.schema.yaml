# The config's `joint.cut` section, referenced from joint.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: cut_joint parameters (kernels/include/bpm/build/joint.hpp, JointParams).
type: object
additionalProperties: false
properties:
  height_fraction:
    description: Joint position as a fraction of the specimen height.
    unit: '1'
    type: number
    minimum: 0.05
    maximum: 0.95
    default: 0.5
  band_half_width_m:
    description: Balls with centres closer than this to the joint line are deleted first.
    unit: m
    type: number
    minimum: 0.0
    maximum: 1.0
    default: 0.0
  wall_gap_m:
    description: A ball is a wall ball when its surface is within this of the other half.
    unit: m
    type: number
    minimum: 1.0e-09
    maximum: 1.0
    default: 0.00133
  deletion:
    description: 'Which ball of each pair still joining the halves goes: nearer (the one nearer
      the line, in rounds) or fewest (a greedy smallest cover, the ball in most pairs first;
      fewer deletions, better-mated faces). JointParams::Deletion.'
    type: string
    enum: [nearer, fewest]
    default: fewest
  d_ki:
    description: Initial joint stiffness as a fraction of the rock's (Fig. 8).
    unit: '1'
    type: number
    minimum: 1.0e-09
    maximum: 1.0
    default: 0.01
  d_kf:
    description: Final joint stiffness as a fraction of the rock's (Fig. 8).
    unit: '1'
    type: number
    minimum: 1.0e-09
    maximum: 1.0
    default: 1.0
  d_radius:
    description: Overlap that triggers hardening, as a fraction of the smaller radius.
    unit: '1'
    type: number
    minimum: 0.0
    maximum: 1.0
    default: 0.1
  friction:
    description: Mohr-Coulomb friction coefficient of joint contacts.
    unit: '1'
    type: number
    minimum: 0.0
    maximum: 10.0
    default: 0.5
  profile:
    description: 'The line the cut follows (docs/joint_profiles.md); absent, or kind flat, is the
      paper''s straight cut. Limits that depend on joint.width_m are checked before any rule
      runs (pipeline/joint_profile_check.py).'
    type: object
    additionalProperties: false
    required: [kind]
    no_default_reason: absent means the paper's straight cut
    properties:
      kind:
        description: 'flat, sines (a sum of sines), self_affine (FFT synthesis of a power-law
          spectrum) or file (x_m z_m points).'
        type: string
        enum: [flat, sines, self_affine, file]
        no_default_reason: required whenever a profile is given
      wavelengths_m:
        description: 'sines: the wavelength of each sine, each in (0, joint.width_m].'
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 100.0}
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      amplitudes_m:
        description: 'sines: the amplitude of each sine, as many as wavelengths_m.'
        type: array
        items: {type: number, minimum: 0, maximum: 100.0}
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      phases_rad:
        description: 'sines: the phase of each sine, as many as wavelengths_m (0 if absent).'
        type: array
        items: {type: number, minimum: -6.283185307179586, maximum: 6.283185307179586}
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      hurst:
        description: 'self_affine: Hurst exponent H, power spectrum P(k) ~ k^-(1+2H).'
        unit: '1'
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        maximum: 1
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      rms_height_m:
        description: 'self_affine: the rms height about the mean line.'
        unit: 'm'
        type: number
        exclusiveMinimum: 0
        maximum: 100.0
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      longest_wavelength_m:
        description: 'self_affine: the longest wavelength kept, at most joint.width_m.'
        unit: 'm'
        type: number
        exclusiveMinimum: 0
        maximum: 100.0
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      shortest_wavelength_m:
        description: 'self_affine: the shortest wavelength kept, at most longest_wavelength_m.'
        unit: 'm'
        type: number
        exclusiveMinimum: 0
        maximum: 100.0
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      seed:
        description: 'self_affine: the seed of the phases (same seed, same profile).'
        unit: '1'
        type: integer
        minimum: 0
        maximum: 9007199254740992
        no_default_reason: required by its kind only (docs/joint_profiles.md)
      path:
        description: 'file: two columns x_m z_m, x strictly increasing and covering [0, width].'
        type: string
        no_default_reason: required by its kind only (docs/joint_profiles.md)
  upper_offset_m:
    description: Horizontal shift of the upper half's profile, for a mismatched joint; needs a
      profile, and at most joint.width_m either way.
    unit: m
    type: number
    minimum: -100.0
    maximum: 100.0
    no_default_reason: absent means a matched joint
