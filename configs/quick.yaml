# Small, fast slice of the paper study (a few minutes on 2 cores), used by the
# pipeline test. Only the keys that differ from configs/paper.yaml are given;
# Snakemake merges them over the paper defaults.
name: quick

specimen:
  width_m: 0.03
  height_m: 0.2

waves:
  frequencies_Hz: [10000, 20000]
  # The paper's sections scaled by one third, so the speed is still measured
  # between sections 1 and 3 well away from both boundaries.
  sections_m: [0.004, 0.06, 0.10, 0.14, 0.15]
