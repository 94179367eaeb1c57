// P-wave speeds of the organised packings at 10 kHz (Resende et al. 2010,
// Sect. 2.10-2.13; docs/paper.md) against the long-wave speeds of a lattice
// under affine strain, computed here from the formulas:
//   rectangular: c = sqrt(4 kn / (pi rho)),
//   hexagonal:   c = sqrt((9 kn + 3 ks) / (2 pi rho)).
// At 10 kHz the wavelength is 300-700 disk diameters, so lattice dispersion
// (~ (q a)^2/24, below 1e-4) plays no part.
//
// The speed is measured between the sections at 180 and 420 mm, from the
// section averages of vy (five probes each), by the time of the peak and by
// cross-correlation, over the distance between the probe balls actually
// chosen (the nearest balls to a section are up to half a row off it).
//
// Tolerance 1 %, which holds with two known biases (docs/paper.md):
//  - the strip is narrow and its lateral columns are held horizontally, so a
//    hexagonal lattice loses a diagonal spring per pair of rows at each wall;
//    for a strip N disks wide the prediction is c sqrt((2N-1)/(2N)), about
//    -0.4 % for the paper's 67 disks and -0.6 % for the 45 of the second set;
//  - the top is absorbing but not perfectly (< 1 %, see test_absorbing), and
//    its small reflection passes the upper section within the window, which
//    shifts the peak and the correlation maximum a little.
// Any error in the stiffness, the mass or the integration would show well
// outside 1 %: the speed goes as sqrt(k/m).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "bpm/analysis/signal.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

struct SpeedCase {
  const char* name;
  const char* kind;
  double kn, ks, rho, radius;  // N/m, N/m, kg/m^3, m
  double width, height;        // m
  double dt;                   // s
};

// gtest prints the parameter into the test's name: the name, not the bytes.
void PrintTo(const SpeedCase& c, std::ostream* os) { *os << c.name; }

// The long-wave speed, from the formula (not from the library).
double analytic_cp(const SpeedCase& c) {
  return std::string(c.kind) == "rectangular"
             ? std::sqrt(4.0 * c.kn / (kPi * c.rho))
             : std::sqrt((9.0 * c.kn + 3.0 * c.ks) / (2.0 * kPi * c.rho));
}

constexpr double kFrequency = 1e4;       // Hz
constexpr double kAmplitude = 8.8e-3;    // m/s
constexpr double kShiftPeriods = 1.5;
constexpr std::size_t kLower = 1, kUpper = 3;  // sections at 180 and 420 mm

class WaveSpeed : public ::testing::TestWithParam<SpeedCase> {};

TEST_P(WaveSpeed, At10kHzWithin1PercentOfLongWaveSpeed) {
  const auto& c = GetParam();
  const auto start = std::chrono::steady_clock::now();
  // One OpenMP thread: the results do not depend on the thread count (the
  // chunks depend on N only), and on a loaded 2-core machine the per-step
  // barrier of a second thread made these runs up to 10 times slower.
  const test::SingleThread one_thread;
  Model m = test::lattice(c.kind, c.width, c.height, c.radius, c.kn, c.ks, c.rho);
  const double cp = analytic_cp(c);
  // the library's formula must agree with the one written here
  EXPECT_NEAR(lattice_cp(c.kind, c.kn, c.ks, c.rho) / cp, 1.0, 1e-12);

  WaveTestParams w;
  w.frequency = kFrequency;
  w.amplitude = kAmplitude;
  w.shift_periods = kShiftPeriods;
  w.dt = c.dt;
  // the source pulse lasts 2 x 1.5 periods (its tails beyond are below
  // 1e-9 of the peak); the window ends a tenth of a period after its end
  // has passed the upper section
  w.sections = {0.006, 0.18, 0.30, 0.42, 0.45};
  w.duration = (2.0 * kShiftPeriods + 0.1) / kFrequency + w.sections[kUpper] / cp;
  w.probes_per_section = 5;
  w.absorb_cp = cp;
  w.absorb_cs = lattice_cs(c.kind, c.kn, c.ks, c.rho);
  w.record_every = 4;

  // Heights of the probe balls run_wave_test will record (same selection).
  const Probes probes = choose_probes(m, w.sections, w.probes_per_section);
  const double distance = test::probe_distance(m, probes, kLower, kUpper);
  // disks in the bottom row, a wide one
  int n_wide = 0;
  {
    const double y_bottom = *std::min_element(m.particles.y.begin(), m.particles.y.end());
    for (double y : m.particles.y) n_wide += std::abs(y - y_bottom) < 0.1 * c.radius;
  }

  // the boundaries halve the top strip's density; the step must stay stable
  {
    Model probe_model = m;
    build_boundaries(probe_model, wave_test_boundaries(probe_model, w));
    ASSERT_LT(c.dt, critical_timestep(probe_model));
  }
  const Traces t = run_wave_test(m, w, false);
  const auto lower = section_average(t, kLower, "vy");
  const auto upper = section_average(t, kUpper, "vy");
  const Peak p_lower = find_peak(lower, t.t0, t.dt), p_upper = find_peak(upper, t.t0, t.dt);
  const double c_peak = distance / (p_upper.time - p_lower.time);
  const double c_xcorr = distance / xcorr_lag(lower, upper, t.dt);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[%s] %zu balls, %ld steps, %.1f s: analytic %.1f m/s; peak %.1f m/s (%+.2f %%), "
              "xcorr %.1f m/s (%+.2f %%); peak amplitudes %.3g / %.3g m/s\n",
              c.name, m.particles.size(), static_cast<long>(std::ceil(w.duration / w.dt)), seconds,
              cp, c_peak, 100.0 * (c_peak / cp - 1.0), c_xcorr, 100.0 * (c_xcorr / cp - 1.0),
              p_lower.amplitude, p_upper.amplitude);
  // Against the bulk speed: the narrow strip's missing diagonals (-0.4 % at
  // 67 disks, docs/paper.md) plus the top reflection's ~0.1 % bias; 1 % is
  // the report's judgement of the paper-size lattices (1.5 %) made tighter,
  // the sharper check follows.
  EXPECT_NEAR(c_peak / cp, 1.0, 0.01);
  EXPECT_NEAR(c_xcorr / cp, 1.0, 0.01);
  // Sharper: against the narrow-strip prediction c sqrt((2N-1)/(2N)) for
  // the hexagonal strip (N disks in the wide rows; no correction for the
  // rectangular one, which has no diagonal springs). What remains is the
  // bias of the top reflection, of order 0.1 %; 0.25 % is 2.5 times that.
  const double strip_cp =
      std::string(c.kind) == "rectangular" ? cp : cp * std::sqrt((2.0 * n_wide - 1.0) / (2.0 * n_wide));
  std::printf("[%s] %d disks across, narrow-strip prediction %.1f m/s: peak %+.2f %%, xcorr %+.2f %%\n",
              c.name, n_wide, strip_cp, 100.0 * (c_peak / strip_cp - 1.0),
              100.0 * (c_xcorr / strip_cp - 1.0));
  EXPECT_NEAR(c_peak / strip_cp, 1.0, 0.0025);
  EXPECT_NEAR(c_xcorr / strip_cp, 1.0, 0.0025);
  // The measurement tells the hexagonal formula from the paper's Eq. 9a,
  // which leaves the shear springs out: c = sqrt(9 kn/(2 pi rho)) is 6-13 %
  // lower here, far outside what the estimate scatters.
  if (std::string(c.kind) == "hexagonal") {
    const double cp_no_shear = std::sqrt(9.0 * c.kn / (2.0 * kPi * c.rho));
    EXPECT_GT(c_peak / cp_no_shear - 1.0, 0.05);
  }
  // the pulse arrives (a 10 kHz plane wave in a held strip keeps its amplitude)
  EXPECT_NEAR(p_upper.amplitude / kAmplitude, 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(
    Packings, WaveSpeed,
    ::testing::Values(
        // the paper's packings: 90 x 600 mm, r = 0.665 mm, dt = 5e-8 s (Table 1)
        SpeedCase{"paper_rectangular", "rectangular", 6.2e10, 0.0, 3438.0, 0.665e-3, 0.09, 0.6, 5e-8},
        SpeedCase{"paper_hex_kn_eq_ks", "hexagonal", 6.2e10, 6.2e10, 2977.0, 0.665e-3, 0.09, 0.6, 5e-8},
        SpeedCase{"paper_hex_kn_2p5ks", "hexagonal", 6.2e10, 6.2e10 / 2.5, 2977.0, 0.665e-3, 0.09, 0.6,
                  5e-8},
        // a second set with kn, rho and r all changed; 45 disks across, and a
        // larger dt that stays under the critical step (asserted above)
        SpeedCase{"set2_rectangular", "rectangular", 3e10, 0.0, 2500.0, 1.0e-3, 0.09, 0.6, 1e-7},
        SpeedCase{"set2_hex_kn_eq_ks", "hexagonal", 3e10, 3e10, 2500.0, 1.0e-3, 0.09, 0.6, 1e-7},
        SpeedCase{"set2_hex_kn_2p5ks", "hexagonal", 3e10, 3e10 / 2.5, 2500.0, 1.0e-3, 0.09, 0.6, 1e-7}),
    [](const ::testing::TestParamInfo<SpeedCase>& info) { return info.param.name; });

}  // namespace
