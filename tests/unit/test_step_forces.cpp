// The step loop's forces against a plain sum over the contact list.
//
// The stepper computes contacts in octet groups (lattices), window groups
// (the BPM) and one by one (seams, spread groups), in registers, and adds
// them in its own order. Whatever the path, each ball's resultant must be
// the sum over its contacts of the law's force (laws.hpp), evaluated here
// contact by contact from the state before the step. Only the order of the
// additions and the fusing of multiply-adds may differ, so the tolerance is
// round-off: a few ulps of the largest term, kn (r_i + r_j), since the
// overlap is a difference of lengths of that size. One lost or doubled
// contact is off by a whole contact force, some 1e5 times more here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bpm/core/laws.hpp"
#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

struct Resultants {
  std::vector<double> fx, fy, m, shear;
};

// Sum over the contacts of the law's force, for the state in m.
Resultants plain_sum(const bpm::Model& m, double dt) {
  const auto& p = m.particles;
  const auto& c = m.contacts();
  const auto& law = std::get<bpm::LinearBondedLaw>(m.laws[0]);
  Resultants r{std::vector<double>(p.size()), std::vector<double>(p.size()),
               std::vector<double>(p.size()), std::vector<double>(c.size())};
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto i = c.i[k], j = c.j[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double d = std::sqrt(dx * dx + dy * dy), nx = dx / d, ny = dy / d;
    const double u = p.radius[i] + p.radius[j] - d;
    const double li = p.radius[i] - 0.5 * u, lj = p.radius[j] - 0.5 * u;
    const double vt = -(p.vx[j] - p.vx[i]) * ny + (p.vy[j] - p.vy[i]) * nx -
                      p.omega[j] * lj - p.omega[i] * li;
    const bpm::ContactGeometry g{u, std::min(p.radius[i], p.radius[j]), vt, dt};
    const auto f = law.force(g, bpm::ContactHistory{c.shear_force[k], c.bonded[k] != 0});
    const double fs = f.next.shear_force, fn = f.normal_force;
    const double fx = -fn * nx - fs * ny, fy = -fn * ny + fs * nx;
    r.fx[i] += fx; r.fy[i] += fy; r.m[i] += li * fs;
    r.fx[j] -= fx; r.fy[j] -= fy; r.m[j] += lj * fs;
    r.shear[k] = fs;
  }
  return r;
}

// Jitters the positions by `jitter` of a radius and gives every ball a
// random velocity and spin, so that every contact carries normal and shear
// force of either sign.
void stir(bpm::Model& m, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto& p = m.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += jitter * p.radius[i] * u(rng);
    p.y[i] += jitter * p.radius[i] * u(rng);
    p.vx[i] = 0.01 * u(rng);  // m/s
    p.vy[i] = 0.01 * u(rng);
    p.omega[i] = 10.0 * u(rng);  // rad/s
  }
}

// One step of `m` (no boundaries) against the plain sum of its state before.
void expect_plain_sum(bpm::Model m) {
  stir(m, 1e-3, 11);
  const double dt = 5e-8;  // s
  bpm::Stepper stepper(m, {.dt = dt}, bpm::BoundarySet{});
  const bpm::Model before = m;  // the contacts as the stepper ordered them
  const Resultants expected = plain_sum(before, dt);
  stepper.step();
  const auto& law = std::get<bpm::LinearBondedLaw>(m.laws[0]);
  double r_max = 0.0, f_max = 0.0;
  for (double r : m.particles.radius) r_max = std::max(r_max, r);
  for (double f : expected.fx) f_max = std::max(f_max, std::abs(f));
  // Budget: both sums add the same few contact forces, each of at most kn 2r
  // (an overlap of a diameter), in different orders: a few ulp of that scale
  // per term; 64 ulp of it, while a dropped or doubled contact is ~1e4 of it.
  const double tol = 64.0 * std::numeric_limits<double>::epsilon() * law.p.kn * 2.0 * r_max;  // N
  ASSERT_GT(f_max, 1e4 * tol) << "the test state carries no force";
  const auto& p = m.particles;
  ASSERT_EQ(m.contacts().size(), before.contacts().size());
  int bad = 0;
  for (std::size_t i = 0; i < p.size() && bad < 5; ++i) {
    const bool ok = std::abs(p.fx[i] - expected.fx[i]) <= tol &&
                    std::abs(p.fy[i] - expected.fy[i]) <= tol &&
                    std::abs(p.moment[i] - expected.m[i]) <= tol * r_max;
    if (!ok) ++bad;
    EXPECT_TRUE(ok) << "ball " << i << ": F = (" << p.fx[i] << ", " << p.fy[i] << ", "
                    << p.moment[i] << "), plain sum (" << expected.fx[i] << ", "
                    << expected.fy[i] << ", " << expected.m[i] << ")";
  }
  for (std::size_t k = 0; k < m.contacts().size(); ++k)
    ASSERT_NEAR(m.contacts().shear_force[k], expected.shear[k], tol) << "contact " << k;
}

}  // namespace

// A hexagonal lattice of some 9,300 balls: octet groups, and two chunks
// with seams between them.
TEST(StepForces, HexLatticeEqualsPlainSum) {
  expect_plain_sum(bpm::test::lattice("hexagonal", 0.09, 0.16, 0.665e-3, 6.2e10, 2.48e10, 2977.0));
}

// A rectangular lattice: octet groups of two slots.
TEST(StepForces, RectangularLatticeEqualsPlainSum) {
  bpm::test::SingleThread one;
  expect_plain_sum(bpm::test::lattice("rectangular", 0.03, 0.03, 0.665e-3, 6.2e10, 0.0, 3438.0));
}

// A small BPM: window groups and contact-by-contact groups.
TEST(StepForces, BpmEqualsPlainSum) {
  bpm::test::SingleThread one;
  expect_plain_sum(bpm::test::small_bpm(0.03, 0.03, 3));
}
