// Energy conservation of the undamped bonded lattice (docs/paper.md).
//
// Physics of the bound. With no damping, the lattice of linear springs is a
// conservative system, and central differences (leapfrog) are symplectic:
// there is no secular drift, only a bounded O(dt^2) oscillation of the energy
// around its initial value. For one mode of angular frequency omega the
// leapfrog solution is x_n = A cos(omega_d t_n), with sin(omega_d dt/2) =
// omega dt/2, and the energy evaluated with the time-centred velocity
// v_n = (v_{n-1/2} + v_{n+1/2})/2 at the time of the positions is
//   E_n = E (1 - (omega dt)^2/4 sin^2(omega_d t_n)),
// so it dips by at most (omega dt)^2/4 of that mode's energy. With the
// half-step velocity v_{n+1/2} instead, E_n would oscillate by ~ omega dt/2:
// first order, which is why the test uses the time-centred velocity.
//
// The initial state is a smooth velocity field (zero displacement, hence
// zero force, so v_{-1/2} = v_{+1/2} = v_0 exactly and E_0 is kinetic only).
// Its energy lies in the lowest modes, with omega ~ c_p * pi / L for a
// lattice of size L. dt is chosen so that (omega dt)^2/4 = 2.5e-5 for
// omega = 2 c_p pi / L (twice the lowest wave number, a margin for the
// content of the field at higher wave numbers). The test holds the energy to
// that bound, (omega dt)^2/4 = 2.5e-5 (measured: 8.4e-6 over 20,000 steps;
// 1e-4 was required before). The bound does not grow with the number of steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

constexpr long kSteps = 20000;

struct EnergyRun {
  double e0;                 // J, initial energy
  double max_rel_dev;        // max |E_n - E_0| / E_0, time-centred kinetic energy
  double max_rel_dev_half;   // the same with the half-step kinetic energy
  double max_rel_dev_normal; // the same, spring energy without the shear springs
  double final_rel_dev;      // (E_N - E_0)/E_0
  double max_shear_share;    // largest share of shear-spring energy in E
  double dt, omega_dt;
};

struct Lattice {
  Model model;
  double cp, length;
};

Lattice energy_lattice() {
  // hexagonal, the paper's kn = 2.5 ks, about 16 x 16 balls, free boundaries
  const double r = 0.665e-3, kn = 6.2e10, ks = 2.48e10, rho = 2977.0;
  Lattice l{test::lattice("hexagonal", 32.0 * r, 28.0 * r, r, kn, ks, rho),
            lattice_cp("hexagonal", kn, ks, rho), 0.0};
  const Box b = bounding_box(l.model.particles);
  l.length = std::min(b.width(), b.height());
  return l;
}

EnergyRun run_energy(Lattice l, double local_damping) {
  const test::SingleThread one_thread;  // ~250 balls: one chunk
  Model& m = l.model;
  auto& p = m.particles;
  const Box b = bounding_box(p);
  // A smooth velocity field: shear and compression, with a rotation field
  // of half its curl, amplitude 1e-3 m/s (strains of 1e-7: geometrically linear).
  const double a = 1e-3;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double xi = (p.x[i] - b.xmin) / b.width(), eta = (p.y[i] - b.ymin) / b.height();
    p.vx[i] = a * std::sin(kPi * xi) * std::cos(kPi * eta);
    p.vy[i] = 0.6 * a * std::cos(kPi * xi) * std::sin(kPi * eta + 0.3);
    // half the curl of (vx, vy): d vy/dx - d vx/dy
    const double curl = -0.6 * a * kPi / b.width() * std::sin(kPi * xi) * std::sin(kPi * eta + 0.3) +
                        a * kPi / b.height() * std::sin(kPi * xi) * std::sin(kPi * eta);
    p.omega[i] = 0.5 * curl;
  }
  const double omega = 2.0 * l.cp * kPi / l.length;
  const double dt = 2.0 * std::sqrt(2.5e-5) / omega;  // (omega dt)^2/4 = 2.5e-5
  Stepper stepper(m, StepSettings{.dt = dt, .local_damping = local_damping}, BoundarySet{});
  EXPECT_LT(dt, critical_timestep(m));

  auto shear_energy = [&] {
    const double ks = std::get<LinearBondedLaw>(m.laws[0]).p.ks;
    double e = 0.0;
    for (double fs : m.contacts().shear_force) e += 0.5 * fs * fs / ks;
    return e;
  };
  EnergyRun r{};
  r.dt = dt;
  r.omega_dt = omega * dt;
  r.e0 = kinetic_energy(p) + spring_energy(m);  // springs unstrained: kinetic only
  // Bookkeeping. Before step n the positions are x_n and the velocities
  // v_{n-1/2}; the step computes the forces of x_n (the incremental shear
  // force then holds ks times the tangential displacement up to x_n), and
  // leaves v_{n+1/2} and x_{n+1}. So E_n, the energy at t_n, takes the
  // normal springs from spring_energy() before the step, the shear springs
  // from the shear forces after it, and the kinetic energy from the mean of
  // the velocities before and after it. (Between steps the stored shear
  // force belongs to the positions before the last move, so spring_energy()
  // called then pairs the normal springs of x_{n+1} with the shear springs
  // of x_n.)
  std::vector<double> vx0, vy0, w0;
  for (long n = 0; n < kSteps; ++n) {
    vx0 = p.vx; vy0 = p.vy; w0 = p.omega;  // v_{n-1/2}
    const double shear_before = shear_energy();
    const double normal = spring_energy(m) - shear_before;  // at x_n
    stepper.step();
    const double shear = shear_energy();                    // at x_n
    const double e = test::centred_kinetic_energy(p, vx0, vy0, w0) + normal + shear;
    const double e_half = kinetic_energy(p) + normal + shear;  // v_{n+1/2}
    const double e_normal = test::centred_kinetic_energy(p, vx0, vy0, w0) + normal;
    r.max_rel_dev = std::max(r.max_rel_dev, std::abs(e - r.e0) / r.e0);
    r.max_rel_dev_half = std::max(r.max_rel_dev_half, std::abs(e_half - r.e0) / r.e0);
    r.max_rel_dev_normal = std::max(r.max_rel_dev_normal, std::abs(e_normal - r.e0) / r.e0);
    r.max_shear_share = std::max(r.max_shear_share, shear / e);
    r.final_rel_dev = (e - r.e0) / r.e0;
  }
  return r;
}

TEST(EnergyConservation, UndampedBondedLatticeKeepsEnergyWithinTheLeapfrogBound) {
  const EnergyRun r = run_energy(energy_lattice(), 0.0);
  std::printf("dt = %.4g s, omega dt = %.4g, bound (omega dt)^2/4 = %.3g; over %ld steps: "
              "max |dE|/E0 = %.3g (centred), %.3g (half-step KE), %.3g (no shear springs), "
              "final %.3g; shear springs hold up to %.1f %% of E\n",
              r.dt, r.omega_dt, 0.25 * r.omega_dt * r.omega_dt, kSteps, r.max_rel_dev,
              r.max_rel_dev_half, r.max_rel_dev_normal, r.final_rel_dev,
              100.0 * r.max_shear_share);
  EXPECT_LT(r.max_rel_dev, 0.25 * r.omega_dt * r.omega_dt);
  // The measure can fail: the first-order half-step kinetic energy
  // oscillates by ~ omega dt/2 (> 1e-3 here), and leaving the shear springs
  // out loses their share of the energy (the field shears the lattice, so
  // that share is well above 1e-4).
  EXPECT_GT(r.max_rel_dev_half, 0.1 * r.omega_dt);
  EXPECT_GT(r.max_shear_share, 0.01);
  EXPECT_GT(r.max_rel_dev_normal, 0.01);
}

// Local damping 0.1 (PFC alpha) removes of the order of alpha of the energy
// per oscillation: over the ~16 periods of the run the loss is large. The
// same measure that holds 1e-4 above must see it.
TEST(EnergyConservation, LocalDampingDissipatesAndTheMeasureSeesIt) {
  const EnergyRun r = run_energy(energy_lattice(), 0.1);
  std::printf("with local damping 0.1: final (E - E0)/E0 = %.3g\n", r.final_rel_dev);
  EXPECT_LT(r.final_rel_dev, -0.1);
}

}  // namespace
