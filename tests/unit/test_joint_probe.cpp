// The incremental probe on a block around the joint gives the K_inc of the
// whole specimen (docs/joint_static.md, "The probe block"): the same relaxed
// states, jointed and intact, probed both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bpm/build/genesis.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::json joint_params() {
  return {{"height_fraction", 0.5}, {"band_half_width_m", 0.0}, {"wall_gap_m", 1.33e-3},
          {"deletion", "nearer"},   {"d_ki", 0.01},             {"d_kf", 1.0},
          {"d_radius", 0.1},        {"friction", 0.5}};
}

bpm::JointCompressParams compression(double half_height) {
  return bpm::JointCompressParams::from_json(
      {{"stress_min_Pa", 1e6}, {"stress_max_Pa", 5e6}, {"n_increments", 2},
       {"required_Pa", {5e6}}, {"equilibrium_ratio", 1e-4}, {"required_equilibrium_ratio", 1e-5},
       {"max_steps_per_increment", 200000}, {"damping", 0.7}, {"gauge_half_length_m", 5e-3},
       {"gauge_band_half_width_m", 1e-3}, {"probe_stress_Pa", 2e5},
       {"probe_equilibrium_ratio", 1e-6}, {"probe_depth_m", half_height}});
}

// K_inc = 2 dsigma / (intact gauge step - jointed gauge step)
double k_inc(const bpm::ProbePoint& joint, const bpm::ProbePoint& intact) {
  const double step = (intact.gauge_plus - intact.gauge_minus) - (joint.gauge_plus - joint.gauge_minus);
  return 2.0 * joint.delta / step;
}

}  // namespace

// The cut's effect decays with its depth below the joint over about the
// specimen's width (Saint-Venant). Measured at 5 MPa, block against whole
// specimen: +7.4 % and +2.6 % at depths of 0.5 and 0.75 widths (40 mm wide),
// +1.1 % and +0.1 % at 1 and 1.5 widths (20 mm wide), about
// exp(-4 depth / width); the paper study cuts 1.5 widths below its joint.
TEST(JointProbe, CutBelowTheJointGivesTheSpecimensKinc) {
  const double width = 0.02;
  bpm::Model rock = bpm::test::small_bpm(width, 0.1, 5);
  bpm::Model joint = rock;
  const double joint_y =
      bpm::cut_joint(joint, bpm::JointParams::from_json(joint_params(), joint)).at("joint_y_m");
  const auto whole = compression(0.0);
  bpm::add_gauge_bands(joint, joint_y, whole);
  bpm::add_gauge_bands(rock, joint_y, whole);
  bpm::compress_normal(joint, whole);
  bpm::compress_normal(rock, whole);
  const double stress = 5e6;
  const double k_whole = k_inc(bpm::probe_increment(joint, stress, whole),
                               bpm::probe_increment(rock, stress, whole));
  ASSERT_GT(k_whole, 0.0);
  for (const double widths : {1.5, 0.5}) {
    const auto cut = compression(widths * width);
    const auto joint_probe = bpm::probe_increment(joint, stress, cut);
    const double k_block = k_inc(joint_probe, bpm::probe_increment(rock, stress, cut));
    EXPECT_LT(joint_probe.balls, joint.particles.size());
    std::printf("K_inc at 5 MPa, cut %.2g widths below the joint: %.5g GPa/m on %zu balls, "
                "whole %.5g GPa/m on %zu\n", widths, k_block / 1e9, joint_probe.balls,
                k_whole / 1e9, joint.particles.size());
    if (widths > 1.0)
      // budget: the cut's effect, 0.12 % by the decay above, and the equilibrium
      // noise of the four probes (their change on halving the ratio, 1e-3)
      EXPECT_NEAR(k_block / k_whole, 1.0, 5e-3);
    else  // the measure can tell a cut too close to the joint
      EXPECT_GT(std::abs(k_block / k_whole - 1.0), 1e-2);
  }
}

// Without the shear probe (key shear_probe: false) the normal probe is the
// same computation: the same gauge lengths to the bit, and no shear steps.
TEST(JointProbe, ShearProbeOffLeavesTheNormalProbeAsItIs) {
  bpm::Model joint = bpm::test::small_bpm(0.02, 0.1, 5);
  const double joint_y =
      bpm::cut_joint(joint, bpm::JointParams::from_json(joint_params(), joint)).at("joint_y_m");
  auto with_shear = compression(0.03);
  bpm::add_gauge_bands(joint, joint_y, with_shear);
  bpm::compress_normal(joint, with_shear);
  auto without = with_shear;
  without.shear_probe = false;
  const auto a = bpm::probe_increment(joint, 5e6, with_shear);
  const auto b = bpm::probe_increment(joint, 5e6, without);
  EXPECT_GT(a.shear_steps, 0);
  EXPECT_TRUE(a.sheared);
  EXPECT_EQ(b.shear_steps, 0);
  EXPECT_FALSE(b.sheared);
  EXPECT_EQ(a.gauge_plus, b.gauge_plus);
  EXPECT_EQ(a.gauge_minus, b.gauge_minus);
  EXPECT_EQ(a.gauge_plus_half, b.gauge_plus_half);
  EXPECT_EQ(a.gauge_minus_half, b.gauge_minus_half);
  EXPECT_EQ(a.steps, b.steps);
}
