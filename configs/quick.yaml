# Small, fast slice of the paper study (a few minutes on 2 cores), used by the
# pipeline test. Only the keys that differ from configs/paper.yaml are given;
# Snakemake merges them over the paper defaults.
name: quick

specimen:
  width_m: 0.03
  height_m: 0.2

# The BPM is the paper's rock (its genesis keys) in this small specimen: about 3,900 disks,
# built in seconds. It runs the whole BPM branch: the calibration, the six wave runs, the
# uniaxial test, and (at the joint's size) the joint chain below.

# The realization scatter (`snakemake rock_seeds`, the pipeline test): one more rock.
rock_seeds:
  seeds: [2]

# Three stresses of the paper's seven: the test shows E and nu are measured, not their value.
uniaxial:
  stresses_Pa: [2.0e+7, 6.0e+7, 1.2e+8]

waves:
  # Same disks as the paper, a third of the path (146 mm from section 1 to 5): the 5 % loss
  # then falls at shorter wavelengths, so the frequencies reach higher (lambda/d from
  # 180-240 at 20 kHz down to 12-16 at 300 kHz) to bracket it for every packing.
  frequencies_Hz: [20000, 40000, 80000, 160000, 200000, 300000]
  # The paper's sections scaled by one third, so the speed is still measured
  # between sections 1 and 3 well away from both boundaries.
  sections_m: [0.004, 0.06, 0.10, 0.14, 0.15]

# Waves across the joint, small: a 20 x 120 mm specimen, two stresses, a 120 kHz pulse
# (wavelength about 35 mm, 25 disks), the reflected section 15 mm below the joint. Each
# window (1.8 periods, 15 us) then ends before its next arrival, as extract-waves requires:
# the bottom's echo reaches the reflected section 22 us after the reflected wave.
joint:
  enabled: true
  width_m: 0.02
  height_m: 0.12
  cut: {height_fraction: 0.5}  # the paper's 0.82 leaves too little above the joint here
  compression: {stress_min_Pa: 1.0e+6, stress_max_Pa: 2.5e+7, n_increments: 4,
                equilibrium_ratio: 1.0e-4, max_steps_per_increment: 200000, damping: 0.7,
                probe_depth_m: 0.03}
  stresses_Pa: [5.0e+6, 2.5e+7]
  frequency_Hz: 120000
  frequency_series: {stresses_Pa: [2.5e+7], frequencies_Hz: [120000, 200000]}
  input_height_m: 0.003
  reflected_offset_m: 0.015
  top_offset_m: 0.003
  snapshot_half_band_m: 0.006
  f_max_Hz: 480000

# The roughness study at the quick joint's size (`snakemake roughness`, the pipeline test):
# two Hurst exponents, matched and shifted by half a ball diameter, two seeds.
roughness:
  hurst: [0.5, 0.9]
  rms_height_m: 3.0e-4
  longest_wavelength_m: 0.02
  shortest_wavelength_m: 0.004
  upper_offsets_m: [0.0, 0.0007]
  seeds: [1, 2]
  n_increments: 4
  frequency_series: true
