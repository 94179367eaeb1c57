// The column balance of the static stages (kernels/include/bpm/scenarios/column_balance.hpp,
// docs/static_solver.md#the-column-balance), on a bonded hexagonal column of
// equal balls: the section errors of a column in equilibrium that is given
// an extra load are that load, in every section; and the correction takes a
// loosely relaxed column to its tight equilibrium, which the mean force
// ratio alone leaves it short of; and the compression applies it at its
// required stresses only, or stops when it cannot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bpm/scenarios/column_balance.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kR = 1e-3, kKn = 1e8;  // m, N/m

// 10 balls wide and 120 tall: tall enough that a load step's standing wave is slow
bpm::Model column() { return bpm::test::lattice("hexagonal", 20 * kR, 240 * kR, kR, kKn, 0.4 * kKn, 2650.0); }

bpm::RelaxSettings settings(const bpm::Model& m, double ratio, double step) {
  bpm::RelaxSettings r;
  r.ratio = ratio;
  r.reference_force = step > 0.0 ? bpm::load_per_ball(m, step) : 0.0;
  r.max_steps = 400000;
  return r;
}

bool relax_at(bpm::Model& m, double stress, double ratio, double step = 0.0) {
  bpm::Stepper s(m, bpm::static_step_settings(),
                 bpm::build_boundaries(m, bpm::compression_boundaries(m, stress)));
  const bool ok = bpm::relax(s, settings(m, ratio, step), "balance test").converged;
  m.particles.restore_physical_inertia();
  return ok;
}

double worst(const std::vector<double>& e) {
  double w = 0.0;
  for (double v : e) w = std::max(w, std::abs(v));
  return w;
}

double top_y(const bpm::Model& m) { return bpm::mean_y(m, m.members("top")); }

}  // namespace

TEST(ColumnBalance, AnExtraLoadIsTheErrorOfEverySection) {
  auto m = column();
  const double stress = 1e5, extra = 1e3;  // Pa
  ASSERT_TRUE(relax_at(m, stress, 1e-9));
  const int n = 6;
  const auto at_load = bpm::section_errors(m, bpm::compression_boundaries(m, stress), n);
  const auto beyond = bpm::section_errors(m, bpm::compression_boundaries(m, stress + extra), n);
  ASSERT_EQ(beyond.size(), static_cast<std::size_t>(n));
  // equal balls: the strip's forces (Eq. 7) add up to the stress times the width, so
  // the part above every section receives `extra` more downward force per width
  for (double e : beyond) EXPECT_NEAR(e, -extra, 1e-3 * extra);
  EXPECT_LT(worst(at_load), 1e-3 * extra);
}

TEST(ColumnBalance, ItTakesALooselyRelaxedColumnToItsEquilibrium) {
  auto m = column();
  const double s1 = 1e5, s2 = 2e5;  // Pa
  ASSERT_TRUE(relax_at(m, s1, 1e-9));
  const bpm::Displacement at_s1 = bpm::displacement_since(m, {});
  bpm::Model tight = m, loose = m;
  ASSERT_TRUE(relax_at(tight, s2, 1e-10, s2 - s1));
  // the joint compression's ratio, of the load step
  bpm::Stepper s(loose, bpm::static_step_settings(),
                 bpm::build_boundaries(loose, bpm::compression_boundaries(loose, s2)));
  ASSERT_TRUE(bpm::relax(s, settings(loose, 1e-4, s2 - s1), "loose").converged);
  const auto conditions = bpm::compression_boundaries(loose, s2);
  const int n = bpm::balance_sections(loose);
  const double before = worst(bpm::section_errors(loose, conditions, n));
  const double miss_before = std::abs(top_y(loose) - top_y(tight));
  // a test of the correction needs an error to correct: the ratio leaves one
  ASSERT_GT(before, 1e-3 * (s2 - s1));
  const double tolerance = 1e-2 * before;
  const auto r = bpm::balance_column(s, conditions, bpm::displacement_since(loose, at_s1), s2 - s1,
                                     settings(loose, 1e-4, s2 - s1), tolerance, 6, "balance");
  loose.particles.restore_physical_inertia();
  const double miss_after = std::abs(top_y(loose) - top_y(tight));
  std::printf("worst section error %.3g Pa -> %.3g Pa in %d corrections, %ld steps; top "
              "misses the tight equilibrium by %.3g m -> %.3g m\n",
              before, r.worst, r.corrections, r.steps, miss_before, miss_after);
  ASSERT_TRUE(r.converged);
  EXPECT_GE(r.corrections, 1);
  EXPECT_LE(worst(bpm::section_errors(loose, conditions, n)), tolerance);
  // the column's shortening error is the section errors' integral: a hundredth
  // of the error leaves at most a tenth of the miss (the relaxations' own share)
  EXPECT_LT(miss_after, 0.1 * miss_before);
}

namespace {

// A schedule of three stresses on the column, the last required, at the
// compression's usual ratio; `balance` (Pa) 0 for none.
bpm::JointCompressParams schedule(double balance) {
  bpm::json j = {{"stress_min_Pa", 1e5}, {"stress_max_Pa", 3e5}, {"n_increments", 3},
                 {"required_Pa", {3e5}}, {"equilibrium_ratio", 1e-4},
                 {"max_steps_per_increment", 400000}, {"damping", 0.7},
                 {"gauge_half_length_m", 0.01}, {"gauge_band_half_width_m", 1e-3},
                 {"probe_stress_Pa", 2e4}, {"probe_equilibrium_ratio", 1e-6}};
  if (balance > 0.0) j["required_balance_Pa"] = balance;
  return bpm::JointCompressParams::from_json(j);
}

// Pa, max |e| of every state the compression ends an increment with
std::vector<double> worst_after_each(const bpm::JointCompressParams& p,
                                     std::vector<bpm::CompressionPoint>* points = nullptr) {
  auto m = column();
  std::vector<double> out;
  const auto pts = bpm::compress_normal(m, p, [&](const bpm::Model& s, const bpm::CompressionPoint& pt,
                                                  bpm::LoadPredictor&) {
    const auto c = bpm::compression_boundaries(s, pt.stress);
    out.push_back(worst(bpm::section_errors(s, c, bpm::balance_sections(s))));
  });
  if (points) *points = pts;
  return out;
}

}  // namespace

TEST(ColumnBalance, TheCompressionBalancesItsRequiredStatesOnly) {
  const auto plain = worst_after_each(schedule(0.0));
  ASSERT_EQ(plain.size(), 3u);
  // the required state (3e5 Pa, after a 1e5 Pa step) has an error to correct
  ASSERT_GT(plain.back(), 1e-3 * 1e5);
  const double tolerance = 0.1 * plain.back();
  std::vector<bpm::CompressionPoint> pts;
  const auto balanced = worst_after_each(schedule(tolerance), &pts);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_LE(balanced.back(), tolerance);
  EXPECT_GE(pts.back().balance.corrections, 1);
  EXPECT_GT(pts.back().balance.steps, 0);
  // the balance's steps count in the increment's
  EXPECT_GE(pts.back().relax.steps, pts.back().balance.steps + 200);
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {  // not required: as without the key
    EXPECT_EQ(pts[k].balance.corrections, 0) << k;
    EXPECT_EQ(balanced[k], plain[k]) << k;
  }
}

TEST(ColumnBalance, ACompressionThatCannotBalanceStops) {
  // far below what a ratio of 1e-4 leaves in a section
  try {
    worst_after_each(schedule(1e-9));
    FAIL() << "no error";
  } catch (const bpm::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("not within required_balance_Pa = 1e-09"), std::string::npos)
        << e.what();
  }
}
