// A wave test must start from rest (wave.hpp): a probe that moves faster than
// 1 % of the pulse amplitude before any wave can reach its section stops the
// run, because its own drift would be measured as the wave.
//
// The unrest here is one probe ball of the upper section displaced by delta
// in an otherwise unstressed, bonded hexagonal lattice. Its springs then hold
//   E0 = 1/2 sum_c (kn dn^2 + ks ds^2) <= 1/2 n_c max(kn, ks) delta^2,
// and no ball of mass m can move faster than
//   v_bound = delta sqrt(n_c max(kn, ks) / m),
// whatever the lattice does with that energy. Released from delta, the ball
// itself reaches a speed of that order within a quarter of its period
// 2 pi sqrt(m / (3 (kn + ks))), long before the wave could arrive.
//  - delta with v_bound = half the limit must pass, and report a motion
//    above zero and below the bound;
//  - delta with v_bound = ten times the limit must stop the run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

constexpr double kKn = 6.2e10, kKs = 6.2e10;  // N/m
constexpr double kRho = 2977.0, kRadius = 6.65e-4;
constexpr double kAmplitude = 8.8e-3;         // m/s
constexpr double kLimit = 0.01 * kAmplitude;  // m/s, the library's 1 %

WaveTestParams wave() {
  WaveTestParams w;
  w.frequency = 1e5;
  w.amplitude = kAmplitude;
  w.shift_periods = 1.5;
  w.dt = 5e-8;
  w.sections = {0.004, 0.06};
  const double cp = lattice_cp("hexagonal", kKn, kKs, kRho);
  // ends while section 1 is still out of reach of any wave
  w.duration = 0.9 * (w.sections[1] - w.sections[0]) / (2.0 * cp);
  w.probes_per_section = 3;
  w.absorb_cp = cp;
  w.absorb_cs = lattice_cs("hexagonal", kKn, kKs, kRho);
  w.record_every = 1;
  return w;
}

// The lattice with the middle probe of section 1 displaced upwards so that
// no ball can exceed `v_bound`; returns the model.
Model displaced_lattice(double v_bound) {
  Model m = test::lattice("hexagonal", 0.03, 0.1, kRadius, kKn, kKs, kRho);
  const auto w = wave();
  const auto probes = choose_probes(m, w.sections, w.probes_per_section);
  const auto ball = probes.balls[1][1];
  int n_c = 0;
  for (std::size_t c = 0; c < m.contacts().size(); ++c)
    n_c += (m.contacts().i[c] == ball || m.contacts().j[c] == ball) ? 1 : 0;
  EXPECT_EQ(n_c, 6);  // an interior ball of the hexagonal lattice
  const double mass = m.particles.mass[ball];
  m.particles.y[ball] += v_bound / std::sqrt(n_c * std::max(kKn, kKs) / mass);
  return m;
}

TEST(WaveStillness, AStateMovingBelowTheLimitRuns) {
  const test::SingleThread one_thread;
  Model m = displaced_lattice(0.5 * kLimit);
  const Traces t = run_wave_test(m, wave(), false);
  const double motion = t.meta.at("pre_arrival_motion").get<double>() * kAmplitude;
  EXPECT_GT(motion, 0.0);
  EXPECT_LE(motion, 0.5 * kLimit);
}

TEST(WaveStillness, AStateMovingAboveTheLimitIsStopped) {
  const test::SingleThread one_thread;
  Model m = displaced_lattice(10.0 * kLimit);
  try {
    run_wave_test(m, wave(), false);
    FAIL() << "a state not at rest was accepted";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("not at rest"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("section 1"), std::string::npos) << e.what();
  }
}

TEST(WaveStillness, ALatticeAtRestReportsNoMotion) {
  const test::SingleThread one_thread;
  Model m = test::lattice("hexagonal", 0.03, 0.1, kRadius, kKn, kKs, kRho);
  const Traces t = run_wave_test(m, wave(), false);
  // touching disks in exact rows carry only round-off forces (~1e-16 of kn r),
  // so any motion before the wave is round-off: 1e-6 of the pulse amplitude
  EXPECT_LT(t.meta.at("pre_arrival_motion").get<double>(), 1e-6);
}

}  // namespace
