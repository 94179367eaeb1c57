// The S-wave DDT on a linear interface of known shear stiffness: the P
// verification of test_linear_interface.cpp with the wave's motion along x.
//
// A rectangular column, 4 balls wide, ks = 0.4 kn, with every rotation
// locked (an inertia 1e12 times the disk's): each column of balls is then exactly a 1D chain
// whose vertical contacts carry its vx by their shear springs ks, at
// c_s = sqrt(4 ks / (pi rho_ball)) with the impedance Z_s = rho c_s. With
// free rotation the shear springs' tangential displacement also takes r
// (theta_i + theta_j), the chain becomes a Cosserat chain and the interface's
// shear stiffness has no closed form, so it would not be a known K_s.
// The springs across one row are replaced by springs of shear stiffness
// ks_joint (their normal stiffness in the same ratio), so as for P
//   K_s = 1 / ((1/ks_joint - 1/ks) 2r t),
// and the DDT (docs/ddt.md) predicts |T_s| = [1 + (w Z_s / 2 K_s)^2]^(-1/2).
// The pulse is the Ricker vx of the bottom platen (wave_test_boundaries, S),
// the top absorbs with the shear dashpot, and the probes record vx, which
// the extraction takes from the traces' polarization.
//
// Geometry: that of the P test (joint at 1.10 m, sections 135 mm either
// side, 400 us windows from 100 us before the expected peak). At the slower
// c_s = 3,031 m/s every clean-window condition of the P test holds with more
// room: 2 (h_reflected - r) / c_s = 636 us, against 400 us needed.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "bpm/analysis/ddt.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/scenarios/wave.hpp"

namespace {

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 0.4 * kKn, kRhoBall = 3438.0, kF = 15e3;
constexpr double kHeight = 1.45, kJoint = 1.10, kOffset = 0.135;
constexpr int kColumns = 4;

bpm::LatticeParams column() {
  return {"rectangular", kColumns * 2 * kR, kHeight, kR, kRhoBall, {kKn, kKs, 0.5, 1e30, 1e30},
          0.5e-3};
}

double c_s() { return bpm::lattice_cs("rectangular", kKn, kKs, kRhoBall); }
double rho_continuum() { return kRhoBall * bpm::kPi / 4.0; }

// Inertia 1e12 times the disk's: the step's angular acceleration is torque *
// inv_inertia, so the rotations are 1e-12 of the free ones (an inertia of
// exactly infinity would make the kinetic energy that the runaway check
// sums, omega^2 / inv_inertia, 0/0).
void lock_rotations(bpm::Model& m) {
  for (auto& v : m.particles.inv_inertia) v *= 1e-12;
}

bpm::WaveTestParams wave(double joint_height) {
  bpm::WaveTestParams w;
  w.frequency = kF;
  w.amplitude = 8.8e-3;  // m/s
  w.shift_periods = 1.5;
  w.dt = 5e-8;
  w.sections = {6e-3, joint_height - kOffset, joint_height + kOffset};
  w.probes_per_section = kColumns;
  w.absorb_cp = bpm::lattice_cp("rectangular", kKn, kKs, kRhoBall);
  w.absorb_cs = c_s();
  w.record_every = 10;
  w.polarization = bpm::Polarization::S;
  // the transmitted window's end, as in the P test, at c_s; 20 us spare
  w.duration = 1.5 / kF + (joint_height + kOffset) / c_s() - 100e-6 + 400e-6 + 20e-6;
  return w;
}

bpm::JointWaveParams extraction(double joint_height) {
  return {0, 1, 2, joint_height, c_s(), 100e-6, 400e-6, 0.05, 4, 100e3, true};  // c_s: S
}

// The joint's normal spring in the rock's ratio, so that its shear spring
// (ks k_joint / kn, build_linear_interface_lattice) is ks_joint.
double normal_spring_for_shear(double ks_joint) { return ks_joint * kKn / kKs; }

bpm::Traces reference_traces() {
  auto m = bpm::build_lattice(column());
  lock_rotations(m);
  bpm::LinearInterface li;
  bpm::build_linear_interface_lattice(column(), kKn / 2, kJoint, &li);  // for its height
  return bpm::run_wave_test(m, wave(li.joint_height), false);
}

void check_interface(double spec, const bpm::Traces& ref) {
  // spec = K_s / (omega Z_s) at the 15 kHz peak
  const double Z = rho_continuum() * c_s(), omega = 2 * bpm::kPi * kF;
  const double K = spec * omega * Z;
  const double ks_joint = bpm::joint_spring_for_stiffness(K, kKs, 2 * kR);
  bpm::LinearInterface li;
  auto m = bpm::build_linear_interface_lattice(column(), normal_spring_for_shear(ks_joint), kJoint,
                                               &li);
  EXPECT_NEAR(std::get<bpm::LinearBondedLaw>(m.laws.at(1)).p.ks / ks_joint, 1.0, 1e-12);
  lock_rotations(m);
  const auto traces = bpm::run_wave_test(m, wave(li.joint_height), false);
  const auto waves = bpm::extract_joint_waves(traces, ref, extraction(li.joint_height));
  const auto w = bpm::joint_waves_from_json(bpm::to_json(waves));
  EXPECT_TRUE(w.shear);  // the waves file says the records are an S wave's
  const auto r = bpm::ddt::analyse(w, {rho_continuum(), c_s(), 0.1, true});
  // a P wave's speed for these records is refused, at the extraction and at the fit
  auto as_p = extraction(li.joint_height);
  as_p.shear = false;
  EXPECT_THROW(bpm::extract_joint_waves(traces, ref, as_p), bpm::InputError);
  EXPECT_THROW(bpm::ddt::analyse(w, {rho_continuum(), c_s(), 0.1, false}), bpm::InputError);
  const double KT = r["K_T_Pa_per_m"], KR = r["K_R_Pa_per_m"];
  const double energy = r["max_energy_error_band"];
  std::printf("K_s/(wZ_s) = %.2f: imposed K_s = %.5g Pa/m, K_T = %.5g (%+.3f %%), K_R = %.5g "
              "(%+.3f %%), max | |R|^2+|T|^2 - 1 | = %.4f over %.0f-%.0f Hz\n",
              spec, K, KT, 100 * (KT / K - 1), KR, 100 * (KR / K - 1), energy,
              r["band"]["f_lo_Hz"].get<double>(), r["band"]["f_hi_Hz"].get<double>());
  EXPECT_TRUE(waves.diagnostics["warnings"].empty()) << waves.diagnostics["warnings"].dump();
  // Budget: the shear chain's DDT carries K cos(qa/2) as the P chain's, with
  // qa/2 = w r / c_s, 1.6 times the P column's: cos(qa/2) > 0.9989 up to the
  // band's top, 32.7 kHz (a 0.1 % bias); the 400 us window cuts the softest interface's tail as for P
  // (0.34 % of the energy). Measured: K_T +0.007, -0.062, -0.079 %, K_R
  // -0.112, -0.042, -0.055 % and max ||R|^2+|T|^2-1| 0.31, 0.06, 0.03 % at
  // K_s = 0.1, 1, 3 w Z_s. So 0.4 % on K (3.6x the worst) and 0.5 % on the
  // energy (the 0.34 % truncation and the 0.1 % dispersion), well inside the
  // 3 % and 1 % asked of it. With free rotation the same fit is 53 % high.
  EXPECT_NEAR(KT / K, 1.0, 4e-3);
  EXPECT_NEAR(KR / K, 1.0, 4e-3);
  EXPECT_LT(energy, 5e-3);
}

TEST(LinearInterfaceShear, ExtractionAndFitRecoverImposedShearStiffness) {
  omp_set_num_threads(1);  // 4,360 balls: one thread is faster than two (the P test's reason)
  const auto ref = reference_traces();
  for (double spec : {0.1, 1.0, 3.0}) {
    SCOPED_TRACE("K_s/(omega Z_s) = " + std::to_string(spec));
    check_interface(spec, ref);
  }
}

}  // namespace
