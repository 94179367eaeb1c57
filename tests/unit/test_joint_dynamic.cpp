// Static -> dynamic transition and wave injection across a compressed joint
// (Resende et al. 2010, Sect. 2.8, 3.2): a small BPM, jointed and compressed,
// is brought to rest at the real masses, dt = 5e-8 s and no damping; a pulse
// injected at the bottom crosses the joint, and the joint run and its intact
// reference give traces that extract-waves' joint mode accepts.
#include <gtest/gtest.h>

#include <cmath>

#include "bpm/build/genesis.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/analysis/signal.hpp"
#include "bpm/scenarios/wave.hpp"
#include "io_test_helpers.hpp"
#include "joint_run_helpers.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::Model small_rock() { return bpm::test::small_bpm(0.015, 0.045, 5); }

bpm::JointCompressParams compression(double stress) { return bpm::test::joint_compression(stress); }

bpm::JointInjectParams inject_params() { return bpm::test::small_joint_inject_params(); }

void cut(bpm::Model& rock) {
  const bpm::json jp = {{"height_fraction", 0.5}, {"band_half_width_m", 0.6e-3},
                        {"wall_gap_m", 1.33e-3}, {"deletion", "nearer"}, {"d_ki", 0.01},
                        {"d_kf", 1.0}, {"d_radius", 0.1}, {"friction", 0.5}};
  bpm::cut_joint(rock, bpm::JointParams::from_json(jp, rock));
}

// The jointed small rock compressed to the runs' stress.
bpm::Model compressed_joint() {
  auto rock = small_rock();
  cut(rock);
  bpm::compress_normal(rock, compression(inject_params().stress));
  return rock;
}

struct Runs {
  bpm::JointInjectResult joint, reference;
  double joint_height;
  std::string settled_state;  // the joint run's state as its transition left it
};

// One genesis and both runs, shared by the tests (genesis dominates the cost).
const Runs& runs() {
  static const Runs r = [] {
    auto rock = small_rock();
    auto intact = rock;
    cut(rock);
    const auto p = inject_params();
    bpm::compress_normal(rock, compression(p.stress));
    bpm::compress_normal(intact, compression(p.stress));
    Runs out;
    out.joint_height = bpm::joint_line_height(rock);
    const auto probes = bpm::joint_probe_positions(rock, p);
    static const io_test::TempDir dir;  // lives as long as the runs
    out.settled_state = dir / "settled.bin";
    out.joint = bpm::run_joint_inject(rock, p, probes, {}, {10e-6}, false,
                                      {false, out.settled_state});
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
  // The state the injection starts from, read back from the file the run
  // wrote: its RMS ball speed, summed here, is the one the transition
  // reported, and below 1 % of the pulse amplitude (quiet_fraction).
  const auto settled = bpm::load_state(r.settled_state);
  const auto& q = settled.particles;
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) sum += q.vx[i] * q.vx[i] + q.vy[i] * q.vy[i];
  const double rms = std::sqrt(sum / static_cast<double>(q.size()));
  EXPECT_NEAR(rms, r.joint.transition.rms_velocity, 1e-12 * rms);
  EXPECT_LT(rms, 0.01 * 8.8e-3) << "RMS ball speed before the injection";
  EXPECT_GT(rms, 0.0);  // the real masses at dt: never exactly at rest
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
  // This specimen is too short for clean windows: the bottom's echo reaches
  // the reflected section inside its window. Refused, unless kept on request.
  EXPECT_THROW(bpm::extract_joint_waves(t, r.reference.traces, wp), bpm::SimulationError);
  wp.allow_window_overlap = true;
  const auto w = bpm::extract_joint_waves(t, r.reference.traces, wp);
  EXPECT_FALSE(w.frequency.empty());
  EXPECT_FALSE(w.diagnostics["warnings"].empty());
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

// A run from a settled state (docs/joint_shear.md#one-transition-per-state)
// records what the run that settled it recorded: the same model, boundaries
// and steps, with only the contact list rebuilt, so the force sums run in
// another order. The rock's frictional contacts and bonds amplify that
// round-off: measured, the traces part from 1e-16 of the amplitude at step 50
// to 4e-8 over the 600 steps, in the intact rock as in the jointed one.
// Allowed: 1e-6 of the amplitude, 100 times below the 1e-4 to which the report
// gives T and R.
TEST(JointDynamic, ARunFromTheSettledStateRecordsTheSameWave) {
  auto rock = compressed_joint();
  const auto p = inject_params();
  const auto probes = bpm::joint_probe_positions(rock, p);
  io_test::TempDir dir;
  auto first = rock;
  const auto a = bpm::run_joint_inject(first, p, probes, {}, {}, false, {false, dir / "s.bin"});
  auto settled = bpm::load_state(dir / "s.bin");
  const auto b = bpm::run_joint_inject(settled, p, probes, {}, {}, false, {true, ""});
  EXPECT_TRUE(b.transition.reused);
  EXPECT_EQ(b.transition.steps, a.transition.steps);
  EXPECT_EQ(b.transition.rms_velocity, a.transition.rms_velocity);
  ASSERT_EQ(a.traces.data.size(), b.traces.data.size());
  double worst = 0.0;
  for (std::size_t c = 0; c < a.traces.data.size(); ++c)
    worst = std::max(worst, bpm::test::max_abs_difference(a.traces.data[c], b.traces.data[c]));
  EXPECT_LT(worst, 1e-6 * p.amplitude);
  // a state that did not come from a transition is refused, and so is a settled
  // state asked to stand for another stress (its transition would differ)
  EXPECT_THROW(bpm::run_joint_inject(rock, p, probes, {}, {}, false, {true, ""}), bpm::InputError);
  auto other = p;
  other.stress *= 2;
  auto again = bpm::load_state(dir / "s.bin");
  try {
    bpm::run_joint_inject(again, other, probes, {}, {}, false, {true, ""});
    ADD_FAILURE() << "a settled state of another stress was accepted";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'stress_Pa' = 10000000"), std::string::npos)
        << e.what();
  }
}

// The S run across the joint: the platen drives vx, the sides are free in x
// (docs/joint_shear.md#the-sides), so the input section moves along x with
// the pulse, which reaches the top section later, weaker across the joint
// than through the intact rock, and slower than the P pulse: in an isotropic
// 2D solid with lambda >= 0, c_s / c_p = sqrt(mu / (lambda + 2 mu)) < 0.71
// (the hexagonal lattice's long-wave value at ks = 0.4 kn is 0.64).
TEST(JointDynamic, AnSWaveCrossesTheJointAlongX) {
  auto rock = compressed_joint();
  auto intact = small_rock();
  bpm::compress_normal(intact, compression(inject_params().stress));
  bpm::JointInjectParams p = inject_params();
  p.polarization = bpm::Polarization::S;
  p.duration = 40e-6;
  const auto probes = bpm::joint_probe_positions(rock, p);
  const auto joint = bpm::run_joint_inject(rock, p, probes, {}, {}, false).traces;
  const auto ref = bpm::run_joint_inject(intact, p, probes, {}, {}, false).traces;
  EXPECT_EQ(joint.meta.value("polarization", ""), "S");
  EXPECT_EQ(joint.names.back(), "input_vx");
  auto peak = [](const bpm::Traces& t, std::size_t k, const char* c) {
    return bpm::find_peak(bpm::section_average(t, k, c), t.t0, t.dt);
  };
  const auto in = peak(ref, 0, "vx"), top = peak(ref, 2, "vx");
  EXPECT_NEAR(in.amplitude, p.amplitude, 0.3 * p.amplitude);  // as for P, above
  EXPECT_LT(peak(joint, 2, "vx").amplitude, top.amplitude);
  // speeds between the same probe sections, P from the shared runs' reference
  const auto& pt = runs().reference.traces;
  const double c_ratio = (peak(pt, 2, "vy").time - peak(pt, 0, "vy").time) / (top.time - in.time);
  EXPECT_GT(c_ratio, 0.0);
  EXPECT_LT(c_ratio, 0.71);
}

// Sections the specimen cannot hold are refused as parameter errors naming
// the key, its value and the bound this joint sets (from its own geometry).
TEST(JointDynamic, SectionsOutsideTheSpecimenAreRefused) {
  auto rock = small_rock();
  cut(rock);
  const double hj = bpm::joint_line_height(rock);
  const double height = bpm::bounding_box(rock.particles).height();
  auto expect_refused = [&](const bpm::JointInjectParams& p, const std::string& key, double bound) {
    try {
      bpm::joint_probe_positions(rock, p);
      ADD_FAILURE() << key << " was accepted";
    } catch (const bpm::ParamError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("parameter '" + key + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("allowed below " + bpm::number_text(bound)), std::string::npos) << what;
    }
  };
  auto low = inject_params();
  low.reflected_offset = hj - low.input_height + 1e-4;  // the reflected section under the input one
  expect_refused(low, "reflected_offset_m", hj - low.input_height);
  auto high = inject_params();
  high.top_offset = height - hj + 1e-4;  // the transmitted section under the joint
  expect_refused(high, "top_offset_m", height - hj);
  EXPECT_NO_THROW(bpm::joint_probe_positions(rock, inject_params()));
}

// A step above the critical one is refused naming the key the user wrote,
// dt_s, and its value, not the transition's mass-scaled step.
TEST(JointDynamic, ATimestepAboveCriticalNamesTheKey) {
  auto rock = compressed_joint();
  auto p = inject_params();
  p.dt = 1e-6;  // the small rock's critical step is near 6e-8 s
  const auto probes = bpm::joint_probe_positions(rock, p);
  try {
    bpm::run_joint_inject(rock, p, probes, {}, {}, false);
    ADD_FAILURE() << "dt = 1e-6 s was accepted";
  } catch (const bpm::ParamError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("parameter 'dt_s' = 1e-06 s exceeds the critical timestep"), std::string::npos)
        << m;
    EXPECT_NE(m.find("(allowed range (0, "), std::string::npos) << m;
  }
}
