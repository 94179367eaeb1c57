// The small jointed specimen's compression and wave-run parameters, shared by
// the joint wave-run tests (test_joint_dynamic.cpp, test_joint_shared_reference.cpp).
#pragma once
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"

namespace bpm::test {

// One normal compression increment to `stress` (Pa), relaxed to 1e-4.
inline JointCompressParams joint_compression(double stress) {
  JointCompressParams c;
  c.stresses = {stress};
  c.relax.ratio = 1e-4;
  c.relax.max_steps = 200000;
  c.relax.damping = 0.7;
  return c;
}

// A 200 kHz P pulse across a specimen 15 mm wide at 5 MPa, recorded `duration_s`
// (as the parameters file of dynamic-inject's joint mode).
inline json small_joint_inject_json(double duration_s = 30e-6) {
  return {
      {"mode", "joint"}, {"stress_Pa", 5e6}, {"frequency_Hz", 200e3}, {"amplitude_m_s", 8.8e-3},
      {"shift_periods", 1.5}, {"dt_s", 5e-8}, {"duration_s", duration_s},
      {"input_height_m", 0.002}, {"reflected_offset_m", 0.008}, {"top_offset_m", 0.002},
      {"probes_per_section", 3}, {"absorb_cp_m_s", 4000.0}, {"absorb_cs_m_s", 2400.0},
      {"record_every", 1}, {"snapshot_half_band_m", 0.003},
      {"transition", {{"mass_scale_start", 100.0}, {"stages", 5}, {"steps_per_stage", 300},
                      {"damping", 0.7}, {"decay_steps", 600}, {"quiet_steps", 300},
                      {"quiet_fraction", 0.01}, {"max_rounds", 4}}}};
}
inline JointInjectParams small_joint_inject_params(double duration_s = 30e-6) {
  return JointInjectParams::from_json(small_joint_inject_json(duration_s));
}

}  // namespace bpm::test
