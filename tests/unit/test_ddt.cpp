// The DDT formulas and the stiffness fit on synthetic spectra of known K.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bpm/ddt.hpp"
#include "bpm/state.hpp"

namespace {

constexpr double kZ = 2700.0 * 4792.0;  // Pa s/m, the rectangular lattice

TEST(Ddt, FormulasAreConsistent) {
  const double K = 1.2e12;
  for (double f : {1e3, 15e3, 40e3}) {
    const double w = 2.0 * bpm::kPi * f;
    const double T = bpm::ddt::transmission(w, K, kZ), R = bpm::ddt::reflection(w, K, kZ);
    EXPECT_NEAR(R * R + T * T, 1.0, 1e-14);
    // Eq. 3 is d/dw of the phase atan(wZ/2K) of T = 2K / (2K - i w Z)
    const double h = 1e-4 * w;
    const double dphi = (std::atan((w + h) * kZ / (2 * K)) - std::atan((w - h) * kZ / (2 * K))) /
                        (2 * h);
    EXPECT_NEAR(bpm::ddt::group_delay(w, K, kZ), dphi, 1e-6 * dphi);  // O(h^2) differences
    // the printed Eq. 1 with K_lit = 4K gives the same |T|
    const double K_lit = bpm::ddt::literal_eq1_stiffness(K);
    EXPECT_NEAR(1.0 / std::sqrt(4.0 * std::pow(w * kZ / K_lit, 2) + 1.0), T, 1e-14);
  }
}

TEST(Ddt, EnergyBandOfARicker) {
  // |I| ~ f^2 exp(-f^2/fp^2): above 10 % of its peak between 0.196 fp and 2.212 fp
  const double fp = 15e3, df = 50.0;
  std::vector<double> f, a;
  for (int k = 0; k < 2000; ++k) {
    f.push_back(df * k);
    a.push_back(std::pow(f.back() / fp, 2) * std::exp(-std::pow(f.back() / fp, 2)));
  }
  const auto b = bpm::ddt::energy_band(f, a, 0.1);
  EXPECT_NEAR(b.f_lo / fp, 0.196, 0.005);
  EXPECT_NEAR(b.f_hi / fp, 2.212, 0.005);
}

// Spectra from the formula with a known K, multiplied by 1 + eps with eps
// uniform in +-1 %: the fit must find K within the spread that noise implies.
TEST(Ddt, FitRecoversKnownStiffness) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  for (double spec : {0.1, 1.0, 3.0}) {  // K / (w_peak Z) at 15 kHz
    const double w_peak = 2.0 * bpm::kPi * 15e3, K = spec * w_peak * kZ;
    std::vector<double> omega, t, r, t_exact, r_exact;
    for (double f = 3e3; f <= 33e3; f += 100.0) {
      const double w = 2.0 * bpm::kPi * f;
      omega.push_back(w);
      t_exact.push_back(bpm::ddt::transmission(w, K, kZ));
      r_exact.push_back(bpm::ddt::reflection(w, K, kZ));
      t.push_back(t_exact.back() * (1.0 + noise(rng)));
      r.push_back(r_exact.back() * (1.0 + noise(rng)));
    }
    using bpm::ddt::Coefficient;
    // exact data: exact K, zero residual
    const auto fe = bpm::ddt::fit_stiffness(omega, t_exact, kZ, Coefficient::kTransmission);
    EXPECT_NEAR(fe.K / K, 1.0, 1e-9) << spec;
    EXPECT_LT(fe.max_abs_residual, 1e-9);
    const auto fre = bpm::ddt::fit_stiffness(omega, r_exact, kZ, Coefficient::kReflection);
    EXPECT_NEAR(fre.K / K, 1.0, 1e-9) << spec;
    // 1 % multiplicative noise on ~300 points: K within 0.5 %
    const auto ft = bpm::ddt::fit_stiffness(omega, t, kZ, Coefficient::kTransmission);
    const auto fr = bpm::ddt::fit_stiffness(omega, r, kZ, Coefficient::kReflection);
    EXPECT_NEAR(ft.K / K, 1.0, 5e-3) << spec;
    EXPECT_NEAR(fr.K / K, 1.0, 5e-3) << spec;
    EXPECT_NEAR(ft.K_literal_eq1, 4.0 * ft.K, 1e-6 * ft.K);
    EXPECT_LT(ft.rms_residual, 0.01);
    EXPECT_EQ(ft.residuals.size(), omega.size());
  }
}

TEST(Ddt, PhaseDelayOfAPureDelay) {
  const double tau = 3.7e-6;
  std::vector<double> omega;
  std::vector<std::complex<double>> h;
  for (int k = 1; k < 200; ++k) {
    omega.push_back(2.0 * bpm::kPi * 250.0 * k);
    h.push_back(std::polar(0.5, -omega.back() * tau));
  }
  for (double t : bpm::ddt::phase_delay(omega, h)) EXPECT_NEAR(t, tau, 1e-12);
}

}  // namespace
