// The uniaxial test (uniaxial.hpp) on a hexagonal lattice against the
// lattice's closed-form plane moduli (docs/hexagonal_elasticity.md):
//   lambda = sqrt3 (kn - ks) / 4,  mu = sqrt3 (kn + ks) / 4   (per unit thickness)
//   E = 4 mu (lambda + mu) / (lambda + 2 mu) = 2 sqrt3 kn (kn + ks) / (3 kn + ks)
//   nu = lambda / (lambda + 2 mu) = (kn - ks) / (3 kn + ks)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "bpm/build/lattice.hpp"
#include "bpm/scenarios/uniaxial.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kR = 0.5e-3, kKn = 6.2e10;  // m, N/m
constexpr int kCols = 16, kRows = 96;        // even rows: n balls, odd rows: n - 1

double hex_E(double kn, double ks) {
  return 2.0 * std::sqrt(3.0) * kn * (kn + ks) / ((3.0 * kn + ks) * bpm::kThickness);
}
double hex_nu(double kn, double ks) { return (kn - ks) / (3.0 * kn + ks); }

struct Measured {
  double E_reported, nu_reported;  // run_uniaxial's strip-based values
  double E_interior, nu_interior;  // affine fit and Love stress of the central region
  double sxx_over_syy;             // interior lateral stress, should vanish
  double geometry;                 // (n-1)/n * H0/(H0-2r), docs/hexagonal_elasticity.md
  bool converged;
};

Measured run_hex(double ks, int rows, double ratio) {
  bpm::test::SingleThread one;
  // width 2 r n exactly; height so that `rows` rows fit (the top row is then odd)
  const double w = 2.0 * kR * kCols, h = 2.0 * kR + (rows - 1 + 0.1) * std::sqrt(3.0) * kR;
  auto m = bpm::test::lattice("hexagonal", w, h, kR, kKn, ks, 3000.0);
  std::map<std::uint32_t, std::pair<double, double>> x0;
  for (std::size_t i = 0; i < m.particles.size(); ++i)
    x0[m.particles.id[i]] = {m.particles.x[i], m.particles.y[i]};
  const auto b0 = bpm::bounding_box(m.particles);
  const auto p = bpm::UniaxialParams::from_json(
      {{"mode", "uniaxial"}, {"stresses_Pa", {1e7, 2e7}}, {"equilibrium_ratio", ratio},
       {"damping", 0.7}, {"max_steps_per_increment", 2000000},
       {"static_solver", "local_damping"}});  // the solver the budget below was measured with
  const auto r = bpm::run_uniaxial(m, p);
  Measured out{};
  out.converged = true;
  for (const auto& row : r["curve"]) out.converged &= row["converged"].get<bool>();
  out.E_reported = r["E_tangent_mean_Pa"];
  out.nu_reported = r["nu_mean"];
  out.geometry = (kCols - 1.0) / kCols * b0.height() / (b0.height() - 2.0 * kR);

  // interior: balls whose initial centre is more than a quarter of the width
  // from the sides and a quarter of the height from the ends
  const auto& pt = m.particles;
  const double xc = 0.5 * (b0.xmin + b0.xmax), yc = 0.5 * (b0.ymin + b0.ymax);
  std::vector<char> inner(pt.size(), 0);
  // least squares u = A (X - Xc) + b on the inner balls, per component
  double sxx = 0, syy = 0, sxy = 0, n = 0, su[2] = {0, 0}, sxu[2] = {0, 0}, syu[2] = {0, 0};
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < pt.size(); ++i) {
    const auto [X, Y] = x0.at(pt.id[i]);
    if (std::abs(X - xc) > 0.25 * b0.width() || std::abs(Y - yc) > 0.25 * b0.height()) continue;
    inner[i] = 1;
    const double dx = X - xc, dy = Y - yc, u[2] = {pt.x[i] - X, pt.y[i] - Y};
    n += 1, sx += dx, sy += dy, sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
    for (int c = 0; c < 2; ++c) su[c] += u[c], sxu[c] += dx * u[c], syu[c] += dy * u[c];
  }
  // centred normal equations (2 x 2 for the gradient)
  const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  const double det = cxx * cyy - cxy * cxy;
  double grad[2][2];
  for (int c = 0; c < 2; ++c) {
    const double bx = sxu[c] - sx * su[c] / n, by = syu[c] - sy * su[c] / n;
    grad[c][0] = (bx * cyy - by * cxy) / det;
    grad[c][1] = (by * cxx - bx * cxy) / det;
  }
  const double eps_y = -grad[1][1], eps_x = grad[0][0];  // compression positive, extension positive
  // Love stress over the inner balls, half of each contact to each ball, each
  // ball's Voronoi cell 2 sqrt3 r^2 t; compression positive
  const auto* law = std::get_if<bpm::LinearBondedLaw>(&m.laws[0]);
  double s_xx = 0, s_yy = 0, balls = 0;
  for (std::size_t i = 0; i < pt.size(); ++i) balls += inner[i];
  for (std::size_t k = 0; k < m.contacts().size(); ++k) {
    const auto a = m.contacts().i[k], b = m.contacts().j[k];
    const double share = 0.5 * (inner[a] + inner[b]);
    if (share == 0.0) continue;
    const double lx = pt.x[b] - pt.x[a], ly = pt.y[b] - pt.y[a], d = std::hypot(lx, ly);
    const double nx = lx / d, ny = ly / d;
    const double fn = law->p.kn * (pt.radius[a] + pt.radius[b] - d), fs = m.contacts().shear_force[k];
    const double fx = fn * nx + fs * ny, fy = fn * ny - fs * nx;  // on b from a
    s_xx += share * fx * lx;
    s_yy += share * fy * ly;
  }
  const double area = balls * 2.0 * std::sqrt(3.0) * kR * kR * bpm::kThickness;
  s_xx /= area;
  s_yy /= area;
  out.E_interior = s_yy / eps_y;
  out.nu_interior = eps_x / eps_y;
  out.sxx_over_syy = s_xx / s_yy;
  return out;
}

}  // namespace

// Error budget (the specimen: 16 columns, 96 rows, H/W = 5.1; loads 10 and
// 20 MPa, strain ~2e-4):
//   - relaxation: at a force ratio of 1e-6 every result moves by < 1e-4 from
//     its value at 1e-5 (measured), so by well under 1e-5 from equilibrium;
//   - geometric non-linearity: positions change by the strain, ~2e-4, and the
//     Love stress uses the deformed branch vectors: up to ~2e-4 on E;
//   - ends: the held bottom row and the top row restrain the lateral
//     expansion; the disturbance decays as ~exp(-2 pi y / W) into the
//     specimen (nu of the central disks is 5.9e-3 off at H/W = 2.6 and
//     1.1e-4 at 5.1), so ~1e-4 at the central region's edge, H/4 = 1.3 W in;
//   - sides (ks != kn only): a layer a few disks deep relaxes at the free
//     sides; the central region starts W/4 = 8 r inside them.
// So 1e-3 on E and 5e-4 on nu for the central region, and 3e-4 on E and 1e-4
// on nu where the lattice is exactly affine (ks = kn) and only the first two
// terms apply. The relaxation term is measured with local damping, which
// this test uses. Under FIRE (docs/static_solver.md) the exactly affine
// case ends 3.3e-4 high on the strip-based E and -1.0e-4 on nu, at 1e-6 and
// at 1e-7 alike, so not a residual; most likely another equilibrium of the
// incremental shear springs, whose state depends on the path by terms of
// the order of the strain (2e-4); not traced further. Measured: E -5.9e-4, -3.1e-4, -2.0e-4 and nu +1.1e-4, +1.3e-4,
// +2e-5 at ks/kn = 0, 0.4, 1; strip-based at ks = kn: E 0.0, nu 2e-5.
TEST(HexElasticity, UniaxialTestMeetsTheLatticeModuli) {
  for (double ks_over_kn : {0.0, 0.4, 1.0}) {
    SCOPED_TRACE("ks/kn = " + std::to_string(ks_over_kn));
    const double ks = ks_over_kn * kKn, e = hex_E(kKn, ks), nu = hex_nu(kKn, ks);
    const auto q = run_hex(ks, kRows, 1e-6);
    std::printf("ks/kn %.1f: E %.5g Pa, strip-based E/(E g) - 1 %+.2e, nu - nu_hex %+.2e; "
                "central E/E_hex - 1 %+.2e, nu - nu_hex %+.2e, sxx/syy %+.1e\n",
                ks_over_kn, e, q.E_reported / (e * q.geometry) - 1, q.nu_reported - nu,
                q.E_interior / e - 1, q.nu_interior - nu, q.sxx_over_syy);
    ASSERT_TRUE(q.converged);
    EXPECT_NEAR(q.E_interior / e, 1.0, 1e-3);
    EXPECT_NEAR(q.nu_interior, nu, 5e-4);
    // uniaxial: no lateral stress in the middle (the end terms above, relative to sigma_yy)
    EXPECT_NEAR(q.sxx_over_syy, 0.0, 5e-4);
    if (ks_over_kn == 1.0) {
      // exactly affine: run_uniaxial's own E and nu, with the two exact
      // geometric factors of docs/hexagonal_elasticity.md
      EXPECT_NEAR(q.E_reported / (e * q.geometry), 1.0, 3e-4);
      EXPECT_NEAR(q.nu_reported, 0.0, 1e-4);
    }
  }
}

// The formulas' limits (docs/hexagonal_elasticity.md): ks = 0 gives
// E = 2 kn/sqrt3, nu = 1/3; ks = kn gives E = sqrt3 kn, nu = 0; and E, nu
// follow from lambda, mu as for any isotropic plane medium.
TEST(HexElasticity, FormulaLimits) {
  EXPECT_NEAR(hex_E(kKn, 0.0), 2.0 * kKn / std::sqrt(3.0), 1e-15 * kKn);
  EXPECT_NEAR(hex_nu(kKn, 0.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(hex_E(kKn, kKn), std::sqrt(3.0) * kKn, 1e-15 * kKn);
  EXPECT_EQ(hex_nu(kKn, kKn), 0.0);
  const double ks = 0.4 * kKn, lam = std::sqrt(3.0) * (kKn - ks) / 4, mu = std::sqrt(3.0) * (kKn + ks) / 4;
  EXPECT_NEAR(hex_E(kKn, ks), 4 * mu * (lam + mu) / (lam + 2 * mu), 1e-14 * kKn);
  EXPECT_NEAR(hex_nu(kKn, ks), lam / (lam + 2 * mu), 1e-15);
}
