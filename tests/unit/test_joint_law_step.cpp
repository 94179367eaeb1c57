// The joint's bilinear law (laws.hpp, Resende et al. 2010 Fig. 8) as the
// real Stepper applies it: two balls, one held, the other driven at
// prescribed velocities down through the knee U* = d_radius r_min and back up
// above it, while sliding sideways. At every step the held ball's resultant
// (the contact force on it) is compared with the law written out here:
//   Fn = d_ki kn U                      for 0 < U <= U*
//   Fn = kn (d_ki U* + d_kf (U - U*))   for U > U*
//   Fs <- clamp(Fs + ks_b vt dt, -mu Fn, mu Fn),  ks_b = d_ki ks or d_kf ks
// with d_kf != 1, so that the second branch's stiffness is not the rock's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bpm/core/boundary.hpp"
#include "bpm/core/stepper.hpp"

namespace {

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = kKn / 2.5;  // m, N/m, N/m
constexpr double kDki = 0.2, kDkf = 0.6, kDradius = 0.1, kMu = 0.3;
constexpr double kDt = 1e-8;  // s, well below dt_crit ~ 3e-7 s of these balls
constexpr int kDown = 3000, kUp = 2600, kHold = 200;  // steps of each phase
constexpr double kUstar = kDradius * kR;
constexpr double kVy = 2.0 * kUstar / (kDown * kDt);  // m/s: down to about 2 U*, up to 0.27 U*
constexpr double kVx = 0.4;                            // m/s, sideways throughout

double vy_of(double t) {
  if (t < kDown * kDt) return -kVy;
  if (t < (kDown + kUp) * kDt) return kVy;
  return 0.0;
}

}  // namespace

TEST(JointLawStep, ForceFollowsTheBilinearLawThroughTheKneeAndBack) {
  bpm::Model m;
  m.laws.push_back(bpm::LinearBondedLaw{{kKn, kKs, 0.5, 1e30, 1e30}});
  m.laws.push_back(bpm::JointBilinearLaw{{kKn, kKs, kDki, kDkf, kDradius, kMu}});
  const auto lo = m.groups.add("joint_lower"), up = m.groups.add("joint_upper");
  m.pair_rules.push_back({lo, up, 1});
  m.particles.add(0.0, 0.0, kR, 3150.0, lo);
  m.particles.add(0.0, 2.0 * kR - 0.01 * kUstar, kR, 3150.0, up);  // touching: a small overlap
  bpm::BoundaryCondition held{.group = "joint_lower", .fixed = bpm::kDofX | bpm::kDofY | bpm::kDofRot};
  bpm::BoundaryCondition driven{.group = "joint_upper", .fixed = bpm::kDofRot};
  driven.velocity_x = [](double) { return kVx; };
  driven.velocity_y = vy_of;
  bpm::Stepper s(m, {.dt = kDt, .skin = 0.2 * kR}, bpm::build_boundaries(m, {held, driven}));
  auto& p = m.particles;
  // ball 0 (the lower) is i of the contact: the force on i is -Fn n + Fs t,
  // n from i to j, t = (-ny, nx) (contact_kernel.hpp)
  const std::uint32_t a = p.y[0] < p.y[1] ? 0 : 1, b = 1 - a;
  double fs_ref = 0.0, peak = 0.0, max_u = 0.0, max_dev_n = 0.0, max_dev_s = 0.0;
  int knee_unloading = 0, slipping = 0, hard_steps = 0;
  bool was_hard = false;
  for (int k = 0; k < kDown + kUp + kHold; ++k) {
    // the geometry and velocities the step computes its forces from
    const double dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a], d = std::hypot(dx, dy);
    const double nx = dx / d, ny = dy / d, u = 2.0 * kR - d;
    const double vt = -(p.vx[b] - p.vx[a]) * ny + (p.vy[b] - p.vy[a]) * nx;
    s.step();
    const bool hard = u > kUstar;
    const double fn_ref = hard ? kKn * (kDki * kUstar + kDkf * (u - kUstar)) : kDki * kKn * u;
    const double trial = fs_ref + (hard ? kDkf : kDki) * kKs * vt * kDt;
    fs_ref = std::clamp(trial, -kMu * fn_ref, kMu * fn_ref);
    slipping += trial != fs_ref;
    hard_steps += hard;
    knee_unloading += was_hard && !hard;  // back on the first branch from the second
    was_hard = hard;
    const double fn = -(p.fx[a] * nx + p.fy[a] * ny), fs = -p.fx[a] * ny + p.fy[a] * nx;
    max_dev_n = std::max(max_dev_n, std::abs(fn - fn_ref));
    max_dev_s = std::max(max_dev_s, std::abs(fs - fs_ref));
    peak = std::max(peak, fn_ref);
    max_u = std::max(max_u, u);
  }
  std::printf("peak Fn %.4g N, max U/U* %.3f, %d steps on the second branch, %d sliding; "
              "max |dFn| %.2e, max |dFs| %.2e of the peak\n",
              peak, max_u / kUstar, hard_steps, slipping, max_dev_n / peak, max_dev_s / peak);
  // the run went through the knee and came back below it, sliding at the end
  EXPECT_GT(max_u, 1.9 * kUstar);
  EXPECT_GT(hard_steps, 1000);
  EXPECT_EQ(knee_unloading, 1) << "unloading crosses the knee once";
  EXPECT_GT(slipping, 0) << "the Coulomb limit is reached while unloading";
  // The step and the law above do the same arithmetic in a different order:
  // Fn differs by round-off (~1e-16 of Fn); Fs is summed over ~6000 steps,
  // each adding ~1e-16 of |Fs|, so at most ~6e-13 of the peak (measured: 2.8e-15
  // and 2.6e-16). 1e-12 of the peak
  // normal force is far below the kinks a wrong branch stiffness makes
  // (d_kf - d_ki = 0.4 of kn: over 1e-2 of the peak within a few steps).
  EXPECT_LT(max_dev_n, 1e-12 * peak);
  EXPECT_LT(max_dev_s, 1e-12 * peak);
}
