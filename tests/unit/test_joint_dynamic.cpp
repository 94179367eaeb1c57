// Static -> dynamic transition and wave injection across a compressed joint
// (Resende et al. 2010, Sect. 2.8, 3.2): a small BPM, jointed and compressed,
// is brought to rest at the real masses, dt = 5e-8 s and no damping; a pulse
// injected at the bottom crosses the joint, and the joint run and its intact
// reference give traces that extract-waves' joint mode accepts.
#include <gtest/gtest.h>

#include <cmath>

#include "bpm/genesis.hpp"
#include "bpm/joint.hpp"
#include "bpm/joint_compress.hpp"
#include "bpm/joint_dynamic.hpp"
#include "bpm/joint_waves.hpp"
#include "bpm/signal.hpp"
#include "bpm/wave.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::Model small_rock() { return bpm::test::small_bpm(0.015, 0.045, 5); }

bpm::JointCompressParams compression(double stress) {
  bpm::JointCompressParams c;
  c.stresses = {stress};
  c.relax.ratio = 1e-4;
  c.relax.max_steps = 200000;
  c.relax.damping = 0.7;
  return c;
}

bpm::JointInjectParams inject_params() {
  const bpm::json j = {
      {"mode", "joint"}, {"stress_Pa", 5e6}, {"frequency_Hz", 200e3}, {"amplitude_m_s", 8.8e-3},
      {"shift_periods", 1.5}, {"dt_s", 5e-8}, {"duration_s", 30e-6}, {"input_height_m", 0.002},
      {"reflected_offset_m", 0.008}, {"top_offset_m", 0.002}, {"probes_per_section", 3},
      {"absorb_cp_m_s", 4000.0}, {"absorb_cs_m_s", 2400.0}, {"record_every", 1},
      {"snapshot_half_band_m", 0.003},
      {"transition", {{"mass_scale_start", 100.0}, {"stages", 5}, {"steps_per_stage", 300},
                      {"damping", 0.7}, {"decay_steps", 600}, {"quiet_steps", 300},
                      {"quiet_fraction", 0.01}, {"max_rounds", 4}}}};
  return bpm::JointInjectParams::from_json(j);
}

struct Runs {
  bpm::JointInjectResult joint, reference;
  double joint_height;
};

// One genesis and both runs, shared by the tests (genesis dominates the cost).
const Runs& runs() {
  static const Runs r = [] {
    auto rock = small_rock();
    auto intact = rock;
    const bpm::json jp = {{"height_fraction", 0.5}, {"band_half_width_m", 0.6e-3},
                          {"wall_gap_m", 1.33e-3}, {"deletion", "nearer"}, {"d_ki", 0.01},
                          {"d_kf", 1.0}, {"d_radius", 0.1}, {"friction", 0.5}};
    bpm::cut_joint(rock, bpm::JointParams::from_json(jp, rock));
    const auto p = inject_params();
    bpm::compress_normal(rock, compression(p.stress));
    bpm::compress_normal(intact, compression(p.stress));
    Runs out;
    out.joint_height = bpm::joint_line_height(rock);
    const auto probes = bpm::joint_probe_positions(rock, p);
    out.joint = bpm::run_joint_inject(rock, p, probes, {}, {10e-6}, false);
    std::vector<double> heights;
    for (const auto& s : out.joint.traces.meta["sections"]) heights.push_back(s["probe_height_m"]);
    out.reference = bpm::run_joint_inject(intact, p, probes, heights, {}, false);
    return out;
  }();
  return r;
}

}  // namespace

TEST(JointDynamic, TransitionLeavesTheModelQuiet) {
  const auto& r = runs();
  for (const auto* t : {&r.joint.transition, &r.reference.transition}) {
    // the transition's own criterion (quiet_fraction 0.01 of the pulse amplitude)
    EXPECT_LT(t->rms_velocity, 0.01 * 8.8e-3) << "RMS velocity before injection";
    EXPECT_GE(t->rounds, 1);
    EXPECT_EQ(t->rms_history.back(), t->rms_velocity);
  }
  // Same balls (ids); the jointed specimen's upper half has sunk by the closure of
  // the cut band's aperture (a fraction of a ball), so positions differ by that.
  // the sinking is the cut band's aperture, under a ball diameter (1.0-1.66 mm)
  EXPECT_LT(r.reference.traces.meta["probe_match_max_m"].get<double>(), 1e-3)
      << "the reference probes sit where the joint run's do";
}

TEST(JointDynamic, PulseCrossesTheJointAndExtractionAcceptsTheTraces) {
  const auto& r = runs();
  const auto& t = r.joint.traces;
  ASSERT_EQ(bpm::section_count(t), 3u);
  const auto input = bpm::section_average(t, 0, "vy");
  const auto top = bpm::section_average(r.reference.traces, 2, "vy");
  const auto top_j = bpm::section_average(t, 2, "vy");
  const auto pin = bpm::find_peak(input, t.t0, t.dt), ptop = bpm::find_peak(top, t.t0, t.dt);
  const auto pj = bpm::find_peak(top_j, t.t0, t.dt);
  // 2 mm above the strip in a BPM 15 mm wide, the section average of 3 probes
  // carries the strip's pulse with the scatter of a disordered packing at
  // 200 kHz (lambda/d ~ 15): a check that it is the input, not a measure of it
  EXPECT_NEAR(pin.amplitude, 8.8e-3, 0.3 * 8.8e-3) << "input section follows the strip";
  EXPECT_GT(ptop.time, pin.time) << "the pulse travels up";
  EXPECT_LT(std::abs(pj.amplitude), std::abs(ptop.amplitude))
      << "the joint transmits less than the intact rock";
  ASSERT_EQ(r.joint.snapshots.size(), 1u);
  EXPECT_GT(r.joint.snapshots[0]["vy_m_s"].size(), 0u);

  bpm::JointWaveParams wp;
  wp.input_section = 0;
  wp.reflected_section = 1;
  wp.transmitted_section = 2;
  wp.joint_height = r.joint_height;
  wp.c_p = 4000.0;
  wp.window_pre = 5e-6;
  wp.window_length = 10e-6;
  wp.taper = 0.05;
  wp.pad_factor = 4;
  wp.f_max = 1e6;
  const auto w = bpm::extract_joint_waves(t, r.reference.traces, wp);
  EXPECT_FALSE(w.frequency.empty());
}

TEST(JointDynamic, ARestlessModelIsRefused) {
  auto rock = small_rock();
  bpm::compress_normal(rock, compression(5e6));
  auto p = inject_params();
  p.transition.quiet_fraction = 1e-12;  // unreachable
  p.transition.max_rounds = 1;
  const double h = bpm::bounding_box(rock.particles).height();
  bpm::ProbePositions probes;
  probes.heights = {0.002, 0.5 * h, h - 0.002};
  const auto pr = bpm::choose_probes(rock, probes.heights, 1);
  for (const auto& row : pr.balls) {
    probes.x.push_back(std::vector<double>{rock.particles.x[row[0]]});
    probes.y.push_back(std::vector<double>{rock.particles.y[row[0]]});
  }
  EXPECT_THROW(bpm::run_joint_inject(rock, p, probes, {}, {}, false), bpm::SimulationError);
}

TEST(JointDynamic, ParametersAreChecked) {
  auto j = bpm::json{{"mode", "joint"}};
  EXPECT_THROW(bpm::JointInjectParams::from_json(j), bpm::InputError);
}
