// dynamic-inject's joint mode as one call (bpm/scenarios/joint_inject_job.hpp): once
// the run has written a file, a later failure leaves none of its files.
#include <gtest/gtest.h>

#include "bpm/build/genesis.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/joint_inject_job.hpp"
#include "io_test_helpers.hpp"
#include "joint_run_helpers.hpp"
#include "physics_helpers.hpp"

namespace {

const double kStress = bpm::test::small_joint_inject_params().stress;

bpm::Model jointed(const bpm::Model& rock) {
  bpm::Model m = rock;
  const bpm::json jp = {{"height_fraction", 0.5}, {"band_half_width_m", 0.6e-3},
                        {"wall_gap_m", 1.33e-3},  {"deletion", "nearer"},
                        {"d_ki", 0.01},           {"d_kf", 1.0},
                        {"d_radius", 0.1},        {"friction", 0.5}};
  bpm::cut_joint(m, bpm::JointParams::from_json(jp, m));
  bpm::compress_normal(m, bpm::test::joint_compression(kStress));
  return m;
}

}  // namespace

// The reference traces cannot be written (their directory does not exist):
// by then the run has written both settled states and the joint's traces,
// and takes all of them back.
TEST(JointInjectJob, AFailedWriteTakesBackEveryFileOfTheRun) {
  const bpm::Model rock = bpm::test::small_bpm(0.015, 0.045, 5);
  bpm::Model intact = rock;
  bpm::compress_normal(intact, bpm::test::joint_compression(kStress));
  io_test::TempDir dir;
  const auto at = [&](const char* name) { return (dir.path / name).string(); };
  bpm::save_state(at("joint.bin"), jointed(rock));
  bpm::save_state(at("intact.bin"), intact);

  bpm::JointInjectFiles f;
  f.state = at("joint.bin");
  f.reference_state = at("intact.bin");
  f.traces = at("t.trace");
  f.reference_traces = (dir.path / "missing" / "r.trace").string();
  f.snapshots = at("snapshots.json");
  f.summary = at("summary.json");
  f.settled_joint = at("settled.bin");
  f.settled_reference = at("settled_reference.bin");
  try {
    bpm::run_joint_inject_job(bpm::test::small_joint_inject_json(20e-6), f);
    ADD_FAILURE() << "the run did not fail";
  } catch (const bpm::InputError& e) {  // the write, after both runs
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
  for (const auto* name : {"t.trace", "snapshots.json", "summary.json", "settled.bin",
                           "settled_reference.bin"})
    EXPECT_FALSE(std::filesystem::exists(at(name))) << name << " was left behind";
  EXPECT_TRUE(std::filesystem::exists(at("joint.bin")));  // the inputs stay
  EXPECT_TRUE(std::filesystem::exists(at("intact.bin")));
}
