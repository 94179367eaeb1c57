// The load predictor of the static stages (docs/static_solver.md#the-load-predictor):
// on a bonded lattice, which is linear, the displacement it extrapolates from
// two equilibria is the third equilibrium, so the relaxation that starts
// from it has almost nothing left to do; and a degree of freedom a boundary
// holds is never moved by it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/load_predictor.hpp"
#include "bpm/scenarios/relax.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kRatio = 1e-8;  // tight: the states' own error stays far below the checks'

// Relaxed to `ratio` of the mean contact force or, with `step` (Pa) > 0, of
// the load that step puts on a ball, as the joint compression does.
bpm::RelaxResult relax_at(bpm::Model& m, double stress, const bpm::Displacement* predicted,
                          double ratio = kRatio, double step = 0.0) {
  bpm::Stepper s(m, bpm::static_step_settings(),
                 bpm::build_boundaries(m, bpm::compression_boundaries(m, stress)));
  bpm::RelaxSettings r;
  r.ratio = ratio;
  r.reference_force = step > 0.0 ? bpm::load_per_ball(m, step) : 0.0;
  r.max_steps = 400000;
  r.predicted = predicted;
  const auto out = bpm::relax(s, r, "predictor test");
  m.particles.restore_physical_inertia();
  return out;
}

// m, the root mean square distance between the balls of two states
double rms_distance(const bpm::Particles& a, const bpm::Particles& b) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d2 += std::pow(a.x[i] - b.x[i], 2) + std::pow(a.y[i] - b.y[i], 2);
  return std::sqrt(d2 / a.size());
}

}  // namespace

TEST(LoadPredictor, OnALinearLatticeItPredictsTheNextEquilibrium) {
  // hexagonal, every touching pair bonded (unbreakable), 10 balls wide and
  // 120 tall: tall enough that the load step's standing wave is slow
  constexpr double r = 1e-3, kn = 1e8;  // m, N/m
  auto m = bpm::test::lattice("hexagonal", 20 * r, 240 * r, r, kn, 0.4 * kn, 2650.0);
  bpm::LoadPredictor path;
  const double s1 = 1e5, s2 = 2e5, s3 = 3.5e5;  // Pa
  ASSERT_EQ(path.predict(s1), nullptr);  // nothing to extrapolate from yet
  ASSERT_TRUE(relax_at(m, s1, nullptr).converged);
  path.record(m, s1);
  ASSERT_TRUE(relax_at(m, s2, nullptr).converged);
  path.record(m, s2);
  const bpm::Model at_s2 = m;
  const bpm::Displacement d = *path.predict(s3);

  bpm::Model plain = at_s2, guided = at_s2, guess = at_s2;
  const auto r_plain = relax_at(plain, s3, nullptr);
  const auto r_guided = relax_at(guided, s3, &d);
  ASSERT_TRUE(r_plain.converged);
  ASSERT_TRUE(r_guided.converged);
  for (std::size_t i = 0; i < guess.particles.size(); ++i) {
    guess.particles.x[i] += d.x[i];
    guess.particles.y[i] += d.y[i];
  }
  const double step = rms_distance(plain.particles, at_s2.particles);
  const double miss = rms_distance(plain.particles, guess.particles);
  const double apart = rms_distance(plain.particles, guided.particles);
  std::printf("increment %.4g m, prediction misses by %.3g m; steps %ld plain, %ld predicted; "
              "the two equilibria %.3g m apart\n",
              step, miss, r_plain.steps, r_guided.steps, apart);
  // The lattice is linear up to the rotation of its contact normals, a
  // relative change of the order of the strain: the prediction is the
  // increment to that order. The strain is measured: the increment over the
  // height it accumulates over.
  const double strain = std::abs(bpm::mean_y(plain, plain.members("top")) -
                                 bpm::mean_y(m, m.members("top"))) / (240 * r) * s3 / (s3 - s2);
  EXPECT_LT(miss, 2.0 * strain * step);
  // and both runs reach the same equilibrium, to the same order
  EXPECT_LT(apart, 2.0 * strain * step);
  // What it is for: at the compression's own measure (1e-4 of the load
  // step's force per ball), the relaxation from the prediction is done
  // within a few checks; without it the step's standing wave has to travel
  // the column and settle.
  bpm::Model plain_loose = at_s2, guided_loose = at_s2;
  const auto loose = relax_at(plain_loose, s3, nullptr, 1e-4, s3 - s2).steps;
  const auto guided_steps = relax_at(guided_loose, s3, &d, 1e-4, s3 - s2).steps;
  std::printf("at 1e-4 of the load step: %ld steps plain, %ld predicted\n", loose, guided_steps);
  EXPECT_LT(4 * guided_steps, loose);
}

TEST(LoadPredictor, NeverMovesWhatABoundaryHolds) {
  auto m = bpm::test::small_bpm(0.012, 0.02, 3);
  const bpm::Model start = m;
  // the whole specimen shifted 1 um down: the held bottom strip must stay,
  // the sides' x is held and x is not shifted, the rest settles back on the
  // bottom with zero load
  bpm::Displacement d{std::vector<double>(m.particles.size(), 0.0),
                      std::vector<double>(m.particles.size(), -1e-6),
                      std::vector<double>(m.particles.size(), 0.0)};
  ASSERT_TRUE(relax_at(m, 0.0, &d).converged);
  double moved = 0.0;
  for (const auto i : m.members("bottom"))
    moved = std::max(moved, std::abs(m.particles.y[i] - start.particles.y[i]));
  EXPECT_EQ(moved, 0.0);
}
