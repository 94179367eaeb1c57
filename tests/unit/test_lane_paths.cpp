// The step loop computes a linear-law contact on one of several paths:
// eight at a time from windows or gathers, in octet groups, or one by one
// (stepper.cpp). Which path a contact takes depends on its neighbours in
// the layout, so results are reproducible only if every path rounds alike.
// Here the whole pair force (geometry, law, forces) on eight lanes must
// equal, bit for bit, the one-contact version, for random contacts in
// compression and tension, bonded and sliding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "bpm/core/laws.hpp"
#include "contact_kernel.hpp"  // internal: the step loop's pair force

namespace {

using bpm::Lanes;
using bpm::LaneMask;
using bpm::detail::BallState;
using bpm::detail::BallStateT;

struct RandomPairs {
  BallStateT<Lanes> a{}, b{};
  Lanes shear{};
  LaneMask bonded{};
};

// Balls of radii 0.50-0.83 mm at a distance within 1e-4 of touching (both
// signs of overlap), random velocities, spins and shear forces.
RandomPairs random_pairs(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomPairs p;
  for (int l = 0; l < bpm::kLanes; ++l) {
    const double r1 = 0.665e-3 + 0.165e-3 * u(rng), r2 = 0.665e-3 + 0.165e-3 * u(rng);
    const double angle = 3.14159 * u(rng), d = (r1 + r2) * (1.0 + 1e-4 * u(rng));
    p.a.x[l] = 0.045 * u(rng);
    p.a.y[l] = 0.3 * (1.0 + u(rng));
    p.b.x[l] = p.a.x[l] + d * std::cos(angle);
    p.b.y[l] = p.a.y[l] + d * std::sin(angle);
    p.a.vx[l] = 0.01 * u(rng); p.a.vy[l] = 0.01 * u(rng);
    p.b.vx[l] = 0.01 * u(rng); p.b.vy[l] = 0.01 * u(rng);
    p.a.omega[l] = 10.0 * u(rng); p.b.omega[l] = 10.0 * u(rng);
    p.a.radius[l] = r1; p.b.radius[l] = r2;
    p.shear[l] = 2e4 * u(rng);  // N: beyond mu*Fn for some, so unbonded ones slide
    p.bonded[l] = u(rng) > 0.0 ? -1 : 0;
  }
  return p;
}

BallState lane(const BallStateT<Lanes>& s, int l) {
  return {s.x[l], s.y[l], s.vx[l], s.vy[l], s.omega[l], s.radius[l]};
}

}  // namespace

TEST(LanePaths, EightLanePairForceEqualsOneContactBitForBit) {
  // a bond strength inside the range of the forces, so that some break
  const bpm::LinearBondedLaw law{{6.2e10, 2.48e10, 0.5, 2e4, 1.5e4}};
  const double dt = 5e-8;  // s
  std::mt19937 rng(5);
  int broken = 0, slid = 0;
  for (int rep = 0; rep < 500; ++rep) {
    RandomPairs p = random_pairs(rng);
    const RandomPairs before = p;
    const auto f = bpm::detail::pair_force(law, p.a, p.b, dt, p.shear, p.bonded);
    for (int l = 0; l < bpm::kLanes; ++l) {
      double shear = before.shear[l];
      std::uint8_t bonded = before.bonded[l] != 0;
      const auto g = bpm::detail::pair_force(law, lane(before.a, l), lane(before.b, l), dt, shear,
                                             bonded);
      ASSERT_EQ(std::memcmp(&g.fx, &f.fx[l], sizeof g.fx), 0) << "fx, lane " << l;
      ASSERT_EQ(std::memcmp(&g.fy, &f.fy[l], sizeof g.fy), 0) << "fy, lane " << l;
      ASSERT_EQ(std::memcmp(&g.mi, &f.mi[l], sizeof g.mi), 0) << "mi, lane " << l;
      ASSERT_EQ(std::memcmp(&g.mj, &f.mj[l], sizeof g.mj), 0) << "mj, lane " << l;
      ASSERT_EQ(std::memcmp(&shear, &p.shear[l], sizeof shear), 0) << "shear, lane " << l;
      ASSERT_EQ(bonded != 0, p.bonded[l] != 0) << "bond, lane " << l;
      broken += before.bonded[l] != 0 && !bonded;
      slid += !bonded && std::abs(shear) < std::abs(before.shear[l]);
    }
  }
  // the cases the comparison is meant to cover did occur
  EXPECT_GT(broken, 0);
  EXPECT_GT(slid, 0);
}
