// The viscous (Lysmer-Kuhlemeyer) absorbing top strip at normal incidence
// (Resende et al. 2010, Sect. 2.9: more than 99 % efficiency, P and S).
//
// Set-up: a narrow column of the rectangular lattice, 10 balls wide, with
// laterally held sides. A Ricker pulse is injected by a prescribed velocity
// of the bottom strip and travels up. The column is then exactly a bundle of
// 1D chains:
//   P (vertical motion, sides held in x): springs kn, c_p = sqrt(4 kn/(pi rho));
//   S (horizontal motion, sides held in y, every rotation held): springs ks,
//     c_s = sqrt(4 ks/(pi rho)).
// The reflection is measured against a reference column twice as tall (free
// top), from which no reflection reaches the probe within the window: at a
// probe a few wavelengths below the absorbing top,
//   reflection = max |v_absorbing - v_reference| / max |v_reference|.
//
// Expected size: for a chain of spacing a ending in a half-mass ball with a
// dashpot Z = sqrt(k m) (which is what bf_depth rho_continuum c 2r gives for
// this lattice), the reflection coefficient of a harmonic wave of phase step
// theta = q a per ball is R = (cos(theta/2) - 1)/(cos(theta/2) + 1) ~ -theta^2/16.
// At the pulse's 50 kHz, theta = 0.09 (P) and 0.14 (S): R ~ 0.05 % and 0.1 %;
// the spectrum's tail up to ~3f raises the peak reflection a little. The
// paper's 1 % is the requirement; the free top (R = 1) is the check that the
// measure can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/core/io.hpp"
#include "bpm/analysis/signal.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;
using bpm::test::max_abs;
using bpm::test::max_abs_difference;

// The paper's rectangular packing (Table 1), with ks = kn/2.5 for the S wave.
constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10, kRho = 3438.0;
constexpr double kWidth = 20.0 * kR;          // 10 balls
constexpr double kHeight = 0.4;               // m, the absorbing column
constexpr double kProbeHeight = 0.15;         // m above the bottom
constexpr double kFrequency = 5e4;            // Hz
constexpr double kAmplitude = 8.8e-3;         // m/s (0.1 MPa, docs/paper.md)
constexpr double kShiftPeriods = 1.5;
constexpr double kDt = 5e-8;                  // s, the paper's step

enum class Wave { P, S };
enum class Top { Absorbing, Free };

struct ColumnRun {
  std::vector<double> v;  // probe velocity along the wave's motion, per step
  double probe_x, probe_y;
  long probe_row, rows;   // the probe's row above the driven bottom row, and the column's rows
};

// The column is a bundle of identical 1D chains (header): the same chain,
// integrated here on its own (masses m = rho pi r^2 t, springs k, the bottom
// mass driven by the pulse's velocity, the same central differences and dt),
// is an independent reference for the pulse that reaches the probe. Its peak
// velocity at the probe's row over n steps; the top end is free.
double chain_peak(double k, long rows, long probe_row, long n_steps) {
  const double m = kRho * kPi * kR * kR * kThickness;
  const Ricker pulse{kFrequency, kAmplitude, kShiftPeriods / kFrequency};
  std::vector<double> u(rows, 0.0), v(rows, 0.0), f(rows, 0.0);
  double peak = 0.0;
  for (long n = 0; n < n_steps; ++n) {
    for (long i = 1; i < rows; ++i) {
      f[i] = -k * (u[i] - u[i - 1]);
      if (i + 1 < rows) f[i] += k * (u[i + 1] - u[i]);
    }
    v[0] = pulse((n + 0.5) * kDt);
    u[0] += v[0] * kDt;
    for (long i = 1; i < rows; ++i) {
      v[i] += f[i] * kDt / m;
      u[i] += v[i] * kDt;
    }
    peak = std::max(peak, std::abs(v[probe_row]));
  }
  return peak;
}

double wave_speed(Wave w) {
  return w == Wave::P ? lattice_cp("rectangular", kKn, kKs, kRho)
                      : lattice_cs("rectangular", kKn, kKs, kRho);
}

ColumnRun run_column(double height, Wave wave, Top top_kind, long n_steps) {
  const test::SingleThread one_thread;  // at most 6000 balls: one chunk
  Model m = test::lattice("rectangular", kWidth, height, kR, kKn, kKs, kRho);
  const Box box = bounding_box(m.particles);
  const double rho_c = m.meta.at("rho_continuum_kg_m3").get<double>();
  const double cp = lattice_cp("rectangular", kKn, kKs, kRho);
  const double cs = lattice_cs("rectangular", kKn, kKs, kRho);
  const Ricker pulse{kFrequency, kAmplitude, kShiftPeriods / kFrequency};
  std::vector<BoundaryCondition> bcs;
  BoundaryCondition bottom, left, right;
  bottom.group = "bottom";
  left.group = "left";
  right.group = "right";
  if (wave == Wave::P) {
    bottom.velocity_y = pulse;
    bottom.fixed = kDofX | kDofRot;
    left.fixed = right.fixed = kDofX;
  } else {
    bottom.velocity_x = pulse;
    bottom.fixed = kDofY | kDofRot;
    left.fixed = right.fixed = kDofY;
    test::add_group(m, "all", [](std::uint32_t) { return true; });
    BoundaryCondition all;
    all.group = "all";
    all.fixed = kDofRot;  // no rotation: the chain of shear springs is exact
    bcs.push_back(all);
  }
  bcs.push_back(bottom);
  bcs.push_back(left);
  bcs.push_back(right);
  if (top_kind == Top::Absorbing) {
    BoundaryCondition top;
    top.group = "top";
    top.absorbing = Absorbing{1, rho_c, cp, cs};
    top.bf_depth = strip_bf_depth(m, "top", box.width());
    bcs.push_back(top);
  }
  auto b = build_boundaries(m, bcs);
  Stepper stepper(m, StepSettings{.dt = kDt}, std::move(b));
  const auto& p = m.particles;
  const auto probe = bpm::nearest_ball(p, 0.5 * (box.xmin + box.xmax), box.ymin + kProbeHeight);
  // rows 2r apart from the bottom row, ten balls a row
  ColumnRun r{{}, p.x[probe], p.y[probe], std::lround((p.y[probe] - box.ymin) / (2.0 * kR)),
              static_cast<long>(p.size() / 10)};
  r.v.reserve(n_steps);
  for (long n = 0; n < n_steps; ++n) {
    stepper.step();
    r.v.push_back(wave == Wave::P ? p.vy[probe] : p.vx[probe]);
  }
  return r;
}

void check_absorption(Wave wave) {
  const double c = wave_speed(wave);
  const double below_top = kHeight - kProbeHeight;
  // The window holds the whole pulse reflected at the top (it ends about
  // 3/f after the source starts; half a period of margin) ...
  const double t_end = 3.5 / kFrequency + (kHeight + below_top) / c;
  // ... and ends before the reference column's own top reflection arrives.
  const double t_reference_echo = (2.0 * (2.0 * kHeight) - kProbeHeight) / c;
  ASSERT_LT(t_end, t_reference_echo);
  ASSERT_GT(below_top, 2.0 * c / kFrequency) << "probe should be a few wavelengths below the top";
  const long n = static_cast<long>(std::ceil(t_end / kDt));

  const ColumnRun ref = run_column(2.0 * kHeight, wave, Top::Free, n);
  const ColumnRun abs = run_column(kHeight, wave, Top::Absorbing, n);
  const ColumnRun free = run_column(kHeight, wave, Top::Free, n);
  ASSERT_EQ(ref.probe_x, abs.probe_x);
  ASSERT_EQ(ref.probe_y, abs.probe_y);

  const double incoming = max_abs(ref.v);
  const double reflection = max_abs_difference(abs.v, ref.v) / incoming;
  const double free_reflection = max_abs_difference(free.v, ref.v) / incoming;
  std::printf("%s: c = %.1f m/s, wavelength %.1f mm, probe %.0f mm below the top; incoming peak "
              "%.4g m/s (source %.4g); reflection: absorbing top %.3f %%, free top %.1f %%\n",
              wave == Wave::P ? "P" : "S", c, 1e3 * c / kFrequency, 1e3 * below_top, incoming,
              kAmplitude, 100.0 * reflection, 100.0 * free_reflection);
  // The pulse reaches the probe as the 1D chain carries it: the same peak, to
  // the sampling of the two peaks at steps of dt (a Ricker peak curves as
  // 1 - 3 (pi f (t - t0))^2, so a sample up to dt/2 off it is low by at most
  // 3 (pi f dt / 2)^2 = 5e-5; measured 3e-6 for P, 2e-5 for S). The chain's own
  // dispersion takes 3e-5 (P) and 3e-4 (S) off the source's amplitude, at
  // lambda/d 72 and 46.
  const double chain = chain_peak(wave == Wave::P ? kKn : kKs, ref.rows, ref.probe_row, n);
  std::printf("incoming peak %.6g m/s, the 1D chain's %.6g m/s (%+.2e), the source's %.6g\n",
              incoming, chain, incoming / chain - 1.0, kAmplitude);
  EXPECT_NEAR(incoming / chain, 1.0, 1e-4);
  EXPECT_GT(incoming / kAmplitude, 0.9);  // the pulse got there
  // Resende et al.: more than 99 % efficiency. Held here to the chain's own
  // reflection: R = theta^2/16 at the peak frequency (theta = 2 pi f 2r / c:
  // 0.048 % for P, 0.119 % for S) is what the dashpot leaves, and the
  // Ricker's energy above f (theta up to ~3x, R up to ~9x, with little of the
  // pulse) raises the peak ratio: measured 0.069 % (P) and 0.175 % (S), 1.45x
  // and 1.47x theta^2/16. 3x theta^2/16 leaves room for that tail and fails a
  // dashpot a few percent off (a 2 % error in Z alone reflects 1 %).
  const double theta = 2.0 * kPi * kFrequency * 2.0 * kR / c;
  EXPECT_LT(reflection, 3.0 * theta * theta / 16.0);
  EXPECT_LT(reflection, 0.01);
  // A free end reflects the velocity pulse with the same sign and amplitude.
  EXPECT_GT(free_reflection, 0.9);
}

TEST(AbsorbingBoundary, PWaveAtNormalIncidenceReflectsUnder1Percent) { check_absorption(Wave::P); }

TEST(AbsorbingBoundary, SWaveAtNormalIncidenceReflectsUnder1Percent) { check_absorption(Wave::S); }

}  // namespace

// The library's measure (extract-waves mode reflection, the pipeline's
// verification stage) on records whose answer is known: a reference pulse
// and a run that adds an echo of 0.7 % of it.
TEST(AbsorbingBoundary, ReflectionMeasureFindsAKnownEcho) {
  auto record = [](double echo) {
    Traces t;
    t.dt = 1e-6;
    t.meta = {{"sections", {{{"height_m", 0.15}, {"ball_ids", {1, 2}}}}}};
    t.names = {"s0p0_vy", "s0p1_vy"};
    t.data.assign(2, std::vector<double>(400));
    const Ricker pulse{kFrequency, kAmplitude, kShiftPeriods / kFrequency};
    for (std::size_t n = 0; n < 400; ++n) {
      const double s = t.t0 + t.dt * static_cast<double>(n);
      t.data[0][n] = t.data[1][n] = pulse(s) + echo * pulse(s - 200e-6);
    }
    return t;
  };
  const auto ref = record(0.0), run = record(0.007);
  const auto r = boundary_reflection(run, ref, 0, "vy");
  EXPECT_NEAR(r.incident_peak, kAmplitude, 1e-3 * kAmplitude);  // the Ricker's peak is its amplitude
  EXPECT_NEAR(r.reflection, 0.007, 1e-3 * 0.007);
  auto shifted = ref;
  shifted.dt = 2e-6;
  EXPECT_THROW(boundary_reflection(run, shifted, 0, "vy"), InputError);
  EXPECT_THROW(boundary_reflection(run, ref, 1, "vy"), InputError);
}
