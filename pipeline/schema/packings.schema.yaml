# The config's `packings` section, referenced from config.schema.yaml (where its default
# is; see the layout note at the top of config.schema.yaml).
description: >
  Packings to study, keyed by case name (used in result paths).
  Each gives its lattice kind, shear/normal stiffness ratio and disk density.
type: object
minProperties: 1
additionalProperties: false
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
