// Uniaxial compression of a small BPM specimen: linear, E and nu in a sane
// band, equilibrium reached, and bad parameters refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bpm/build/genesis.hpp"
#include "bpm/scenarios/uniaxial.hpp"
#include "physics_helpers.hpp"

namespace {
bpm::Model small_specimen() { return bpm::test::small_bpm(0.012, 0.02, 3); }
bpm::UniaxialParams uniaxial_params() {
  return bpm::UniaxialParams::from_json(
      {{"mode", "uniaxial"}, {"stresses_Pa", {2e7, 6e7, 1.2e8}}, {"equilibrium_ratio", 1e-4},
       {"damping", 0.7}, {"max_steps_per_increment", 50000}});
}
}  // namespace

TEST(Uniaxial, SmallSpecimenIsLinearElastic) {
  auto m = small_specimen();
  const auto r = bpm::run_uniaxial(m, uniaxial_params());
  for (const auto& row : r["curve"]) EXPECT_TRUE(row["converged"].get<bool>());
  const double e = r["E_tangent_mean_Pa"].get<double>();
  const double nu = r["nu_mean"].get<double>();
  const auto& c = r["curve"];
  const double strain_ratio = c[2]["strain_y"].get<double>() / c[0]["strain_y"].get<double>();
  std::printf("E %.4g Pa (sd/mean %.4f), nu %.4f, strain at 120 / at 20 MPa %.4f\n", e,
              r["E_tangent_sd_Pa"].get<double>() / e, nu, strain_ratio);
  // Bands from the seed-to-seed spread of this specimen (DISABLED_SeedSpread,
  // seeds 1-8: E mean 41.3 GPa, sd 1.66 GPa = 4.0 %; nu mean 0.196, sd 0.040):
  // E within mean +- 4 sd (with 8 seeds the sd itself is uncertain by ~25 %, so
  // 4 sd of the estimate is still >= 3 true sd); nu's spread is too wide for a
  // band tighter than the former 0.05-0.4, whose upper end comes down to
  // mean + 4 sd. Seed 3 gives E 41.2 GPa, nu 0.270.
  EXPECT_GT(e, 41.3e9 - 4 * 1.66e9);
  EXPECT_LT(e, 41.3e9 + 4 * 1.66e9);
  EXPECT_GT(nu, 0.05);
  EXPECT_LT(nu, 0.196 + 4 * 0.040);
  // Contact bonds and no breakage: nearly linear. What is left is geometric
  // (strain ~3e-3 at 120 MPa) and the unbonded contacts that close under
  // load. Seeds 1-8 give E sd/mean 0.55-5.9 % and strain ratios 5.52-5.97
  // (DISABLED_SeedSpread), so 5 % is inside the seed spread, not loose; kept.
  EXPECT_LT(r["E_tangent_sd_Pa"].get<double>(), 0.05 * e);
  // the strain grows with the stress, in proportion (the same 5 % linearity)
  EXPECT_NEAR(strain_ratio, 6.0, 0.3);
}

// The seed-to-seed spread behind the E and nu bands above (run with
// --gtest_also_run_disabled_tests --gtest_filter=Uniaxial.DISABLED_SeedSpread):
// the same specimen and loads for seeds 1-8, printing each E and nu and their
// mean and sample sd.
TEST(Uniaxial, DISABLED_SeedSpread) {
  std::vector<double> es, nus;
  for (int seed = 1; seed <= 8; ++seed) {
    auto m = bpm::test::small_bpm(0.012, 0.02, seed);
    const auto r = bpm::run_uniaxial(m, uniaxial_params());
    es.push_back(r["E_tangent_mean_Pa"].get<double>());
    nus.push_back(r["nu_mean"].get<double>());
    const auto& c = r["curve"];
    std::printf("seed %d: E %.4g Pa, nu %.4f, E sd/mean %.4f, strain 120/20 MPa %.4f\n", seed,
                es.back(), nus.back(), r["E_tangent_sd_Pa"].get<double>() / es.back(),
                c[2]["strain_y"].get<double>() / c[0]["strain_y"].get<double>());
  }
  auto stats = [](const std::vector<double>& v) {
    double s = 0, q = 0;
    for (double x : v) s += x;
    const double mean = s / v.size();
    for (double x : v) q += (x - mean) * (x - mean);
    return std::pair{mean, std::sqrt(q / (v.size() - 1))};
  };
  const auto [e, e_sd] = stats(es);
  const auto [nu, nu_sd] = stats(nus);
  std::printf("E mean %.4g Pa, sd %.3g (%.2f %%); nu mean %.4f, sd %.4f\n", e, e_sd,
              100 * e_sd / e, nu, nu_sd);
}

// No wrong number with exit 0: an increment that does not converge stops the
// run, unless allowed; then every metric carries the mark.
TEST(Uniaxial, UnconvergedIncrementStopsOrMarksTheMetrics) {
  auto p = uniaxial_params();
  p.relax.max_steps = 200;  // far too few for a ratio of 1e-4
  auto m = small_specimen();
  EXPECT_THROW(bpm::run_uniaxial(m, p), bpm::SimulationError);
  p.allow_unconverged = true;
  auto m2 = small_specimen();
  const auto r = bpm::run_uniaxial(m2, p);
  EXPECT_EQ(r["unconverged_increments"].get<int>(), 3);
  ASSERT_FALSE(r["metrics"].empty());  // else the loop below checks nothing
  for (const auto& metric : r["metrics"]) {
    EXPECT_TRUE(metric["unconverged"].get<bool>());
    EXPECT_NE(metric["unit"].get<std::string>().find("(unconverged)"), std::string::npos);
  }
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

// One stress gives one secant and one tangent: their spread is not defined,
// so it is null in the result and no metric (it was written as 0 Pa).
TEST(Uniaxial, OneStressHasNoSpread) {
  auto p = uniaxial_params();
  p.stresses = {2e7};
  auto m = small_specimen();
  const auto r = bpm::run_uniaxial(m, p);
  EXPECT_TRUE(std::isnan(r["E_tangent_sd_Pa"].get<double>()));
  EXPECT_GT(r["E_secant_mean_Pa"].get<double>(), 0.0);
  std::vector<std::string> names;
  for (const auto& metric : r["metrics"]) names.push_back(metric["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"E_tangent_mean", "E_secant_mean", "poisson_ratio",
                                             "uniaxial_steps"}));
}

// An independent bound on E (the Voigt, or affine, bound): no specimen is
// stiffer than when every ball follows the imposed strain. With the sides
// held (eps_xx = 0, the test's platens hold x at top and bottom) and no
// rotation, a contact of branch length l and normal n stores
//   1/2 l^2 eps^2 (kn n_y^4 + ks n_x^2 n_y^2),
// so the affine confined modulus is C_yyyy = (1/A) sum_c l^2 (kn n_y^4 +
// ks n_x^2 n_y^2) over the contacts that carry force (bonded or touching), A
// the area of the ball centres' box. The real specimen relaxes below it
// (the balls move and turn off the affine field, and its sides are free):
// E <= C_yyyy. On the paper's BPM the bound is 58 GPa against E = 41 GPa; the
// held strips, the specimen's edges and the force-weighted top move it by a few
// percent, far inside that margin. A stiffness counted twice would exceed it.
TEST(Uniaxial, EIsBelowTheAffineBound) {
  auto m = small_specimen();
  const auto& p = m.particles;
  const auto& c = m.contacts();
  const double kn = 6.2e10, ks = 2.48e10;  // N/m, small_bpm_params
  double xmin = p.x[0], xmax = p.x[0], ymin = p.y[0], ymax = p.y[0];
  for (std::size_t i = 0; i < p.size(); ++i) {
    xmin = std::min(xmin, p.x[i]); xmax = std::max(xmax, p.x[i]);
    ymin = std::min(ymin, p.y[i]); ymax = std::max(ymax, p.y[i]);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double dx = p.x[c.j[k]] - p.x[c.i[k]], dy = p.y[c.j[k]] - p.y[c.i[k]];
    const double l = std::hypot(dx, dy);
    if (!c.bonded[k] && l >= p.radius[c.i[k]] + p.radius[c.j[k]]) continue;  // carries nothing
    const double nx = dx / l, ny = dy / l;
    sum += l * l * (kn * ny * ny * ny * ny + ks * nx * nx * ny * ny);
  }
  const double bound = sum / ((xmax - xmin) * (ymax - ymin));  // Pa, per metre of thickness
  const auto r = bpm::run_uniaxial(m, uniaxial_params());
  const double e = r["E_secant_mean_Pa"].get<double>();
  std::printf("E %.4g Pa, affine confined bound %.4g Pa (E / bound %.3f)\n", e, bound, e / bound);
  EXPECT_LT(e, bound);
  EXPECT_GT(e, 0.0);
}
