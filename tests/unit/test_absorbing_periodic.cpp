// The absorbing top of the wave test at normal incidence, on an x-periodic
// hexagonal lattice with the disks free to turn (docs/periodic_boundaries.md#s-waves):
// S (the top's shear dashpot, c_s) and P (its normal one, c_p).
//
// Measured as in test_absorbing.cpp: the column with the absorbing top
// against a reference column twice as tall with a free top, whose echo
// reaches the probe after the window; at a probe a few wavelengths below
// the top, reflection = max |v - v_ref| / max |v_ref|. The boundaries are
// the wave test's own (wave_test_boundaries), the top left out for the
// reference and the free column.
//
// Expected size. The periodic strip is a slice of the infinite lattice, so
// the dashpot's rho_c c 2r per top disk is the medium's own impedance per
// disk; unlike a narrow held column (test_absorbing_rotation.cpp, where the
// end disks' missing bonds leave a 2-4 % mismatch) nothing is left but the
// discreteness, which vanishes with theta = omega a / c, the phase step per
// row (a = sqrt(3) r).
//  P: as for a chain ending in a half-mass disk with a matched dashpot,
//     R = theta^2/16, raised ~1.5x at the peak by the Ricker's energy above
//     f (test_absorbing.cpp). Bound 3 theta^2/16 = 0.07 % at 50 kHz;
//     measured 0.034 %.
//  S: measured 0.19, 0.28, 0.42 and 0.69 % at 35, 50, 70 and 100 kHz: first
//     order in theta (R ~ 0.03 theta), not the chain's theta^2/16 (0.06 % at
//     50 kHz), so the S boundary has a mismatch the chain does not explain.
//     It is not the strip's rotational inertia (giving it back its full
//     value changes R by 0.001 %), nor its held rotation (holding it
//     reflects 0.64 %); giving the strip its full mass reflects 2.7 %. Until
//     it is derived, the bound is the paper's 1 %, met at 50 kHz with a
//     margin of 3.5.
// A free top (R = 1) shows the measure can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;
using bpm::test::max_abs;
using bpm::test::max_abs_difference;

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10, kRho = 2977.0;
constexpr int kAcross = 10;                   // disks per row
constexpr double kHeight = 0.4;               // m, the absorbing column
constexpr double kProbeHeight = 0.15;         // m above the bottom
constexpr double kFrequency = 5e4;            // Hz
constexpr double kAmplitude = 8.8e-3;         // m/s
constexpr double kShiftPeriods = 1.5;
constexpr double kDt = 5e-8;                  // s

enum class Top { Absorbing, Free };

struct Record {
  std::vector<double> v;  // probe velocity along the wave's motion, per step
  double probe_x, probe_y;
};

Record run_column(double height, Polarization pol, Top top, long n_steps) {
  const test::SingleThread one_thread;  // under 8192 balls: one chunk
  const LatticeParams lp{"hexagonal", 2.0 * kR * kAcross, height, kR, kRho,
                         {kKn, kKs, 0.5, test::kUnbreakable, test::kUnbreakable}, 0.5 * kR, true};
  Model m = build_lattice(lp);
  WaveTestParams w{kFrequency, kAmplitude, kShiftPeriods, kDt, n_steps * kDt, {kProbeHeight}, 1,
                   lattice_cp("hexagonal", kKn, kKs, kRho), lattice_cs("hexagonal", kKn, kKs, kRho),
                   1};
  w.polarization = pol;
  auto bcs = wave_test_boundaries(m, w);
  EXPECT_EQ(bcs.size(), 2u);  // bottom and top: a periodic model has no sides
  if (top == Top::Free)
    std::erase_if(bcs, [](const BoundaryCondition& bc) { return bc.group == "top"; });
  Stepper stepper(m, StepSettings{.dt = kDt}, build_boundaries(m, bcs));
  const Box box = bounding_box(m.particles);
  const auto& p = m.particles;
  const auto probe = nearest_ball(p, 0.5 * (box.xmin + box.xmax), box.ymin + kProbeHeight);
  Record r{{}, p.x[probe], p.y[probe]};
  r.v.reserve(n_steps);
  for (long n = 0; n < n_steps; ++n) {
    stepper.step();
    r.v.push_back(pol == Polarization::P ? p.vy[probe] : p.vx[probe]);
  }
  return r;
}

void check_absorption(Polarization pol) {
  const double c = pol == Polarization::P ? lattice_cp("hexagonal", kKn, kKs, kRho)
                                          : lattice_cs("hexagonal", kKn, kKs, kRho);
  const double below_top = kHeight - kProbeHeight;
  // the window holds the whole pulse reflected at the top (half a period
  // of margin) and ends before the reference column's own echo
  const double t_end = 3.5 / kFrequency + (kHeight + below_top) / c;
  ASSERT_LT(t_end, (4.0 * kHeight - kProbeHeight) / c);
  ASSERT_GT(below_top, 2.0 * c / kFrequency) << "probe should be a few wavelengths below the top";
  const long n = static_cast<long>(std::ceil(t_end / kDt));
  const Record ref = run_column(2.0 * kHeight, pol, Top::Free, n);
  const Record abs = run_column(kHeight, pol, Top::Absorbing, n);
  const Record free = run_column(kHeight, pol, Top::Free, n);
  ASSERT_EQ(ref.probe_x, abs.probe_x);
  ASSERT_EQ(ref.probe_y, abs.probe_y);
  const double incoming = max_abs(ref.v);
  const double reflection = max_abs_difference(abs.v, ref.v) / incoming;
  const double free_reflection = max_abs_difference(free.v, ref.v) / incoming;
  const double theta = 2.0 * kPi * kFrequency * std::sqrt(3.0) * kR / c;
  std::printf("%s, periodic hexagonal, rotation free: c = %.1f m/s, incoming peak %.4g m/s "
              "(source %.4g); reflection: absorbing top %.4f %% (theta^2/16 = %.4f %%), "
              "free top %.1f %%\n",
              pol == Polarization::P ? "P" : "S", c, incoming, kAmplitude, 100.0 * reflection,
              100.0 * theta * theta / 16.0, 100.0 * free_reflection);
  if (pol == Polarization::P) EXPECT_LT(reflection, 3.0 * theta * theta / 16.0);
  EXPECT_LT(reflection, 0.01);  // Resende et al.: more than 99 % efficiency
  EXPECT_GT(free_reflection, 0.9);
  // a plane wave reaches the probe at the source's amplitude, less the
  // lattice's dispersion at 50 kHz (~1 %, test_absorbing.cpp)
  EXPECT_NEAR(incoming / kAmplitude, 1.0, 0.05);
}

TEST(AbsorbingPeriodic, SWaveAtNormalIncidenceReflectsUnder1Percent) {
  check_absorption(Polarization::S);
}

TEST(AbsorbingPeriodic, PWaveAtNormalIncidenceReflectsUnder1Percent) {
  check_absorption(Polarization::P);
}

}  // namespace
