// Verification of the joint-wave extraction and the DDT fit on a linear
// interface of known stiffness: a narrow rectangular column (10
// balls wide, ks = 0, sides held in x, absorbing top, Ricker injected at the
// bottom strip as in wave_test_boundaries), with the springs across one row
// replaced by springs k_joint. Each column is then exactly a 1D chain.
//
// Imposed K: K = 1 / ((1/k_joint - 1/kn) 2r t) (see joint_waves.hpp: the
// replaced spring's own compliance 1/kn belongs to the continuum). The exact
// discrete chain gives the DDT with K cos(qa/2), cos(qa/2) > 0.9996 in the
// band, so the fit must find this K; the issue's k_joint / (2r t) is the
// limit k_joint << kn and is 7.3 % low at K = 3 omega Z, which the test shows.
//
// Geometry, from the windows the physics needs (15 kHz Ricker, c = 4792 m/s):
// every window starts 100 us (the Ricker's full lead, 1.5/f) before the
// expected peak and lasts 400 us, so that the soft interface's transmitted
// and reflected tails (time constant Z/2K = 53 us at K = 0.1 omega Z) are
// inside it: a numerical DDT convolution shows 0.34 % energy error at 400 us
// against 3.7 % at 300 us. Clean windows then need 2 (h_reflected - r) / c
// and 2 (h_joint - h_input) / c above 400 us: the joint is at 1.10 m, the
// reflected section 135 mm below it (0.965 m), the transmitted 135 mm above.
// The top echo reaches the transmitted window but the absorbing top strip
// returns too little of it to matter, so the column stops at 1.45 m.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "bpm/analysis/ddt.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/scenarios/wave.hpp"

namespace {

constexpr double kR = 0.665e-3, kKn = 6.2e10, kRhoBall = 3438.0, kF = 15e3;
constexpr double kHeight = 1.45, kJoint = 1.10, kOffset = 0.135;

bpm::LatticeParams column() {
  return {"rectangular", 10 * 2 * kR, kHeight, kR, kRhoBall, {kKn, 0.0, 0.5, 1e30, 1e30}, 0.5e-3};
}

double c_p() { return bpm::lattice_cp("rectangular", kKn, 0.0, kRhoBall); }
double rho_continuum() { return kRhoBall * bpm::kPi / 4.0; }

bpm::WaveTestParams wave(double joint_height) {
  bpm::WaveTestParams w;
  w.frequency = kF;
  w.amplitude = 8.8e-3;  // m/s, 0.1 MPa (docs/paper.md)
  w.shift_periods = 1.5;
  w.dt = 5e-8;
  w.sections = {6e-3, joint_height - kOffset, joint_height + kOffset};
  w.probes_per_section = 5;
  w.absorb_cp = c_p();
  w.absorb_cs = 0.0;
  w.record_every = 10;
  // the transmitted window's end: the input peak (1.5/f) plus the travel
  // to the transmitted section, less the lead, plus the length; 20 us spare
  w.duration = 1.5 / kF + (joint_height + kOffset) / c_p() - 100e-6 + 400e-6 + 20e-6;
  return w;
}

bpm::JointWaveParams extraction(double joint_height) {
  return {0, 1, 2, joint_height, c_p(), 100e-6, 400e-6, 0.05, 4, 100e3};
}

// The reference run (no interface), shared by the three cases.
bpm::Traces reference_traces() {
  auto m = bpm::build_lattice(column());
  bpm::LinearInterface li;
  bpm::build_linear_interface_lattice(column(), kKn / 2, kJoint, &li);  // for its height
  return bpm::run_wave_test(m, wave(li.joint_height), false);
}

TEST(LinearInterface, StiffnessFormulas) {
  const double s = 2 * kR, K = 1.0e12;
  const double kj = bpm::joint_spring_for_stiffness(K, kKn, s);
  EXPECT_NEAR(bpm::interface_specific_stiffness(kj, kKn, s) / K, 1.0, 1e-12);
  EXPECT_LT(kj / s, K);  // the issue's k_joint / (s t) is below K
  bpm::LinearInterface li;
  const auto m = bpm::build_linear_interface_lattice(column(), kj, kJoint, &li);
  EXPECT_EQ(li.contacts, 10u);  // one vertical spring per column
  EXPECT_NEAR(li.joint_height, kJoint, kR);
  EXPECT_NEAR(std::fmod(li.joint_height / (2 * kR) + 1e-9, 1.0), 0.0, 1e-6);  // between rows
  EXPECT_EQ(m.laws.size(), 2u);
  EXPECT_EQ(m.pair_rules.size(), 1u);
}

void check_interface(double spec, const bpm::Traces& ref) {
  // spec = K / (omega Z) at the 15 kHz peak
  const double Z = rho_continuum() * c_p(), omega = 2 * bpm::kPi * kF;
  const double K = spec * omega * Z;
  const double kj = bpm::joint_spring_for_stiffness(K, kKn, 2 * kR);
  const auto start = std::chrono::steady_clock::now();
  bpm::LinearInterface li;
  auto m = bpm::build_linear_interface_lattice(column(), kj, kJoint, &li);
  const auto traces = bpm::run_wave_test(m, wave(li.joint_height), false);
  const auto waves = bpm::extract_joint_waves(traces, ref, extraction(li.joint_height));
  // through JSON, as extract-waves hands it to fit-ddt
  const auto w = bpm::joint_waves_from_json(bpm::to_json(waves));
  const auto r = bpm::ddt::analyse(w, {rho_continuum(), c_p(), 0.1});
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double KT = r["K_T_Pa_per_m"], KR = r["K_R_Pa_per_m"];
  const double energy = r["max_energy_error_band"];
  const auto& gd = r["group_delay_s"]["at_peak"];
  std::printf("K/(wZ) = %.2f: imposed K = %.5g Pa/m (issue formula %.5g), K_T = %.5g (%+.3f %%), "
              "K_R = %.5g (%+.3f %%), max | |R|^2+|T|^2 - 1 | = %.4f over %.0f-%.0f Hz, "
              "t_g at peak: travel %.4g s, reference %.4g s, predicted %.4g s; %.1f s\n",
              spec, K, li.K_issue, KT, 100 * (KT / K - 1), KR, 100 * (KR / K - 1), energy,
              r["band"]["f_lo_Hz"].get<double>(), r["band"]["f_hi_Hz"].get<double>(),
              gd["measured_travel_time"].get<double>(), gd["measured_reference"].get<double>(),
              gd["predicted_K_T"].get<double>(), wall);

  EXPECT_TRUE(waves.diagnostics["window_margin_s"]["input_s"].get<double>() >= 0.0);
  EXPECT_TRUE(waves.diagnostics["window_margin_s"]["reflected_s"].get<double>() >= 0.0);
  EXPECT_TRUE(waves.diagnostics["window_margin_s"]["transmitted_s"].get<double>() >= 0.0);
  EXPECT_TRUE(waves.diagnostics["warnings"].empty());
  // Budget: the chain's DDT has K cos(qa/2), cos(qa/2) > 0.9996 in the band
  // (0.04 %); the 400 us window cuts the soft interface's tail, which a
  // numerical DDT convolution puts at 0.34 % of the energy (see the top), so
  // about half that on K. Measured: K_T +0.017, -0.022, -0.022 %, K_R -0.108,
  // -0.015, -0.019 % and max ||R|^2+|T|^2-1| 0.31, 0.02, 0.01 % at K = 0.1, 1,
  // 3 wZ. So 0.4 % on K (4x the worst) and 0.5 % on the energy (the 0.34 %
  // truncation, the 0.04 % dispersion and the window's taper).
  EXPECT_NEAR(KT / K, 1.0, 4e-3);
  EXPECT_NEAR(KR / K, 1.0, 4e-3);
  EXPECT_LT(energy, 5e-3);  // at every frequency of the band
  EXPECT_NEAR(r["K_T_literal_eq1_Pa_per_m"].get<double>(), 4 * KT, 1e-9 * KT);
  if (spec >= 1.0) {
    // The 400 us window cuts the soft case's phase tail (-5 % on t_g at
    // K = 0.1 wZ, the same as a DDT convolution cut there), so t_g is held
    // to Eq. 3 only for the stiffer cases. The travel-time estimate carries
    // the chain's group velocity c cos(qa/2), 22 ns over the 256 us path.
    EXPECT_NEAR(gd["measured_reference"].get<double>() / gd["predicted_K_T"].get<double>(), 1.0,
                0.01);
    EXPECT_NEAR(gd["measured_travel_time"].get<double>() / gd["predicted_K_T"].get<double>(), 1.0,
                0.02);
  }
  if (spec >= 3.0) {
    // The issue's K = k_joint/(2r t) is measurably wrong here.
    EXPECT_GT(std::abs(KT / li.K_issue - 1.0), 0.05);
  }
}

// One test, so that the reference run is done once: four runs of 10,900
// balls x 17,600 steps.
TEST(LinearInterface, ExtractionAndFitRecoverImposedStiffness) {
  // One thread: at 10,900 balls the per-step fork/join costs more than it
  // saves on a 2-core machine shared with other jobs (measured: 4 runs take
  // 54 s wall on one thread, 335 s on two, under a load of 8).
  omp_set_num_threads(1);
  const auto start = std::chrono::steady_clock::now();
  const auto ref = reference_traces();
  std::printf("reference run: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (double spec : {0.1, 1.0, 3.0}) {
    SCOPED_TRACE("K/(omega Z) = " + std::to_string(spec));
    check_interface(spec, ref);
  }
}

}  // namespace
