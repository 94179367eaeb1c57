// Uniaxial compression of a small BPM specimen: linear, E and nu in a sane
// band, equilibrium reached, and bad parameters refused.
#include <gtest/gtest.h>

#include "bpm/genesis.hpp"
#include "bpm/uniaxial.hpp"
#include "physics_helpers.hpp"

namespace {
bpm::Model small_specimen() { return bpm::test::small_bpm(0.012, 0.02, 3); }
}  // namespace

TEST(Uniaxial, SmallSpecimenIsLinearElastic) {
  auto m = small_specimen();
  const auto p = bpm::UniaxialParams::from_json(
      {{"mode", "uniaxial"}, {"stresses_Pa", {2e7, 6e7, 1.2e8}}, {"equilibrium_ratio", 1e-4},
       {"damping", 0.7}, {"max_steps_per_increment", 50000}});
  const auto r = bpm::run_uniaxial(m, p);
  for (const auto& row : r["curve"]) EXPECT_TRUE(row["converged"].get<bool>());
  const double e = r["E_tangent_mean_Pa"].get<double>();
  EXPECT_GT(e, 20e9);
  EXPECT_LT(e, 80e9);
  // contact bonds and no breakage: nearly linear
  EXPECT_LT(r["E_tangent_sd_Pa"].get<double>(), 0.05 * e);
  const double nu = r["nu_mean"].get<double>();
  EXPECT_GT(nu, 0.05);
  EXPECT_LT(nu, 0.4);
  // the strain grows with the stress, in proportion
  const auto& c = r["curve"];
  EXPECT_NEAR(c[2]["strain_y"].get<double>() / c[0]["strain_y"].get<double>(), 6.0, 0.3);
}

TEST(Uniaxial, RefusesDecreasingStresses) {
  try {
    bpm::UniaxialParams::from_json({{"mode", "uniaxial"}, {"stresses_Pa", {2e7, 1e7}},
                                    {"equilibrium_ratio", 1e-4}, {"damping", 0.7},
                                    {"max_steps_per_increment", 1000}});
    FAIL() << "decreasing stresses accepted";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stresses_Pa"), std::string::npos) << e.what();
  }
}
