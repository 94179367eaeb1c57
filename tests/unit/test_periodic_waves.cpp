// Plane P and S waves in x-periodic hexagonal lattices (docs/periodic_boundaries.md)
// against the long-wave speeds of the infinite lattice, written here from
// the formulas (docs/hexagonal_elasticity.md):
//   c_p = sqrt((9 kn + 3 ks) / (2 pi rho)),  c_s = sqrt(3 (kn + ks) / (2 pi rho)),
// rho the disk density, c_s with the disks free to turn.
//
// Set-up as in test_wave_speed.cpp: a 10 kHz Ricker injected by the bottom
// row, an absorbing top, five probes per section, the speed from the
// section averages between 180 and 420 mm, by peak time and by
// cross-correlation, over the distance between the probe balls chosen.
// The lattice is 20 disks across: a periodic strip is a slice of the
// infinite lattice whatever its width.
//
// Budget, P within 0.2 %: the affine field is exact in the periodic
// lattice (no wall), so what is left is
//  - dispersion at the pulse's wavelengths: (q a)^2 / 24 with q a = 2 pi f a / c,
//    a = sqrt(3) r the row spacing: 7e-6 at 10 kHz, 6e-5 at the spectrum's 3f;
//  - the top's reflection, ~theta^2/16 = 1e-5 of the pulse (test_absorbing.cpp),
//    passing the upper section within the window;
//  - the peak's parabola through samples 0.2 us apart on a 100 us wide
//    peak, and the probes' heights (exact to round-off): below 1e-4.
// So 0.2 % holds with a margin of ten; a 0.4 % error in a stiffness or a
// mass (0.2 % in c) would fail it. S within 0.2 % too: the same terms at S
// wavelengths (qa ~0.02, ~2e-5), plus the coupling to the disks' rotations,
// whose optical branch lies near the lattice's highest frequencies, far
// above 30 kHz: its correction to the acoustic speed is also of order
// (qa)^2. So the budget is P's, below 2e-4. The held-rotation speed
// sqrt((3kn + 9ks)/(2 pi rho)), 12 % and 25 % faster, and a wrong formula
// would fail it by far.
// Measured: P -0.001 % (peak and xcorr), the held strip -1.39 % / -1.54 %;
// S -0.002 % / -0.006 % (kn = ks) and -0.004 % / -0.003 % (kn = 2.5 ks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "bpm/analysis/signal.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

constexpr double kR = 0.665e-3, kRho = 2977.0, kHeight = 0.6;  // m, kg/m^3, m
constexpr double kFrequency = 1e4, kAmplitude = 8.8e-3, kShiftPeriods = 1.5;
constexpr double kDt = 5e-8;                                     // s, the paper's step
constexpr std::size_t kLower = 1, kUpper = 3;                    // sections at 180 and 420 mm
constexpr int kAcross = 20;                                      // disks per row

double bulk_cp(double kn, double ks) { return std::sqrt((9.0 * kn + 3.0 * ks) / (2.0 * kPi * kRho)); }
double bulk_cs(double kn, double ks) { return std::sqrt(3.0 * (kn + ks) / (2.0 * kPi * kRho)); }

struct Measured {
  double c_peak, c_xcorr, amplitude;  // m/s, m/s, m/s at the upper section
};

// The wave test on a hexagonal lattice, periodic or with held sides, with
// the wave's motion along y (P) or x (S); c is the speed it should travel
// at, which sets the window and the top's dashpots.
Measured run(double kn, double ks, bool periodic, Polarization pol, double c) {
  const test::SingleThread one_thread;  // the result does not depend on it
  LatticeParams lp{"hexagonal", 2.0 * kR * kAcross, kHeight, kR, kRho,
                   {kn, ks, 0.5, test::kUnbreakable, test::kUnbreakable}, 0.5 * kR, periodic};
  Model m = build_lattice(lp);
  WaveTestParams w{kFrequency, kAmplitude, kShiftPeriods, kDt, 0.0, {0.006, 0.18, 0.30, 0.42, 0.45},
                   5, bulk_cp(kn, ks), bulk_cs(kn, ks), 4};
  w.polarization = pol;
  // the pulse lasts 2 x 1.5 periods; a tenth of a period after its end has
  // passed the upper section (at 3 % below c, the held strip's speed)
  w.duration = (2.0 * kShiftPeriods + 0.1) / kFrequency + w.sections[kUpper] / (0.97 * c);
  const Probes probes = choose_probes(m, w.sections, w.probes_per_section);
  const double distance = test::probe_distance(m, probes, kLower, kUpper);
  const Traces t = run_wave_test(m, w, false);
  const char* component = pol == Polarization::P ? "vy" : "vx";
  const auto lower = section_average(t, kLower, component);
  const auto upper = section_average(t, kUpper, component);
  const Peak p_lower = find_peak(lower, t.t0, t.dt), p_upper = find_peak(upper, t.t0, t.dt);
  return {distance / (p_upper.time - p_lower.time), distance / xcorr_lag(lower, upper, t.dt),
          p_upper.amplitude};
}

void print(const char* what, const Measured& r, double c) {
  std::printf("%s: expected %.1f m/s; peak %.1f m/s (%+.3f %%), xcorr %.1f m/s (%+.3f %%); "
              "upper amplitude %.3g of the source\n", what, c, r.c_peak,
              100.0 * (r.c_peak / c - 1.0), r.c_xcorr, 100.0 * (r.c_xcorr / c - 1.0),
              r.amplitude / kAmplitude);
}

// P: the periodic strip travels at the bulk speed; the held strip of the
// same width at the narrow-strip speed c sqrt((2N - 1)/(2N)), -1.26 % for
// N = 20 (docs/paper.md), which the same 0.2 % tells apart from the bulk.
TEST(PeriodicWaves, PWaveTravelsAtTheBulkSpeedWithin0p2Percent) {
  const double kn = 6.2e10, ks = kn / 2.5;
  const double cp = bulk_cp(kn, ks);
  EXPECT_NEAR(lattice_cp("hexagonal", kn, ks, kRho) / cp, 1.0, 1e-12);
  const Measured per = run(kn, ks, true, Polarization::P, cp);
  print("P, periodic, 20 disks across", per, cp);
  EXPECT_NEAR(per.c_peak / cp, 1.0, 2e-3);
  EXPECT_NEAR(per.c_xcorr / cp, 1.0, 2e-3);
  EXPECT_NEAR(per.amplitude / kAmplitude, 1.0, 0.02);  // a plane wave keeps its amplitude
  const double strip = cp * std::sqrt((2.0 * kAcross - 1.0) / (2.0 * kAcross));
  const Measured held = run(kn, ks, false, Polarization::P, strip);
  print("P, sides held, 20 disks across (against the narrow-strip speed)", held, strip);
  std::printf("P, sides held, against the bulk: peak %+.3f %%, xcorr %+.3f %%\n",
              100.0 * (held.c_peak / cp - 1.0), 100.0 * (held.c_xcorr / cp - 1.0));
  EXPECT_GT(std::abs(held.c_peak / cp - 1.0), 2e-3);
}

class PeriodicSWave : public ::testing::TestWithParam<double> {};  // kn / ks

TEST_P(PeriodicSWave, TravelsAtTheLongWaveSpeedWithinTwoPerMille) {
  const double kn = 6.2e10, ks = kn / GetParam();
  const double cs = bulk_cs(kn, ks);
  EXPECT_NEAR(lattice_cs("hexagonal", kn, ks, kRho) / cs, 1.0, 1e-12);
  const Measured r = run(kn, ks, true, Polarization::S, cs);
  char what[64];
  std::snprintf(what, sizeof what, "S, periodic, kn = %.1f ks", GetParam());
  print(what, r, cs);
  EXPECT_NEAR(r.c_peak / cs, 1.0, 2e-3);
  EXPECT_NEAR(r.c_xcorr / cs, 1.0, 2e-3);
  const double cs_locked = std::sqrt((3.0 * kn + 9.0 * ks) / (2.0 * kPi * kRho));
  EXPECT_GT(cs_locked / r.c_peak - 1.0, 0.05);  // the disks turn: not the locked speed
  EXPECT_GT(r.amplitude / kAmplitude, 0.5);     // the wave got there
}

INSTANTIATE_TEST_SUITE_P(Hexagonal, PeriodicSWave, ::testing::Values(1.0, 2.5),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return info.param == 1.0 ? std::string("kn_eq_ks")
                                                    : std::string("kn_2p5ks");
                         });

// No shear springs, no S wave: refused, naming the key.
TEST(PeriodicWaves, SWaveWithoutShearStiffnessIsRefused) {
  LatticeParams lp{"hexagonal", 2.0 * kR * 8, 0.02, kR, kRho,
                   {6.2e10, 0.0, 0.5, test::kUnbreakable, test::kUnbreakable}, 0.5 * kR, true};
  Model m = build_lattice(lp);
  WaveTestParams w{kFrequency, kAmplitude, kShiftPeriods, kDt, 1e-6, {0.006}, 1, 5000.0, 3000.0, 1};
  w.polarization = Polarization::S;
  try {
    run_wave_test(m, w, false);
    FAIL() << "an S wave was injected into a lattice with ks = 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'polarization'"), std::string::npos) << e.what();
  }
  w.polarization = Polarization::P;  // a P wave needs no shear springs
  EXPECT_NO_THROW(run_wave_test(m, w, false));
  json j = {{"frequency_Hz", kFrequency}, {"amplitude_m_s", kAmplitude}, {"shift_periods", 1.5},
            {"dt_s", kDt}, {"duration_s", 1e-6}, {"sections_m", {0.006}},
            {"probes_per_section", 1}, {"absorb_cp_m_s", 5000.0}, {"absorb_cs_m_s", 3000.0},
            {"record_every", 1}, {"polarization", "S"}};
  EXPECT_EQ(WaveTestParams::from_json(j).polarization, Polarization::S);
  j["polarization"] = "SH";
  EXPECT_THROW(WaveTestParams::from_json(j), InputError);
}

}  // namespace
