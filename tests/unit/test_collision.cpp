// Two disks colliding head-on on the unbonded PFC2D linear contact
// (docs/paper.md). On a linear spring kn the overlap of a head-on impact is
// half a period of the oscillator of the reduced mass m* = m1 m2/(m1+m2):
//   contact duration  T = pi sqrt(m*/kn),
// and the spring gives back all the energy it took, so the coefficient of
// restitution is 1 and the exit velocities are those of an elastic impact,
//   v1' = ((m1 - m2) v1 + 2 m2 v2)/(m1 + m2),  v2' = ((m2 - m1) v2 + 2 m1 v1)/(m1 + m2).
// The model is built by hand: two balls, one law, no contacts; the Stepper
// finds the pair with its neighbour search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <vector>

#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

struct CollisionCase {
  const char* name;
  double r1, rho1, r2, rho2;  // m, kg/m^3
  double angle;               // rad, direction of the line of centres
  double u1, u2;              // m/s, speeds of approach along the line
  double gap_steps;           // initial gap in steps of approach (its fraction sets the phase)
};

// gtest prints the parameter into the test's name (and ctest's): the name
// only, not the bytes of the struct, which hold a pointer.
void PrintTo(const CollisionCase& c, std::ostream* os) { *os << c.name; }

struct CollisionResult {
  double duration;       // s, from the interpolated zero crossings of the overlap
  double v1n, v2n;       // m/s, exit velocities along the line of centres
  double v1t, v2t;       // m/s, exit velocities across it
  double w1, w2;         // rad/s, exit spins
  double max_overlap;    // m
  double m1, m2, kn, dt;
};

CollisionResult collide(const CollisionCase& c, double dt_fraction) {
  const test::SingleThread one_thread;  // two balls
  const double kn = 1e7;  // N/m
  Model m;
  // ks and friction are irrelevant head-on (no tangential motion); give them
  // non-zero values so that a spurious shear would show in the spins.
  m.laws.push_back(LinearBondedLaw{{kn, kn, 0.5, 0.0, 0.0}});
  const double nx = std::cos(c.angle), ny = std::sin(c.angle);
  const double m1 = c.rho1 * kPi * c.r1 * c.r1 * kThickness;
  const double m2 = c.rho2 * kPi * c.r2 * c.r2 * kThickness;
  const double m_star = m1 * m2 / (m1 + m2);
  const double duration = kPi * std::sqrt(m_star / kn);
  const double dt = duration * dt_fraction;
  const double approach = c.u1 + c.u2;
  const double gap = c.gap_steps * approach * dt;
  const double d0 = c.r1 + c.r2 + gap;
  m.particles.add(0.01, 0.02, c.r1, c.rho1);
  m.particles.add(0.01 + d0 * nx, 0.02 + d0 * ny, c.r2, c.rho2);
  auto& p = m.particles;
  p.vx[0] = c.u1 * nx; p.vy[0] = c.u1 * ny;
  p.vx[1] = -c.u2 * nx; p.vy[1] = -c.u2 * ny;

  // A skin of half the smaller radius: the pair is a contact from the start,
  // and the balls move far less than a quarter skin during the run.
  StepSettings s{.dt = dt, .skin = 0.5 * std::min(c.r1, c.r2)};
  Stepper stepper(m, s, BoundarySet{});
  EXPECT_EQ(m.contacts().size(), 1u) << "the neighbour search must list the pair before contact";

  auto overlap = [&] {
    return p.radius[0] + p.radius[1] - std::hypot(p.x[1] - p.x[0], p.y[1] - p.y[0]);
  };
  // overlap at t = n dt, n = 0 .. until a while after separation
  std::vector<double> u{overlap()};
  const long max_steps = static_cast<long>(c.gap_steps + 3.0 / dt_fraction);
  long last_positive = -1;
  for (long n = 1; n <= max_steps; ++n) {
    stepper.step();
    u.push_back(overlap());
    if (u.back() > 0.0) last_positive = n;
    if (last_positive > 0 && n > last_positive + 20) break;
  }
  long first_positive = -1;
  for (std::size_t n = 0; n < u.size(); ++n)
    if (u[n] > 0.0) { first_positive = static_cast<long>(n); break; }
  EXPECT_GT(first_positive, 0) << "the disks never touched";
  EXPECT_LT(last_positive + 1, static_cast<long>(u.size())) << "the disks never separated";
  if (first_positive <= 0 || last_positive + 1 >= static_cast<long>(u.size())) return {};
  // Zero crossings, interpolated linearly between steps. Outside the contact
  // the motion is free, so the overlap is exactly linear in t there; inside,
  // u ~ sin(omega t) has no curvature at its zeros, so the interpolation error
  // is O((omega dt)^3 dt), far below dt.
  const auto a = static_cast<std::size_t>(first_positive), b = static_cast<std::size_t>(last_positive);
  const double t_in = dt * ((a - 1) + (-u[a - 1]) / (u[a] - u[a - 1]));
  const double t_out = dt * (b + u[b] / (u[b] - u[b + 1]));
  CollisionResult r;
  r.duration = t_out - t_in;
  r.v1n = p.vx[0] * nx + p.vy[0] * ny;
  r.v2n = p.vx[1] * nx + p.vy[1] * ny;
  r.v1t = -p.vx[0] * ny + p.vy[0] * nx;
  r.v2t = -p.vx[1] * ny + p.vy[1] * nx;
  r.w1 = p.omega[0];
  r.w2 = p.omega[1];
  r.max_overlap = *std::max_element(u.begin(), u.end());
  r.m1 = m1;
  r.m2 = m2;
  r.kn = kn;
  r.dt = dt;
  return r;
}

class TwoDiskCollision : public ::testing::TestWithParam<CollisionCase> {};

// dt = T/2000. Central differences on a linear spring oscillate at omega_d
// with sin(omega_d dt/2) = omega dt/2, so the half period is shorter by
// (omega dt)^2/24 = (pi/2000)^2/24 ~ 1e-7 (the convergence test below shows
// that this is the whole error: the onset of contact between two steps adds
// none that is visible): measured -1.03e-7 in all three cases. So 1e-6 on
// the duration (the required 0.1 % would pass a stiffness 0.2 % off); an
// error in the mass, the stiffness or the force direction is far larger.
TEST_P(TwoDiskCollision, DurationIsHalfPeriodOfReducedMassAndRestitutionIsOne) {
  const auto& c = GetParam();
  const CollisionResult r = collide(c, 1.0 / 2000.0);
  ASSERT_GT(r.duration, 0.0);
  const double m_star = r.m1 * r.m2 / (r.m1 + r.m2);
  const double expected_duration = kPi * std::sqrt(m_star / r.kn);
  std::printf("[%s] duration %.9g s, pi sqrt(m*/kn) %.9g s (rel. err %.2e); restitution %.9f\n",
              c.name, r.duration, expected_duration, r.duration / expected_duration - 1.0,
              (r.v2n - r.v1n) / (c.u1 + c.u2));
  EXPECT_NEAR(r.duration / expected_duration, 1.0, 1e-6)
      << "measured " << r.duration << " s, pi sqrt(m*/kn) = " << expected_duration << " s";

  // restitution: relative normal velocity after over before
  const double v1 = c.u1, v2 = -c.u2;
  const double restitution = (r.v2n - r.v1n) / (v1 - v2);
  // Central differences on a linear spring conserve a shadow energy exactly,
  // so the exit speed differs from the entry speed only by the sampling of
  // the separation within one step: O((omega dt)^2) = 2.5e-6 at most
  // (measured: 2e-10). 1e-5 on the restitution and the exit velocities.
  const double overlap_ratio = r.max_overlap / ((v1 - v2) * std::sqrt(m_star / r.kn));
  std::printf("[%s] restitution - 1 %.2e, peak overlap / (v / omega) - 1 %.2e\n", c.name,
              restitution - 1.0, overlap_ratio - 1.0);
  EXPECT_NEAR(restitution, 1.0, 1e-5);
  // exit velocities of an elastic impact, relative to the approach speed
  const double v1_exit = ((r.m1 - r.m2) * v1 + 2.0 * r.m2 * v2) / (r.m1 + r.m2);
  const double v2_exit = ((r.m2 - r.m1) * v2 + 2.0 * r.m1 * v1) / (r.m1 + r.m2);
  EXPECT_NEAR(r.v1n, v1_exit, 1e-5 * (v1 - v2));
  EXPECT_NEAR(r.v2n, v2_exit, 1e-5 * (v1 - v2));
  // momentum: the pair forces are equal and opposite, so it is conserved to round-off
  EXPECT_NEAR(r.m1 * r.v1n + r.m2 * r.v2n, r.m1 * v1 + r.m2 * v2,
              1e-12 * (r.m1 + r.m2) * (v1 - v2));
  // head-on: no tangential velocity and no spin may appear
  EXPECT_NEAR(r.v1t, 0.0, 1e-12 * (v1 - v2));
  EXPECT_NEAR(r.v2t, 0.0, 1e-12 * (v1 - v2));
  // (round-off of the oblique normal leaves spins of order 1e-13 rad/s)
  EXPECT_NEAR(r.w1 * c.r1, 0.0, 1e-9 * (v1 - v2));
  EXPECT_NEAR(r.w2 * c.r2, 0.0, 1e-9 * (v1 - v2));
  // the peak overlap is (approach speed) / omega, omega = sqrt(kn/m*); the
  // largest sampled overlap misses the peak by at most half a step of phase,
  // 1 - cos(omega dt/2) = (omega dt)^2/8 = 3.1e-7, plus the same (omega dt)^2
  // = 2.5e-6 shadow-energy term (measured: 1.9e-7 at most): 1e-5
  EXPECT_NEAR(overlap_ratio, 1.0, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TwoDiskCollision,
    ::testing::Values(
        // equal disks along x
        CollisionCase{"equal_x", 1e-3, 2700.0, 1e-3, 2700.0, 0.0, 0.2, 0.2, 40.25},
        // unequal radii and densities (m2/m1 = 14.4), one disk nearly at rest, oblique line
        CollisionCase{"unequal_oblique", 1e-3, 2700.0, 2e-3, 9750.0, 0.61, 0.35, 0.02, 37.7},
        // unequal, the other way round, along y, another phase of contact onset
        CollisionCase{"unequal_y", 1.5e-3, 7800.0, 0.6e-3, 2000.0, 0.5 * kPi, 0.05, 0.3, 55.9}),
    [](const ::testing::TestParamInfo<CollisionCase>& info) { return info.param.name; });

// The duration error is the dispersion of central differences, nothing
// else: at dt = T/200 the measured half period is pi/omega_d with
// omega_d = (2/dt) asin(omega dt/2), i.e. shorter than pi/omega by
// (omega dt)^2/24 ~ 1e-5. Checking it to 2 % of that error shows the
// integrator is exactly the leapfrog scheme and contact onset costs nothing;
// at T/2000 the error is 100 times smaller (second order).
TEST(TwoDiskCollisionConvergence, DurationErrorIsTheLeapfrogDispersion) {
  const CollisionCase c{"conv", 1e-3, 2700.0, 2e-3, 9750.0, 0.3, 0.3, 0.1, 20.4};
  const auto coarse = collide(c, 1.0 / 200.0);
  const auto fine = collide(c, 1.0 / 2000.0);
  const double m_star = fine.m1 * fine.m2 / (fine.m1 + fine.m2);
  const double omega = std::sqrt(fine.kn / m_star);
  const double expected = kPi / omega;
  auto discrete = [&](double dt) { return kPi / ((2.0 / dt) * std::asin(0.5 * omega * dt)); };
  const double err_coarse = coarse.duration / expected - 1.0;
  const double err_fine = fine.duration / expected - 1.0;
  const double pred_coarse = discrete(coarse.dt) / expected - 1.0;
  const double pred_fine = discrete(fine.dt) / expected - 1.0;
  std::printf("duration error: %.4e at dt = T/200 (leapfrog predicts %.4e), %.4e at T/2000 (%.4e)\n",
              err_coarse, pred_coarse, err_fine, pred_fine);
  EXPECT_NEAR(err_coarse, pred_coarse, 0.02 * std::abs(pred_coarse));
  EXPECT_NEAR(err_fine, pred_fine, 0.02 * std::abs(pred_coarse));
  EXPECT_GT(std::abs(err_coarse), 50.0 * std::abs(err_fine));
}

}  // namespace
