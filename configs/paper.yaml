# Full study of Resende et al. (2010), organised packings.
# Every key is described (meaning, unit, allowed range) in pipeline/schema/config.schema.yaml.
name: paper
bin_dir: build/bin

specimen:
  width_m: 0.09
  height_m: 0.6
  radius_m: 0.000665
  kn_N_per_m: 6.2e+10
  friction: 0.5
  # So strong that no bond ever breaks: the wave study is purely elastic.
  bond_normal_strength_N: 1.0e+30
  bond_shear_strength_N: 1.0e+30
  strip_depth_m: 1.0e-3

packings:
  rectangular:
    kind: rectangular
    ks_over_kn: 0.0
    rho_ball_kg_m3: 3438.0
  hexa_kn_ks:
    kind: hexagonal
    ks_over_kn: 1.0
    rho_ball_kg_m3: 2977.0
  hexa_kn_2.5ks:
    kind: hexagonal
    ks_over_kn: 0.4
    rho_ball_kg_m3: 2977.0
  # The unorganised BPM (Table 1). Its absorbing top needs a measured c_p: a calibration
  # run at resolution.calibration_frequency_Hz absorbs with the guesses below, and its
  # measured c_p then absorbs in every BPM study run. Genesis keys: kernels/include/bpm/build/genesis.hpp.
  bpm:
    kind: bpm
    # On: the paper's rock, by Potyondy & Cundall's genesis (docs/genesis.md): N from the
    # initial porosity at the nominal radii in the fixed 90 x 600 mm vessel, then one common
    # radius factor installs the isotropic stress. n0 = 0.087 gives the paper's 34,773 disks.
    # (genesis: vessel_servo with porosity: 0.143 regenerates the earlier rock.)
    enabled: true
    ks_over_kn: 0.4
    rho_ball_kg_m3: 3150.0
    genesis: radius_scaling
    radius_min_m: 0.0005
    radius_max_m: 0.00083
    initial_porosity: 0.087
    isotropic_stress_Pa: 1.0e+5
    # The one genesis parameter the paper does not give, and the one E, c_p and the
    # scattering loss follow (README, "The bond gap"): bonding pairs closer than 10 um
    # (1.5 % of the mean radius) gives 4.1 bonds per ball, and with it the paper's E, nu,
    # c_p and lambda/d together; 1 nm gives 3.67 bonds, E 37 GPa and c_p 3,590 m/s.
    # A gap bond carries the tension kn * gap from the start (locked-in forces of
    # 28 kN on average, against 3 kN at 1 nm).
    bond_gap_m: 1.0e-5
    floater_contacts: 3
    # The release must leave the rock at rest for the wave tests: at 1e-4 the residual
    # forces set the whole specimen drifting at up to 4 mm/s, a third of the pulse's
    # 8.8 mm/s; at 1e-7 no probe moves faster than 0.09 % of it before the wave arrives
    # (metric pre_arrival_motion), for about 24,000 more static steps.
    equilibrium_ratio: 1.0e-7
    seed: 1
    c_p_guess_m_s: 4191.0
    c_s_guess_m_s: 2560.0

# The rock's realization scatter, on request only: `pipeline/reproduce.sh paper rock_seeds`
# rebuilds the BPM with each seed and gives it the uniaxial test and the resolution study's P
# runs, in about 2.5 min (docs/genesis.md#realization-scatter).
rock_seeds:
  seeds: [2, 3, 4, 5]

# Uniaxial compression of the BPM (Sect. 2.3, Fig. 4).
uniaxial:
  stresses_Pa: [1.0e+7, 2.0e+7, 4.0e+7, 6.0e+7, 8.0e+7, 1.0e+8, 1.2e+8]
  # 1e-5: E within 0.05 % of its value at 1e-6 for 9 s (docs/static_solver.md#the-load-predictor)
  equilibrium_ratio: 1.0e-5
  damping: 0.7
  max_steps_per_increment: 100000

waves:
  frequencies_Hz: [5000, 10000, 20000, 30000, 40000, 80000, 120000, 150000, 200000]
  amplitude_m_s: 8.8e-3
  shift_periods: 1.5
  dt_s: 5.0e-8
  duration_height_factor: 1.3
  sections_m: [0.006, 0.18, 0.30, 0.42, 0.45]
  probes_per_section: 5
  record_every: 2
  speed_sections: [1, 3]
  reference_section: 0

resolution:
  calibration_frequency_Hz: 20000
  loss_threshold: 0.05
  figure_frequency_Hz: 10000

# Waves across the compressed joint (Sect. 3-4; pipeline/rules/joint.smk).
joint:
  # On: Figs. 6, 9, 10a and 16-21 at paper size (about 13 min of the main job on 2 cores).
  # The faces meet at 4 points at 0.5 MPa and 15 at 120 MPa; the report lists every check
  # (README, Status).
  enabled: true
  case: bpm
  width_m: 0.09
  # Taller than the paper's 0.6 m so the reflected wave's echo off the held bottom strip
  # arrives after the reflected window at 135 mm below the joint (joint.smk header).
  height_m: 0.8
  # band 0 and deletion fewest: only a smallest set of the balls of touching or bonded cross
  # pairs goes (the thinnest cut: 54 balls, where deleting the nearer ball of each pair takes 62
  # and leaves faces that meet at a quarter as many points)
  # The joint at 82 % of the height (656 mm): the frequency series' 8 kHz reflected window
  # (1.8 periods from 0.9 before the peak) must close before the echo off the held bottom strip,
  # which needs 2 h_reflected / c_p > 1.9 periods, h_reflected > 477 mm; here it is 521 mm
  # (22 us spare). The transmitted section is 138 mm above the joint, as the reflected one is
  # 135 mm below it.
  cut: {height_fraction: 0.82, band_half_width_m: 0.0, wall_gap_m: 1.33e-3, deletion: fewest,
        d_ki: 0.01, d_kf: 1.0, d_radius: 0.1, friction: 0.5}
  # The wave stresses' states are relaxed ten times tighter: it shortens their quiet transition
  # from 30,000 to 20,000 steps (measured at 120 MPa) for 5,600 static steps each. 30 log-spaced
  # increments (with the six wave stresses merged in) give the closure curve its tangent; the
  # gauge and the +-0.2 MPa incremental probes are docs/joint_static.md.
  compression: {stress_min_Pa: 5.0e+5, stress_max_Pa: 1.2e+8, n_increments: 30,
                equilibrium_ratio: 1.0e-4, required_equilibrium_ratio: 1.0e-5,
                max_steps_per_increment: 200000, damping: 0.7,
                gauge_half_length_m: 0.01, gauge_band_half_width_m: 1.0e-3,
                probe_stress_Pa: 2.0e+5, probe_equilibrium_ratio: 1.0e-5,
                probe_depth_m: 0.135}
  stresses_Pa: [1.0e+6, 5.0e+6, 1.75e+7, 2.5e+7, 8.0e+7, 1.2e+8]
  frequency_Hz: 15000
  # Fig. 21b: K_T and K_R against frequency, over K_inc (docs/joint_static.md)
  frequency_series: {stresses_Pa: [2.5e+7, 1.2e+8], frequencies_Hz: [8000, 15000, 30000, 60000]}
  amplitude_m_s: 8.8e-3
  shift_periods: 1.5
  # the record ends 0.95 transits after the pulse: 28 us after the transmitted window closes
  duration_height_factor: 0.95
  input_height_m: 0.006
  reflected_offset_m: 0.135
  top_offset_m: 0.006
  record_every: 2
  snapshot_half_band_m: 0.02
  c_p_m_s: 4191.0
  c_s_m_s: 2560.0
  # Sized for the 45k-ball specimen (measured at 120 MPa from a 1e-4 state): damping 0.3
  # settles in 30,000 steps where 0.7 takes 45,000, and a long mass ramp (100x over 10,000
  # steps) saves nothing, so the ramp is short (4x, 2x, 1x).
  transition: {mass_scale_start: 4.0, stages: 3, steps_per_stage: 500, damping: 0.3,
               decay_steps: 4000, quiet_steps: 1000, quiet_fraction: 0.01, max_rounds: 16}
  window_pre_periods: 0.9
  window_length_periods: 1.8
  taper: 0.05
  pad_factor: 8
  f_max_Hz: 60000
  band_fraction: 0.1
  # S waves at every wave stress: K_s beside the static shear probe (docs/joint_shear.md)
  shear_waves: {enabled: true}

# The roughness study (docs/roughness_study.md): `pipeline/reproduce.sh paper roughness`, not
# in the main job; about 28 min on 2 cores after it (README). Self-affine joints of rms height 1 mm between 6
# and 90 mm wavelengths (the profile's JRC 12.4, 14.4 and 16.5 from H 0.9, 0.7 and 0.5),
# matched and with the upper half shifted 2 mm, three seeds each, and the paper's flat cut;
# each cut into the joint specimen above.
roughness:
  hurst: [0.5, 0.7, 0.9]
  rms_height_m: 1.0e-3
  longest_wavelength_m: 0.09
  shortest_wavelength_m: 0.006
  upper_offsets_m: [0.0, 0.002]
  seeds: [1, 2, 3]
  n_increments: 12
  # Every joint's wave-stress states balanced to 1 kPa in every section (the plane wave a
  # released 1 kPa sends has the transition's quiet velocity, 9e-5 m/s), so that one short
  # damped round settles them: 250 steps a mass stage and 1,000 of decay instead of the joint
  # chain's 500 and 4,000 (docs/roughness_study.md#balanced-states-short-transitions)
  required_balance_Pa: 1000.0
  transition_steps_per_stage: 250
  transition_decay_steps: 1000
  # and at 8, 30 and 60 kHz at 25 and 120 MPa (joint.frequency_series)
  frequency_series: true

# Absorbing top and DDT on linear interfaces of known K (pipeline/rules/verification.smk):
# narrow columns of the rectangular packing, about a minute on one core.
verification:
  enabled: true
  stiffness_over_omega_Z: [0.1, 1.0, 3.0]
