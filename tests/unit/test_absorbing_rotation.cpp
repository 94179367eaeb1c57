// The shear dashpot of the absorbing top strip with ball rotation free, on
// the hexagonal lattice (test_absorbing.cpp holds every rotation on the
// rectangular lattice, where the S column is an exact bundle of chains).
//
// Which c_s the dashpot needs. Under a long wave the balls of a hexagonal
// lattice rotate with the material (the moments of the three bond
// directions cancel for any symmetric strain, so the ball rotation takes
// the macroscopic rotation), the shear springs see the symmetric strain
// only, and the shear modulus per unit thickness is mu = 3 (kn + ks) /
// (4 sqrt 3); with rho_c = pi rho / (2 sqrt 3),
//   c_s(free)   = sqrt(3 (kn + ks) / (2 pi rho)),        lattice_cs's value;
// with every rotation held the springs also see the rotation,
//   c_s(locked) = sqrt((3 kn + 9 ks) / (2 pi rho)),      25 % faster here.
// The first is checked against the bonds' energy (extrapolated to a wide
// lattice) and against the arrival of the S pulse between two heights
// (extrapolated likewise); the second tells a wrong formula apart.
//
// Reflection: the dashpot's impedance against the column's, derived and
// measured below (HexagonalSWaveReflectionFollowsTheColumnImpedance).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/analysis/signal.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;
using bpm::test::max_abs;
using bpm::test::max_abs_difference;

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10, kRho = 3438.0;
constexpr double kHeight = 0.4;                   // m, the absorbing column
constexpr double kProbeHeight = 0.15;             // m above the bottom
constexpr double kFarHeight = 0.35;               // m, the second speed section
constexpr double kFrequency = 5e4;                // Hz
constexpr double kAmplitude = 8.8e-3;             // m/s
constexpr double kShiftPeriods = 1.5;
constexpr double kDt = 5e-8;                      // s

enum class Top { Absorbing, Free };

struct Record {
  std::vector<double> far, probe;  // vx of the centre ball of each section, per step
  double probe_x = 0.0, probe_y = 0.0, far_y = 0.0;
  double dashpot = 0.0;            // N s/m, sum of the top strip's x dashpots
};

// The column's own long-wave S speed and impedance, from its bonds: under
// u_x = gamma y with every ball turned by the material rotation -gamma/2,
// a contact of branch d (unit n) stretches by gamma d_y n_x and shears by
// -gamma d_y n_y + gamma (l_i + l_j) / 2 (contact_kernel.hpp), and
//   c^2 = 2 E / (gamma^2 M),  Z = (M / height) c  (N s/m for the whole width)
// with E the springs' energy and M the mass. A narrow column has fewer bonds
// per width than the infinite lattice (its end balls lack neighbours), so
// its c and Z are below lattice_cs's and rho_c c_s W. The uniform field is
// a trial field: the column's real mode (not uniform near its ends) is
// softer, so this c is an upper bound (Rayleigh).
struct LongWave {
  double c, impedance;
};
LongWave column_long_wave(double width, double height) {
  const Model m = test::lattice("hexagonal", width, height, kR, kKn, kKs, kRho);
  const double row = std::sqrt(3.0) * kR;  // lattice.cpp
  const double rows = std::round((bounding_box(m.particles).height() - 2.0 * kR) / row) + 1.0;
  const auto& p = m.particles;
  const auto& law = std::get<LinearBondedLaw>(m.laws[0]).p;
  double e = 0.0, mass = 0.0;  // gamma = 1
  for (std::size_t k = 0; k < m.contacts().size(); ++k) {
    const auto i = m.contacts().i[k], j = m.contacts().j[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
    const double stretch = dy * dx / d, shear = -dy * dy / d + 0.5 * (p.radius[i] + p.radius[j]);
    e += 0.5 * (law.kn * stretch * stretch + law.ks * shear * shear);
  }
  for (double inv : p.inv_mass) mass += 1.0 / inv;
  const double c = std::sqrt(2.0 * e / mass);
  return {c, mass / (rows * row) * c};
}

Record run_hex(double width, double height, Top top_kind, long n_steps) {
  const test::SingleThread one_thread;  // under 8192 balls: one chunk
  Model m = test::lattice("hexagonal", width, height, kR, kKn, kKs, kRho);
  const Box box = bounding_box(m.particles);
  const double rho_c = m.meta.at("rho_continuum_kg_m3").get<double>();
  const Ricker pulse{kFrequency, kAmplitude, kShiftPeriods / kFrequency};
  BoundaryCondition bottom, left, right;
  bottom.group = "bottom";
  bottom.velocity_x = pulse;
  bottom.fixed = kDofY | kDofRot;  // the source row: no rotation, as a rigid platen
  left.group = "left";
  right.group = "right";
  left.fixed = right.fixed = kDofY;  // rotation free everywhere else
  std::vector<BoundaryCondition> bcs{bottom, left, right};
  if (top_kind == Top::Absorbing) {
    BoundaryCondition top;
    top.group = "top";
    top.absorbing = Absorbing{1, rho_c, lattice_cp("hexagonal", kKn, kKs, kRho),
                              lattice_cs("hexagonal", kKn, kKs, kRho)};
    top.bf_depth = strip_bf_depth(m, "top", box.width());
    bcs.push_back(top);
  }
  auto boundaries = build_boundaries(m, bcs);
  Record r;
  for (const auto& b : boundaries.balls) r.dashpot += b.damp_x;
  Stepper stepper(m, StepSettings{.dt = kDt}, std::move(boundaries));
  const auto& p = m.particles;
  const double xc = 0.5 * (box.xmin + box.xmax);
  const auto probe = nearest_ball(p, xc, box.ymin + kProbeHeight);
  const auto far = nearest_ball(p, xc, box.ymin + kFarHeight);
  r.probe_x = p.x[probe];
  r.probe_y = p.y[probe];
  r.far_y = p.y[far];
  for (long n = 0; n < n_steps; ++n) {
    stepper.step();
    r.probe.push_back(p.vx[probe]);
    r.far.push_back(p.vx[far]);
  }
  return r;
}

struct Column {
  double c_measured, reflection, free_reflection, dashpot;
  LongWave long_wave;
};

// A column (2 n + 1) r wide: rows of n balls, the even rows touching the
// left side, the odd the right, so every row has one side ball held in y.
Column run_columns(int balls_per_row) {
  const double width = (2.0 * balls_per_row + 1.0) * kR;
  const double cs = lattice_cs("hexagonal", kKn, kKs, kRho);
  const double below_top = kHeight - kProbeHeight;
  // the window holds the pulse reflected at the top and ends before the
  // reference column's own top echo (as in test_absorbing.cpp)
  const double t_end = 3.5 / kFrequency + (kHeight + below_top) / (0.9 * cs);
  EXPECT_LT(t_end, (4.0 * kHeight - kFarHeight) / cs);
  EXPECT_GT(below_top, 2.0 * cs / kFrequency);
  const long n = static_cast<long>(std::ceil(t_end / kDt));
  const Record ref = run_hex(width, 2.0 * kHeight, Top::Free, n);
  const Record abs = run_hex(width, kHeight, Top::Absorbing, n);
  const Record free = run_hex(width, kHeight, Top::Free, n);
  EXPECT_EQ(ref.probe_x, abs.probe_x);
  EXPECT_EQ(ref.probe_y, abs.probe_y);
  Column c;
  // S speed: the lag of the far record behind the probe's, over the
  // distance between their balls (both well away from the source row)
  c.c_measured = (ref.far_y - ref.probe_y) / xcorr_lag(ref.probe, ref.far, kDt);
  const double incoming = max_abs(ref.probe);
  c.reflection = max_abs_difference(abs.probe, ref.probe) / incoming;
  c.free_reflection = max_abs_difference(free.probe, ref.probe) / incoming;
  c.dashpot = abs.dashpot;
  c.long_wave = column_long_wave(width, 2.0 * kHeight);
  return c;
}

}  // namespace

// The formula's c_s is the wide lattice's: the bond-energy speed of
// columns 10, 20 and 40 balls wide, whose deficit is one row end's missing
// bonds over n balls (c^2 = c_s^2 (1 - b / n)), extrapolates to it.
TEST(AbsorbingRotationFree, HexagonalLongWaveSpeedIsTheFreeRotationOne) {
  const double cs = lattice_cs("hexagonal", kKn, kKs, kRho);
  const double cs_locked = std::sqrt((3.0 * kKn + 9.0 * kKs) / (2.0 * kPi * kRho));
  const double c10 = column_long_wave(21.0 * kR, 0.4).c, c20 = column_long_wave(41.0 * kR, 0.4).c;
  const double c40 = column_long_wave(81.0 * kR, 0.4).c;
  // c^2 linear in 1/n: two widths give the limit, the third checks the form
  const double c_inf = std::sqrt(2.0 * c20 * c20 - c10 * c10);
  const double c_inf2 = std::sqrt(2.0 * c40 * c40 - c20 * c20);
  std::printf("bond-energy c: n=10 %.2f, 20 %.2f, 40 %.2f m/s -> %.3f / %.3f; c_s %.3f "
              "(locked %.1f)\n", c10, c20, c40, c_inf, c_inf2, cs, cs_locked);
  // What is left: the top and bottom rows' missing bonds, the same for every
  // width, about one row pair in the 347 rows of 0.4 m (measured -0.12 % in c)
  EXPECT_NEAR(c_inf / cs, 1.0, 2e-3);
  EXPECT_NEAR(c_inf2 / c_inf, 1.0, 1e-6);  // exact bond counting: linear in 1/n
}

// Measured S speed and reflection of the absorbing top, rotation free, in
// columns 10 and 20 balls wide. The reflection is far above the rectangular
// chain's 0.18 % (test_absorbing.cpp), and it is not the rotation: the
// dashpot carries the wide lattice's impedance rho_c c_s W, and a narrow
// column's is lower (fewer bonds and less mass per width at its ends, and
// a mode that relaxes there), so the top reflects
//   R = (Z_d - Z) / (Z_d + Z),  Z = (M / height) c_measured,
// 4.3 % at 10 balls and 2.2 % at 20, falling as 1/n to the chain's
// theta^2/16 of a wide specimen. Measured: 4.366 % (predicted 4.340 %) and
// 2.234 % (2.192 %); the 1e-3 budget is the chain's own reflection,
// theta^2/16 = 0.07 %, raised ~1.5x by the Ricker's tail above f.
TEST(AbsorbingRotationFree, HexagonalSWaveReflectionFollowsTheColumnImpedance) {
  const double cs = lattice_cs("hexagonal", kKn, kKs, kRho);
  const double theta = 2.0 * kPi * kFrequency * std::sqrt(3.0) * kR / cs;
  std::vector<double> c_measured;
  for (int n : {10, 20}) {
    const Column c = run_columns(n);
    const double z = c.dashpot, zc = c.long_wave.impedance * c.c_measured / c.long_wave.c;
    const double r_pred = std::abs(z - zc) / (z + zc);
    std::printf("hex S, rotation free, %d balls/row: c measured %.2f m/s (%+.3f %% of c_s, "
                "%+.3f %% of the column's bound %.2f); dashpot %.5g vs column Z %.5g N s/m; "
                "reflection %.4f %% (predicted %.4f %%, theta^2/16 %.4f %%), free %.1f %%\n",
                n, c.c_measured, 100.0 * (c.c_measured / cs - 1.0),
                100.0 * (c.c_measured / c.long_wave.c - 1.0), c.long_wave.c, z, zc,
                100.0 * c.reflection, 100.0 * r_pred, 100.0 * theta * theta / 16.0,
                100.0 * c.free_reflection);
    // the Rayleigh bound, and how far below it the relaxed mode lies: its
    // end effect, measured 0.68 % at 10 balls and 0.35 % at 20
    EXPECT_LT(c.c_measured, c.long_wave.c);
    EXPECT_GT(c.c_measured, 0.99 * c.long_wave.c);
    EXPECT_NEAR(c.reflection, r_pred, 1e-3);
    EXPECT_GT(c.free_reflection, 0.9);  // the measure can fail: a free top reflects all
    c_measured.push_back(c.c_measured);
  }
  // the measured speed, its 1/n end effect extrapolated away, is the
  // dashpot's c_s (25 % below the locked value): measured -0.09 %, within
  // the group delay of the discrete lattice at 50 kHz, ~theta^2/8 = 0.14 %
  const double c_wide = std::sqrt(2.0 * c_measured[1] * c_measured[1] -
                                  c_measured[0] * c_measured[0]);
  std::printf("measured c_s extrapolated to a wide lattice: %.2f m/s (%+.3f %% of c_s)\n", c_wide,
              100.0 * (c_wide / cs - 1.0));
  EXPECT_NEAR(c_wide / cs, 1.0, 2.5e-3);
}
