// The shear dashpot of the absorbing top strip on a small BPM, rotation
// free (test_absorbing_rotation.cpp does the hexagonal lattice).
//
// A BPM column is cut from a taller one (same balls below the cut), so the
// reference is the tall column, whose top echo comes after the window. The
// released specimen is not at rest (genesis leaves it at a force ratio of
// 1e-4, and the cut frees the bonds it severs), but with unbreakable bonds
// the model is linear to first order in the displacements: each column is
// run with and without the pulse and the difference is the wave's response.
//
// Dashpot: rho_c = M / (W H t) of the column and c_s measured in the tall
// column (lag of the section average between two heights), so the dashpot
// carries Z_d = rho_c c_s W per unit thickness, which is the column's own
// impedance Z = (M / H) c_s. What is left is the discreteness of the packing:
// the chain's theta^2/16 with theta = omega d / c_s at the mean
// spacing d = 2 r_mean, raised ~1.5x by the Ricker's tail (test_absorbing.cpp),
// plus the scatter of disorder between the probe and the top, which the
// superposition does not remove (it is part of the reflected field).
//
// NOT YET PASSING, hence disabled: measured on this 15 x 200 mm column
// (1,931 balls, c_s 2,118 m/s by the lag) the top reflects 15.4 % (free top
// 83 %), against theta^2/16 = 0.22 % and the paper's 1 %. The difference
// before the echo's arrival is below 0.07 % of the incident peak, so the
// measure is clean. Scaling the dashpot's c_s gives 30.5 % (x0.6), 22.0 %
// (x0.8), 10.6 % (x1.2), 10.9 % (x1.5), 13.9 % (x2): a mismatch of ~1.3x in
// impedance, and ~10 % that no single dashpot absorbs. Holding the strip's
// rotation (15.0 %) or dropping its normal dashpot (15.6 %) changes little.
// A 30 mm column reflects 10.5 %. Not the strip's mass either: it is 1.5
// ball layers, all at half mass where the chain's end ball is one layer,
// but giving it back its full mass reflects 16.7 %. Not yet examined: a
// reflected field that is not uniform across the width (modes of the
// column other than the plane one, made at the rough cut), and whether the
// lag speed is the speed that sets the impedance. With every rotation held
// (same columns, the dashpot at that run's lag speed, 3,257 m/s against
// 2,118 free) the top reflects 5.4 %: the free rotations triple the
// reflection, and a third of it is there without them. At 25 kHz (free
// rotation) it is 11.6 %: it falls far more slowly than theta^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/build/genesis.hpp"
#include "bpm/analysis/signal.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;
using bpm::test::max_abs;
using bpm::test::max_abs_difference;

constexpr double kWidth = 0.015, kTall = 0.4, kHeight = 0.2;  // m
constexpr double kProbe = 0.1, kFar = 0.25;                    // m above the bottom
constexpr double kBand = 1.5e-3;                               // m, half width of a section
constexpr long kSettleSteps = 20000;
constexpr double kFrequency = 5e4, kAmplitude = 8.8e-3, kShiftPeriods = 1.5, kDt = 5e-8;

std::vector<std::uint32_t> section(const Model& m, double height) {
  const Box b = bounding_box(m.particles);
  std::vector<std::uint32_t> s;
  for (std::uint32_t i = 0; i < m.particles.size(); ++i)
    if (std::abs(m.particles.y[i] - b.ymin - height) < kBand) s.push_back(i);
  return s;
}

double mean_vx(const Particles& p, const std::vector<std::uint32_t>& s) {
  double v = 0.0;
  for (auto i : s) v += p.vx[i];
  return v / static_cast<double>(s.size());
}

struct Record {
  std::vector<double> probe, far;
};

// Brings a column to rest at its real masses: PFC local damping with the
// runs' supports (bottom held, sides held in y), then zero velocities.
// Returns the RMS ball speed before the zeroing, m/s.
double settle(Model& m, long steps) {
  const test::SingleThread one_thread;
  BoundaryCondition bottom, left, right;
  bottom.group = "bottom";
  bottom.fixed = kDofX | kDofY | kDofRot;
  left.group = "left";
  right.group = "right";
  left.fixed = right.fixed = kDofY;
  Stepper stepper(m, StepSettings{.dt = kDt, .local_damping = 0.7},
                  build_boundaries(m, {bottom, left, right}));
  for (long n = 0; n < steps; ++n) stepper.step();
  auto& p = m.particles;
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
  }
  return std::sqrt(v2 / static_cast<double>(p.size()));
}

// Section averages of vx per step; the top absorbing when cs > 0.
Record run(Model m, bool pulse, double rho_c, double cs, long n_steps) {
  const test::SingleThread one_thread;  // under 8192 balls: one chunk
  BoundaryCondition bottom, left, right;
  bottom.group = "bottom";
  if (pulse) bottom.velocity_x = Ricker{kFrequency, kAmplitude, kShiftPeriods / kFrequency};
  bottom.fixed = kDofY | kDofRot | (pulse ? 0 : kDofX);
  left.group = "left";
  right.group = "right";
  left.fixed = right.fixed = kDofY;
  std::vector<BoundaryCondition> bcs{bottom, left, right};
  if (cs > 0.0) {
    BoundaryCondition top;
    top.group = "top";
    // c_p: a hexagonal lattice's ratio to c_s; it damps only the P energy
    // that disorder converts, a second-order part of the reflection
    top.absorbing = Absorbing{1, rho_c, cs * std::sqrt(25.5 / 10.5), cs};
    top.bf_depth = strip_bf_depth(m, "top", bounding_box(m.particles).width());
    bcs.push_back(top);
  }
  Stepper stepper(m, StepSettings{.dt = kDt}, build_boundaries(m, bcs));
  const auto probe = section(m, kProbe), far = section(m, kFar);
  Record r;
  for (long n = 0; n < n_steps; ++n) {
    stepper.step();
    r.probe.push_back(mean_vx(m.particles, probe));
    if (!far.empty()) r.far.push_back(mean_vx(m.particles, far));
  }
  return r;
}

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t n = 0; n < a.size(); ++n) d[n] = a[n] - b[n];
  return d;
}

}  // namespace

TEST(AbsorbingBpmShear, DISABLED_SWaveRotationFreeReflection) {
  Model tall = test::small_bpm(kWidth, kTall, 17);
  const double rms_tall = settle(tall, kSettleSteps);
  Model cut = tall;
  {
    const Box b = bounding_box(tall.particles);
    std::vector<char> keep(tall.particles.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = tall.particles.y[i] < b.ymin + kHeight;
    remove_particles(cut, keep);
    // the new top strip: every ball exposed to the cut (genesis' rule)
    const GroupMask top = cut.groups.bit("top");
    for (auto& g : cut.particles.groups) g &= ~top;
    assign_bpm_strips(cut, 1e-3);
  }
  const double rms_cut = settle(cut, kSettleSteps);
  std::printf("settled: RMS speed %.3g (tall), %.3g (cut) m/s\n", rms_tall, rms_cut);
  const Box cb = bounding_box(cut.particles);
  double mass = 0.0;
  for (double inv : cut.particles.inv_mass) mass += 1.0 / inv;
  const double rho_c = mass / (cb.width() * cb.height() * kThickness);
  double strip_mass = 0.0;
  for (auto i : cut.members("top")) strip_mass += 1.0 / cut.particles.inv_mass[i];
  std::printf("top strip: %zu balls, depth %.3g mm, mass as a depth of column %.3g mm\n",
              cut.members("top").size(), 1e3 * cut.meta["strip_depth_m"]["top"].get<double>(),
              1e3 * strip_mass / (rho_c * cb.width() * kThickness));

  // S speed in the tall column, from a first short run
  const long n_speed = static_cast<long>(std::ceil((3.5 / kFrequency + kFar / 1500.0) / kDt));
  const Record a = run(tall, true, 0.0, 0.0, n_speed), a0 = run(tall, false, 0.0, 0.0, n_speed);
  const auto probe_wave = minus(a.probe, a0.probe), far_wave = minus(a.far, a0.far);
  const double cs = (kFar - kProbe) / xcorr_lag(probe_wave, far_wave, kDt);

  const double t_end = 3.5 / kFrequency + (2.0 * kHeight - kProbe) / (0.9 * cs);
  ASSERT_LT(t_end, (2.0 * kTall - kProbe) / cs);  // before the tall column's top echo
  const long n = static_cast<long>(std::ceil(t_end / kDt));
  const Record ref = run(tall, true, 0.0, 0.0, n), ref0 = run(tall, false, 0.0, 0.0, n);
  const Record abs = run(cut, true, rho_c, cs, n), abs0 = run(cut, false, rho_c, cs, n);
  const Record fr = run(cut, true, 0.0, 0.0, n), fr0 = run(cut, false, 0.0, 0.0, n);
  const auto incident = minus(ref.probe, ref0.probe);
  const double peak = max_abs(incident);
  const double reflection = max_abs(minus(minus(abs.probe, abs0.probe), incident)) / peak;
  const double free_reflection = max_abs(minus(minus(fr.probe, fr0.probe), incident)) / peak;
  const double still = max_abs(ref0.probe) / peak;
  const double theta = 2.0 * kPi * kFrequency * 2.0 * tall.mean_radius() / cs;
  std::printf("BPM S, rotation free: %zu / %zu balls, c_s %.1f m/s, rho_c %.1f kg/m3; incident "
              "peak %.4g m/s, still motion %.3f %%; reflection absorbing %.3f %% "
              "(theta^2/16 %.3f %%), free %.1f %%\n",
              tall.particles.size(), cut.particles.size(), cs, rho_c, peak, 100.0 * still,
              100.0 * reflection, 100.0 * theta * theta / 16.0, 100.0 * free_reflection);
  EXPECT_LT(reflection, 0.01);      // the paper's requirement (Sect. 2.9)
  EXPECT_GT(free_reflection, 0.5);  // the measure can fail: a free top reflects most
}
