// Uniaxial compression of a small BPM specimen: linear, E and nu in a sane
// band, equilibrium reached, and bad parameters refused.
#include <gtest/gtest.h>

#include "bpm/genesis.hpp"
#include "bpm/uniaxial.hpp"

namespace {
bpm::Model small_specimen() {
  const bpm::json j = {{"kind", "bpm"}, {"width_m", 0.012}, {"height_m", 0.02},
                       {"radius_min_m", 0.5e-3}, {"radius_max_m", 0.83e-3}, {"porosity", 0.143},
                       {"rho_ball_kg_m3", 3150.0}, {"kn_N_per_m", 6.2e10}, {"ks_N_per_m", 2.48e10},
                       {"friction", 0.5}, {"bond_normal_strength_N", 1e30},
                       {"bond_shear_strength_N", 1e30}, {"isotropic_stress_Pa", 1e5},
                       {"bond_gap_m", 1e-9}, {"floater_contacts", 3}, {"strip_depth_m", 1e-3},
                       {"equilibrium_ratio", 1e-4}, {"seed", 3}};
  return bpm::build_bpm(bpm::GenesisParams::from_json(j));
}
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
