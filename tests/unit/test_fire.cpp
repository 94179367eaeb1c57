// FIRE as the static solver (docs/static_solver.md): it reaches the exact
// static solution of a problem whose answer is known in closed form, in
// the elastic constants of the BPM that local damping gives, in fewer steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/relax.hpp"
#include "bpm/scenarios/uniaxial.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kRadius = 1e-3, kKn = 1e8;  // m, N/m
constexpr int kColumns = 8, kRows = 40;

struct ChainResult {
  double top_drop = 0.0, expected = 0.0;  // m
  bpm::RelaxResult relax;
};

// A rectangular lattice with ks = 0 is a set of independent columns of
// springs in series: under a load F on each top ball, with the bottom ball
// held, the top ball drops F (rows - 1) / kn exactly.
ChainResult relax_chains(bpm::StaticSolver solver) {
  auto m = bpm::test::lattice("rectangular", kColumns * 2 * kRadius, kRows * 2 * kRadius, kRadius,
                              kKn, 0.0, 2650.0);
  const auto top = m.members("top");
  const double y0 = bpm::mean_y(m, top);
  auto boundaries = bpm::build_boundaries(m, bpm::compression_boundaries(m, 1e6));
  double load = 0.0;  // N, per top ball
  for (const auto& b : boundaries.balls) load = std::max(load, -b.load_y);
  bpm::Stepper s(m, bpm::static_step_settings(), std::move(boundaries));
  bpm::RelaxSettings r;
  r.solver = solver;
  // The residual force field of a relaxed column is below R F per ball; it
  // moves the top by at most R F rows^2 / (2 kn), a relative error of
  // R rows / 2 = 2e-6 at R = 1e-7.
  r.ratio = 1e-7;
  r.max_steps = 400000;
  ChainResult out;
  out.relax = bpm::relax(s, r, "fire test");
  out.top_drop = y0 - bpm::mean_y(m, top);
  out.expected = load * (kRows - 1) / kKn;
  return out;
}

}  // namespace

TEST(Fire, ColumnsOfSpringsReachTheirClosedFormDrop) {
  const auto fire = relax_chains(bpm::StaticSolver::kFire);
  const auto damped = relax_chains(bpm::StaticSolver::kLocalDamping);
  std::printf("drop %.9g m (FIRE, %ld steps), %.9g m (local damping, %ld steps), exact %.9g m\n",
              fire.top_drop, fire.relax.steps, damped.top_drop, damped.relax.steps, fire.expected);
  ASSERT_TRUE(fire.relax.converged);
  ASSERT_TRUE(damped.relax.converged);
  // 1e-5: five times the residual's bound above
  EXPECT_NEAR(fire.top_drop, fire.expected, 1e-5 * fire.expected);
  EXPECT_NEAR(damped.top_drop, damped.expected, 1e-5 * damped.expected);
  // No claim on the steps here: on these uniform columns local damping is
  // as fast or faster (5,400 against 5,800 steps; 14,000 against 22,400 at
  // 100 rows). FIRE's gain is on the disordered BPM, below.
}

TEST(Fire, GivesTheElasticConstantsOfLocalDamping) {
  auto uniaxial = [](bpm::StaticSolver solver) {
    auto m = bpm::test::small_bpm(0.012, 0.02, 3);
    auto p = bpm::UniaxialParams::from_json(
        {{"mode", "uniaxial"}, {"stresses_Pa", {2e7, 6e7, 1.2e8}}, {"equilibrium_ratio", 1e-5},
         {"damping", 0.7}, {"max_steps_per_increment", 100000},
         // the solvers' own speeds: each increment starts from the last state
         {"load_predictor", false}});
    p.relax.solver = solver;
    return bpm::run_uniaxial(m, p);
  };
  const auto fire = uniaxial(bpm::StaticSolver::kFire);
  const auto damped = uniaxial(bpm::StaticSolver::kLocalDamping);
  const double e_f = fire["E_secant_mean_Pa"].get<double>();
  const double e_d = damped["E_secant_mean_Pa"].get<double>();
  const double nu_f = fire["nu_mean"].get<double>(), nu_d = damped["nu_mean"].get<double>();
  std::printf("E %.6g / %.6g Pa, nu %.6f / %.6f (FIRE / local damping), steps %d / %d\n", e_f,
              e_d, nu_f, nu_d, fire["total_steps"].get<int>(), damped["total_steps"].get<int>());
  ASSERT_EQ(fire["curve"].size(), 3u);  // one row per stress, each checked below
  for (const auto& row : fire["curve"]) EXPECT_TRUE(row["converged"].get<bool>());
  // The two equilibria differ by their residuals at a ratio of 1e-5: measured
  // here 0.19 % in E and 0.08 % in nu, and 0.05-0.13 % on the paper's BPM
  // (docs/static_solver.md, "Accuracy of the uniaxial test"), where the
  // difference is seen to shrink in proportion to the ratio (about 1 % at
  // 1e-4). 0.5 % is the band the paper study's comparison allows, not a
  // derived bound; it is 2.6 times the difference measured here.
  EXPECT_NEAR(e_f, e_d, 5e-3 * e_d);
  EXPECT_NEAR(nu_f, nu_d, 5e-3 * nu_d);
  // what FIRE is for: the same equilibrium in fewer steps (2,800 against 3,600)
  EXPECT_LT(fire["total_steps"].get<int>(), damped["total_steps"].get<int>());
}
