// The parallel bond in the step loop: two touching disks bonded by one
// parallel bond (bpm/laws/parallel_bond.hpp, docs/contact_laws.md#parallel-bond),
// spun against each other with no shear stiffness, so that only the bond's
// couple acts. The relative rotation phi = theta_1 - theta_0 then obeys
//   I phi'' = -2 kn_b I_b phi,   Omega = sqrt(2 kn_b I_b / I),
// with I the disks' inertia and I_b = 2/3 Rb^3 t the bond section's. This
// checks what the golden table cannot: that the step applies the couple to
// both balls, with opposite signs, and integrates it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

constexpr double kR = 1e-3;           // m
constexpr double kRho = 2650.0;       // kg/m^3
constexpr double kBondKn = 1e13;      // Pa/m
constexpr double kSpin = 1.0;         // rad/s, ball 1's initial spin
constexpr double kStepsPerPeriod = 200.0;

struct Pair {
  Model model;
  double omega_exact;  // rad/s, Omega of the analytic oscillator
  double dt;           // s
};

// tensile strength 0: the bond never breaks (sigma is compared with
// "infinite" below); otherwise the bond's sigma_c in Pa.
Pair bonded_pair(double tensile_strength) {
  Pair out;
  Model& m = out.model;
  ParallelBondLaw law{{1e8, 0.0, 0.5, kBondKn, 0.0, 1.0,
                       tensile_strength > 0.0 ? tensile_strength : 1e300, 1e300}};
  m.laws.push_back(law);
  m.particles.add(0.01, 0.01, kR, kRho);
  m.particles.add(0.01 + 2.0 * kR, 0.01, kR, kRho);
  m.edit_contacts().push(0, 1, 0.0, 1, 0);
  m.particles.omega[1] = kSpin;
  const double inertia = m.particles.inertia[0];
  const double bond_inertia = law.section(kR).inertia;
  out.omega_exact = std::sqrt(2.0 * kBondKn * bond_inertia / inertia);
  out.dt = 2.0 * kPi / out.omega_exact / kStepsPerPeriod;
  return out;
}

// Leapfrog on a linear oscillator runs at Omega_d, sin(Omega_d dt / 2) = Omega dt / 2.
double leapfrog_period(double omega, double dt) {
  return 2.0 * kPi * dt / (2.0 * std::asin(0.5 * omega * dt));
}

}  // namespace

// Budget: zero crossings interpolated linearly between steps; phi ~ sin has
// no curvature at its zeros, so the error is O((Omega dt)^3 dt) ~ 3e-5 dt,
// 1.5e-7 of the period. 1e-6 of the period then fails a bond inertia or
// stiffness off by more than 2e-6, and the (Omega dt)^2/24 = 4e-5 leapfrog
// shift is in the prediction, not the tolerance.
TEST(ParallelBondPair, RelativeRotationOscillatesAtTheBondFrequency) {
  const test::SingleThread one_thread;
  Pair pair = bonded_pair(0.0);
  auto& p = pair.model.particles;
  Stepper stepper(pair.model, StepSettings{.dt = pair.dt, .skin = 0.5 * kR}, BoundarySet{});
  const double momentum0 = p.inertia[0] * p.omega[0] + p.inertia[1] * p.omega[1];
  std::vector<double> upward;  // times of upward zero crossings of phi
  double prev = p.theta[1] - p.theta[0];
  for (long n = 1; n <= 5 * static_cast<long>(kStepsPerPeriod); ++n) {
    stepper.step();
    const double phi = p.theta[1] - p.theta[0];
    if (prev < 0.0 && phi >= 0.0) upward.push_back(pair.dt * (n - 1 + -prev / (phi - prev)));
    prev = phi;
  }
  ASSERT_GE(upward.size(), 3u);
  const double measured = (upward.back() - upward.front()) / (upward.size() - 1);
  const double expected = leapfrog_period(pair.omega_exact, pair.dt);
  EXPECT_NEAR(measured, expected, 1e-6 * expected);
  // the couple is equal and opposite: the spin of the pair is conserved to round-off
  const double momentum = p.inertia[0] * p.omega[0] + p.inertia[1] * p.omega[1];
  EXPECT_NEAR(momentum, momentum0, 1e-12 * std::abs(momentum0));
  // no shear stiffness and no normal motion: the centres never move
  EXPECT_EQ(p.vx[0], 0.0);
  EXPECT_EQ(p.vy[1], 0.0);
}

// sigma_max = |M_b| Rb / I_b = kn_b Rb |phi|: a strength of half the peak
// stress breaks the bond at phi = phi_max / 2, a twelfth of a period in, after
// which the pair spins freely at phi' = Omega phi_max cos(asin(1/2)) =
// spin * sqrt(3)/2. The break is seen at a step: phi' is off by at most one
// step of the bond's deceleration, Omega dt * spin (3 %).
TEST(ParallelBondPair, BondBreaksWhenTheBendingStressReachesTheStrength) {
  const test::SingleThread one_thread;
  Pair probe = bonded_pair(0.0);
  const double phi_max = kSpin / probe.omega_exact;
  const double strength = 0.5 * kBondKn * kR * phi_max;
  Pair pair = bonded_pair(strength);
  auto& p = pair.model.particles;
  Stepper stepper(pair.model, StepSettings{.dt = pair.dt, .skin = 0.5 * kR}, BoundarySet{});
  stepper.run(static_cast<long>(kStepsPerPeriod / 4));  // past the break, before phi_max
  ASSERT_EQ(pair.model.contacts().bonded[0], 0) << "the bond should have broken";
  const double rate = p.omega[1] - p.omega[0];
  EXPECT_NEAR(rate, kSpin * std::sqrt(3.0) / 2.0, pair.omega_exact * pair.dt * kSpin);
  // broken bonds carry nothing: the spins stay as they are
  stepper.run(20);
  EXPECT_EQ(p.omega[1] - p.omega[0], rate);
}
