// The genesis vessel's forces against a search of every pair. The vessel
// keeps a candidate list (pairs within a skin) and rebuilds it only when the
// balls have moved and grown enough to close that skin; its step skips the
// square root of pairs clearly apart (genesis_vessel.cpp). Neither may lose
// a touching pair. Here disks that move and grow between steps without any
// invalidation (the step's contract allows radii to change before it), and
// disks that only grow, put back in place after each step, must
// feel, at every step, exactly the forces that every pair, summed in (i, j)
// order, gives: kn u along the line of centres for overlap u > 0, plus the
// walls. The same additions in the same order; the tolerance, 1e-12 of the
// largest force, only allows the compiler to contract a multiply-add in one
// place and not the other. A lost pair is off by its whole force, which the
// growth makes tens of newtons within a step of touching.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "bpm/build/genesis.hpp"
#include "bpm/core/stepper.hpp"
#include "genesis_vessel.hpp"

namespace {

constexpr double kKn = 1e8;          // N/m
constexpr double kW = 0.02, kH = 0.02;  // m

// Every pair's and wall's force on each ball, at the vessel's positions.
void every_pair_forces(const bpm::detail::Vessel& v, std::vector<double>& fx,
                       std::vector<double>& fy) {
  const std::size_t n = v.size();
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = v.x[j] - v.x[i], dy = v.y[j] - v.y[i];
      const double d = std::sqrt(dx * dx + dy * dy);
      const double u = v.r[i] + v.r[j] - d;
      if (u <= 0.0 || d == 0.0) continue;
      const double f = kKn * u / d;
      fx[i] -= f * dx; fy[i] -= f * dy;
      fx[j] += f * dx; fy[j] += f * dy;
    }
  for (std::size_t i = 0; i < n; ++i) {
    const double ul = v.r[i] - v.x[i], ur = v.x[i] + v.r[i] - v.width;
    const double ub = v.r[i] - v.y[i], ut = v.y[i] + v.r[i] - v.height;
    if (ul > 0.0) fx[i] += kKn * ul;
    if (ur > 0.0) fx[i] -= kKn * ur;
    if (ub > 0.0) fy[i] += kKn * ub;
    if (ut > 0.0) fy[i] -= kKn * ut;
  }
}

// 300 disks at random in the vessel, some 40 % of its area, at rest.
bpm::detail::Vessel random_disks() {
  bpm::detail::Vessel v(kW, kH, kKn);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r0 = 4e-4;  // m
  for (int k = 0; k < 300; ++k) {
    v.x.push_back(r0 + (kW - 2 * r0) * u(rng));
    v.y.push_back(r0 + (kH - 2 * r0) * u(rng));
    v.r.push_back(r0 * (0.5 + 0.5 * u(rng)));
  }
  const std::size_t n = v.size();
  v.vx.assign(n, 0.0); v.vy.assign(n, 0.0); v.fx.assign(n, 0.0); v.fy.assign(n, 0.0);
  return v;
}

// 400 steps, the radii 0.15 % larger before each (80 % in all), never
// invalidated; with `hold`, every disk is put back at rest where it started
// after each step, so that only the growth can close the list's skin.
// Returns the number of steps with a touching pair.
std::size_t grow_and_compare(bool hold) {
  bpm::detail::Vessel v = random_disks();
  const std::vector<double> x0 = v.x, y0 = v.y;
  const std::size_t n = v.size();
  std::vector<double> fx, fy;
  std::size_t touching_steps = 0;
  for (int step = 0; step < 400; ++step) {
    for (double& r : v.r) r *= 1.0015;
    every_pair_forces(v, fx, fy);
    v.step(0.7);
    double f_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) f_max = std::max(f_max, std::hypot(fx[i], fy[i]));
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(v.fx[i], fx[i], 1e-12 * f_max) << "ball " << i << ", step " << step;
      EXPECT_NEAR(v.fy[i], fy[i], 1e-12 * f_max) << "ball " << i << ", step " << step;
      if (::testing::Test::HasFailure()) return touching_steps;
    }
    touching_steps += v.contact_counts() != std::vector<int>(n, 0);
    if (hold) {
      v.x = x0; v.y = y0;
      v.vx.assign(n, 0.0); v.vy.assign(n, 0.0);
    }
  }
  return touching_steps;
}

}  // namespace

TEST(GenesisVessel, GrowingDisksFeelEveryTouchingPair) {
  // the growth brought disks into contact, through rebuilt lists
  EXPECT_GT(grow_and_compare(false), 100u);
}

TEST(GenesisVessel, DisksGrowingInPlaceFeelEveryTouchingPair) {
  EXPECT_GT(grow_and_compare(true), 100u);
}

// Steps 2 of the genesis (genesis_stages.cpp) install the isotropic stress
// that the rock is bonded at. One that runs out of steps with the stress
// outside its 10 % band would bond another rock: both methods stop instead.
// 50 steps of at most 1e-4 each cannot take a loose packing to 100 MPa.
namespace bpm::detail {
double install_isotropic_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                                GenesisLog& log);
double scale_radii_to_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                             GenesisLog& log);
}  // namespace bpm::detail

TEST(GenesisVessel, AStressStageThatRunsOutOfStepsStops) {
  bpm::GenesisLog log;
  auto servo = random_disks();
  EXPECT_THROW(bpm::detail::install_isotropic_stress(servo, 1e8, 1e-3, 0.7, 50, log),
               bpm::SimulationError);
  auto scaled = random_disks();
  EXPECT_THROW(bpm::detail::scale_radii_to_stress(scaled, 1e8, 1e-3, 0.7, 50, log),
               bpm::SimulationError);
}

// Step 1, the compaction, is a static stage too: out of steps above its
// force ratio, it stops. Disks grown to overlap heavily do not settle to
// 1e-12 in 50 steps; they do settle to 1e-2 (the genesis' ratio).
TEST(GenesisVessel, ACompactionThatRunsOutOfStepsStops) {
  auto v = random_disks();
  for (double& r : v.r) r *= 1.6;
  auto settled = v;
  try {
    v.cycle(50, 1e-12, 0.7, "compact");
    ADD_FAILURE() << "an unsettled compaction returned";
  } catch (const bpm::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("compact: the force ratio did not fall below 1e-12 in 50 "
                                         "steps"),
              std::string::npos)
        << e.what();
  }
  const long steps = settled.cycle(200000, 1e-2, 0.7, "compact");
  EXPECT_LT(settled.mean_force_ratio(), 1e-2);
  EXPECT_GT(steps, 50);  // it did have to settle
}
