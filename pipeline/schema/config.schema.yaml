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
            description: >
              Lattice of an organised packing, or "bpm" for the unorganised
              bonded-particle model built by the Potyondy & Cundall genesis.
            type: string
            enum: [rectangular, hexagonal, bpm]
            default: hexagonal
          enabled:
            description: >
              Whether the study runs this packing. Set false to keep a packing in
              the config without running it (an override cannot remove a packing).
            type: boolean
            default: true
          radius_min_m:
            description: "kind bpm: smallest disk radius (radii uniform in [min, max])."
            unit: m
            type: number
            exclusiveMinimum: 0
            maximum: 0.01
            default: 0.0005
          radius_max_m:
            description: "kind bpm: largest disk radius."
            unit: m
            type: number
            exclusiveMinimum: 0
            maximum: 0.01
            default: 0.00083
          genesis:
            description: >
              kind bpm: genesis method (docs/genesis.md). radius_scaling is Potyondy &
              Cundall's: N from initial_porosity in the fixed vessel, then one common
              radius factor installs isotropic_stress_Pa. vessel_servo is the earlier
              method: N from porosity, radii as drawn, walls that move until the
              stress is reached (the vessel grows); kept to regenerate old results.
            type: string
            enum: [radius_scaling, vessel_servo]
            default: radius_scaling
          initial_porosity:
            description: >
              kind bpm, genesis radius_scaling (required there, refused otherwise):
              initial porosity n0 = 1 - (sum of disk areas at the nominal radii) / (W H),
              overlaps counted; sets N = (1 - n0) W H / (pi <r^2>). The paper study's
              0.087 gives the paper's N = 34,773 in 90 x 600 mm.
            no_default_reason: >
              Defaults are filled into every packing, and a packing must hold only its
              genesis method's porosity key, so that neither is silently ignored.
            unit: "1"
            type: number
            minimum: 0.02
            maximum: 0.5
          porosity:
            description: >
              kind bpm, genesis vessel_servo (required there, refused otherwise): target
              porosity 1 - (sum of disk areas) / (W H); sets N (0.143 reproduces the
              earlier studies).
            no_default_reason: >
              Defaults are filled into every packing, and a packing must hold only its
              genesis method's porosity key, so that neither is silently ignored.
            unit: "1"
            type: number
            minimum: 0.0931
            maximum: 0.5
          isotropic_stress_Pa:
            description: "kind bpm: isotropic stress installed before bonding (genesis step 2)."
            unit: Pa
            type: number
            exclusiveMinimum: 0
            maximum: 1.0e+9
            default: 1.0e+5
          bond_gap_m:
            description: "kind bpm: pairs whose gap is below this get a contact bond."
            unit: m
            type: number
            minimum: 0
            maximum: 0.01
            default: 1.0e-5
          floater_contacts:
            description: "kind bpm: a ball with fewer ball-ball contacts than this is a floater."
            unit: "1"
            type: integer
            minimum: 0
            maximum: 6
            default: 3
          equilibrium_ratio:
            description: "kind bpm: mean unbalanced / mean contact force that ends the release
              (genesis step 5). Wave tests need the rock at rest: dynamic-inject stops when a
              probe moves faster than 1 % of the pulse amplitude before any wave can reach it."
            unit: "1"
            type: number
            exclusiveMinimum: 0
            maximum: 0.1
            default: 1.0e-7
          static_solver:
            description: "kind bpm, the release (genesis step 5): the static solver (docs/static_solver.md): fire (FIRE with local
              damping 0.3 under it) or local_damping (PFC local damping with the damping key)."
            type: string
            enum: [fire, local_damping]
            default: fire
          seed:
            description: "kind bpm: seed of the random placement."
            unit: "1"
            type: integer
            minimum: 0
            maximum: 9007199254740992
            default: 1
          c_p_guess_m_s:
            description: >
              kind bpm: first-guess P speed of the absorbing top in the calibration run;
              the calibration's measured c_p then absorbs in every study run.
            unit: m/s
            type: number
            minimum: 100
            maximum: 20000
            default: 4191.0
          c_s_guess_m_s:
            description: >
              kind bpm: first-guess S speed of the calibration run; study runs keep
              its ratio to c_p (a P-wave test does not measure c_s).
            unit: m/s
            type: number
            minimum: 50
            maximum: 20000
            default: 2560.0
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

  resolution:
    description: >
      The resolution study (Sect. 2.10-2.13): how many particles per wavelength
      each packing needs (pipeline/rules/resolution.smk).
    type: object
    additionalProperties: false
    default: {}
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

  verification:
    description: >
      The absorbing top's reflection and the DDT fit on linear interfaces of known stiffness,
      in narrow columns of the rectangular packing (pipeline/verification_params.py); needs
      packings.rectangular.
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: Run the verification stage.
        type: boolean
        default: true
      stiffness_over_omega_Z:
        description: Imposed interface stiffnesses, as K / (omega Z) at 15 kHz (0.1 to 3 spans soft to stiff joints).
        unit: '1'
        type: array
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 100.0
        default: [0.1, 1.0, 3.0]

  rock_seeds:
    description: >
      The rock's realization scatter, on request only (`snakemake rock_seeds`;
      pipeline/rules/rock_seeds.smk, docs/genesis.md#realization-scatter): every kind bpm
      packing is built again with each of these seeds, its other keys unchanged, and given the
      uniaxial test of `uniaxial` and the resolution study's P runs (waves.frequencies_Hz).
    type: object
    additionalProperties: false
    default: {}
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

  uniaxial:
    description: >
      Uniaxial compression of every kind bpm packing (Sect. 2.3, Fig. 4;
      pipeline/rules/rock.smk, executable compress, mode uniaxial).
    type: object
    additionalProperties: false
    default: {}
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

  joint:
    description: 'Waves across the compressed joint (Sect. 2.8, 3-4; pipeline/rules/joint.smk):
      the joint''s own packing, compress mode joint, dynamic-inject mode joint per stress, extract-waves
      mode joint, fit-ddt, Figs. 16-21. Defaults in configs/paper.yaml.

      '
    type: object
    additionalProperties: false
    default: {}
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
        description: cut_joint parameters (kernels/include/bpm/build/joint.hpp, JointParams).
        type: object
        default:
          height_fraction: 0.5
          band_half_width_m: 0.0
          wall_gap_m: 0.00133
          deletion: fewest
          d_ki: 0.01
          d_kf: 1.0
          d_radius: 0.1
          friction: 0.5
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
      compression:
        description: 'Static schedule of compress mode joint (JointCompressParams keys); the wave stresses
          are added to its required_Pa.

          '
        type: object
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
            description: 'Equilibrium ratio at the required (wave) stresses, at most equilibrium_ratio:
              a tighter static state shortens the wave runs'' quiet transition (JointCompressParams).'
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
        description: Peak strip velocity (Eq. 10
        0.1 MPa / (rho c_p)).: null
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
        description: Static -> dynamic transition (TransitionSettings, kernels/include/bpm/scenarios/joint_dynamic.hpp).
        type: object
        default:
          mass_scale_start: 100.0
          stages: 5
          steps_per_stage: 400
          damping: 0.7
          decay_steps: 1000
          quiet_steps: 400
          quiet_fraction: 0.01
          max_rounds: 12
        additionalProperties: false
        properties:
          mass_scale_start:
            description: Mass factor at the start of the static-to-dynamic transition.
            unit: '1'
            type: number
            minimum: 1.0
            maximum: 1000000.0
            default: 100.0
          stages:
            description: Stages over which the mass factor returns to 1.
            unit: '1'
            type: integer
            minimum: 1
            maximum: 1000
            default: 5
          steps_per_stage:
            description: Damped steps per stage.
            unit: '1'
            type: integer
            minimum: 1
            maximum: 10000000
            default: 400
          damping:
            description: Local damping during the transition.
            unit: '1'
            type: number
            minimum: 0.0
            maximum: 0.99
            default: 0.7
          decay_steps:
            description: Steps over which the damping decays to zero.
            unit: '1'
            type: integer
            minimum: 0
            maximum: 10000000
            default: 1000
          quiet_steps:
            description: Undamped steps before the quiet check.
            unit: '1'
            type: integer
            minimum: 0
            maximum: 10000000
            default: 400
          quiet_fraction:
            description: Quiet when the RMS ball velocity is below this fraction of the pulse amplitude.
            unit: '1'
            type: number
            minimum: 1.0e-09
            maximum: 1.0
            default: 0.01
          max_rounds:
            description: Damped rounds tried before the run is refused.
            unit: '1'
            type: integer
            minimum: 1
            maximum: 1000
            default: 12
      window_pre_periods:
        description: Extraction window start before the expected peak
        in periods.: null
        unit: '1'
        type: number
        exclusiveMinimum: 0
        default: 0.9
        maximum: 100.0
      window_length_periods:
        description: Extraction window length
        in periods.: null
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

  roughness:
    description: >
      The roughness study (pipeline/rules/roughness.smk, docs/roughness_study.md), run by
      `snakemake roughness` and not part of the default target: self-affine joints of every
      Hurst exponent x upper offset x seed, and the paper's flat cut, each cut into the joint
      specimen (joint.width_m x joint.height_m), compressed through its own schedule (the
      joint.compression keys with n_increments below), probed for K_inc and crossed by P waves
      at joint.frequency_Hz at every joint.stresses_Pa. Limits that depend on joint.width_m are
      checked before any rule runs (pipeline/joint_profile_check.py).
    type: object
    additionalProperties: false
    default: {}
    properties:
      hurst:
        description: The Hurst exponents of the self-affine profiles, each in (0, 1).
        unit: '1'
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        default: [0.5, 0.7, 0.9]
      rms_height_m:
        description: The rms height of every profile about its mean line.
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 100.0
        default: 1.0e-3
      longest_wavelength_m:
        description: The longest wavelength of the profiles, at most joint.width_m.
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 100.0
        default: 0.09
      shortest_wavelength_m:
        description: The shortest wavelength of the profiles, at most longest_wavelength_m.
        unit: m
        type: number
        exclusiveMinimum: 0
        maximum: 100.0
        default: 0.006
      upper_offsets_m:
        description: Horizontal shifts of the upper half (0, a matched joint), each at most joint.width_m.
        unit: m
        type: array
        minItems: 1
        items: {type: number, minimum: -100.0, maximum: 100.0}
        default: [0.0, 0.002]
      seeds:
        description: The seeds of the profiles' random phases; they give the scatter.
        unit: '1'
        type: array
        minItems: 1
        items: {type: integer, minimum: 0, maximum: 9007199254740992}
        default: [1, 2, 3]
      n_increments:
        description: Geometrically spaced stresses of each joint's compression (the wave stresses are added).
        unit: '1'
        type: integer
        minimum: 3
        maximum: 10000
        default: 12
      required_balance_Pa:
        description: 'The column balance of every joint''s wave-stress states (joint.compression''s
          key of that name): 1 kPa released as a plane wave moves the balls at 1e3 / (rho c_p),
          about 9e-5 m/s, the quiet limit of the transition (docs/roughness_study.md#balanced-states-short-transitions).'
        unit: Pa
        type: number
        exclusiveMinimum: 0
        maximum: 10000000000.0
        default: 1000.0
      transition_steps_per_stage:
        description: joint.transition.steps_per_stage for the study's wave runs, which start from balanced states.
        unit: '1'
        type: integer
        minimum: 1
        maximum: 10000000
        default: 250
      transition_decay_steps:
        description: joint.transition.decay_steps for the study's wave runs.
        unit: '1'
        type: integer
        minimum: 0
        maximum: 10000000
        default: 1000
      frequency_series:
        description: 'Also run every joint at the frequencies of joint.frequency_series, at its stresses,
          from the states the main frequency''s runs settled (pipeline/rules/roughness_series.smk).'
        type: boolean
        default: true
