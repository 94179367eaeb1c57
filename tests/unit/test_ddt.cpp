// The DDT formulas and the stiffness fit on synthetic spectra of known K.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "bpm/analysis/ddt.hpp"
#include "bpm/core/state.hpp"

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

// One frequency at a time: the inversion returns the K the formulas were
// given (round-off: x^2 >= 0.028 here, so 1/|T|^2 - 1 loses at most two
// digits of 16), and the sensitivity is the derivative of ln K, checked by
// central differences (step 1e-6: truncation ~ (1e-6 / d)^2, d the ratio's
// distance from 0 or 1, at least 0.002 here: below 1e-6).
TEST(Ddt, OneFrequencyInversionAndItsSensitivity) {
  for (double K : {1e11, 1.2e12}) {
    for (double f : {5e3, 15e3, 40e3}) {
      const double w = 2.0 * bpm::kPi * f;
      const double T = bpm::ddt::transmission(w, K, kZ), R = bpm::ddt::reflection(w, K, kZ);
      const auto t = bpm::ddt::stiffness_from_transmission(w, T, kZ);
      const auto r = bpm::ddt::stiffness_from_reflection(w, R, kZ);
      EXPECT_NEAR(t.K / K, 1.0, 1e-12);
      EXPECT_NEAR(r.K / K, 1.0, 1e-12);
      const double h = 1e-6;
      const double dT = (std::log(bpm::ddt::stiffness_from_transmission(w, T + h, kZ).K) -
                         std::log(bpm::ddt::stiffness_from_transmission(w, T - h, kZ).K)) / (2 * h);
      const double dR = (std::log(bpm::ddt::stiffness_from_reflection(w, R + h, kZ).K) -
                         std::log(bpm::ddt::stiffness_from_reflection(w, R - h, kZ).K)) / (2 * h);
      EXPECT_NEAR(t.sensitivity / dT, 1.0, 1e-6);
      EXPECT_NEAR(r.sensitivity / dR, 1.0, 1e-6);
    }
  }
  // no finite K fits a ratio of 1 or more, or of 0
  for (double ratio : {0.0, 1.0, 1.01})
    EXPECT_TRUE(std::isnan(bpm::ddt::stiffness_from_transmission(1e5, ratio, kZ).K) &&
                std::isnan(bpm::ddt::stiffness_from_reflection(1e5, ratio, kZ).K));
}

TEST(Ddt, EnergyBandOfARicker) {
  // |I| ~ f^2 exp(-f^2/fp^2): above 10 % of its peak between 0.196 fp and 2.212 fp
  const double fp = 15e3, df = 50.0;
  std::vector<double> f, a;
  for (int k = 0; k < 2000; ++k) {
    f.push_back(df * k);
    a.push_back(std::pow(f.back() / fp, 2) * std::exp(-std::pow(f.back() / fp, 2)));
  }
  // the edges are bins of a 50 Hz grid, 0.0033 fp apart: 0.005 fp is one bin and a half
  const auto b = bpm::ddt::energy_band(f, a, 0.1);
  EXPECT_NEAR(b.f_lo / fp, 0.196, 0.005);
  EXPECT_NEAR(b.f_hi / fp, 2.212, 0.005);
}

// The noise of the fit tests: mt19937_64's output sequence is fixed by the
// standard ([rand.predef]: the 10000th output of a default-constructed engine
// is 9981545732273789042) and the map to [-1, 1) is written out here, so a
// seed gives the same noise with every standard library (the algorithm of
// std::uniform_real_distribution is left to the library).
double unit_noise(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-52 - 1.0;  // 53 random bits: k 2^-52 - 1
}

TEST(Ddt, NoiseGeneratorIsTheStandardOne) {
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ULL);
  std::mt19937_64 h(1);
  for (int k = 0; k < 1000; ++k) {
    const double u = unit_noise(h);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 1.0);
  }
}

constexpr double kNoise = 0.01;  // 1, half-width of the multiplicative noise
constexpr double kSpecs[] = {0.1, 1.0, 3.0};  // K / (w_peak Z) at 15 kHz

struct NoisyFits {
  double worst = 0.0;          // max |K_fit/K - 1| over the specs and both coefficients
  double max_rms = 0.0;        // largest rms residual of the six fits
  double err[3][2] = {};       // K_fit/K - 1 per spec, transmission and reflection
  double predicted_sd[3][2] = {};  // linearised prediction of the sd of ln K_fit
};

// Spectra from the formula with a known K on 3-33 kHz in 100 Hz steps (301
// points), each multiplied by 1 + kNoise u, u uniform in [-1, 1), and fitted.
NoisyFits noisy_fits(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  NoisyFits out;
  for (int s = 0; s < 3; ++s) {
    const double w_peak = 2.0 * bpm::kPi * 15e3, K = kSpecs[s] * w_peak * kZ;
    std::vector<double> omega, t, r;
    double jj[2] = {0, 0}, jjyy[2] = {0, 0};
    for (int k = 0; k <= 300; ++k) {
      const double w = 2.0 * bpm::kPi * (3e3 + 100.0 * k);
      const double T = bpm::ddt::transmission(w, K, kZ), R = bpm::ddt::reflection(w, K, kZ);
      omega.push_back(w);
      t.push_back(T * (1.0 + kNoise * unit_noise(rng)));
      r.push_back(R * (1.0 + kNoise * unit_noise(rng)));
      // d|T|/d ln K = x^2 T^3, d|R|/d ln K = -x T^3 with x = wZ/2K
      const double x = 0.5 * w * kZ / K, jt = x * x * T * T * T, jr = -x * T * T * T;
      jj[0] += jt * jt, jjyy[0] += jt * jt * T * T;
      jj[1] += jr * jr, jjyy[1] += jr * jr * R * R;
    }
    using bpm::ddt::Coefficient;
    const auto ft = bpm::ddt::fit_stiffness(omega, t, kZ, Coefficient::kTransmission);
    const auto fr = bpm::ddt::fit_stiffness(omega, r, kZ, Coefficient::kReflection);
    const double kt = ft.K, kr = fr.K;
    out.max_rms = std::max({out.max_rms, ft.rms_residual, fr.rms_residual});
    out.err[s][0] = kt / K - 1.0;
    out.err[s][1] = kr / K - 1.0;
    for (int c = 0; c < 2; ++c) {
      // least squares, linearised: d lnK = sum J y eps / sum J^2, sd(eps) = kNoise / sqrt 3
      out.predicted_sd[s][c] = kNoise / std::sqrt(3.0) * std::sqrt(jjyy[c]) / jj[c];
      out.worst = std::max(out.worst, std::abs(out.err[s][c]));
    }
  }
  return out;
}

// Tolerance on K under the noise above: kSigmas times the linearised least-
// squares sd of ln K for each fit (predicted_sd, from the formula alone). With
// six independent, nearly Gaussian fits per seed, 3.5 sd leaves each a tail of
// 4.7e-4, so 1 - 6 x 4.7e-4 = 99.7 % of seeds pass. DISABLED_NoiseSweep checks it
// over seeds 1-1000: the measured sd of each fit is within 4 % of the prediction
// (0.044 % to 0.56 %: the stiff interface's |T| is near 1 and hardly depends
// on K), and 99.8 % of the seeds pass. One band for all six fits would have to
// be 1.46 % (the 99th percentile of a seed's worst error); the former 0.5 % was
// 0.9 sd of the K = 3 wZ transmission fit and passed by the luck of one seed.
constexpr double kSigmas = 3.5;

// Spectra from the formula with a known K: exact data give K exactly, noisy
// data K within the spread that the noise implies.
TEST(Ddt, FitRecoversKnownStiffness) {
  for (double spec : kSpecs) {
    const double w_peak = 2.0 * bpm::kPi * 15e3, K = spec * w_peak * kZ;
    std::vector<double> omega, t_exact, r_exact;
    for (double f = 3e3; f <= 33e3; f += 100.0) {
      const double w = 2.0 * bpm::kPi * f;
      omega.push_back(w);
      t_exact.push_back(bpm::ddt::transmission(w, K, kZ));
      r_exact.push_back(bpm::ddt::reflection(w, K, kZ));
    }
    using bpm::ddt::Coefficient;
    // exact data: exact K (LM stops at xtol 1e-12 on ln K), zero residual
    const auto fe = bpm::ddt::fit_stiffness(omega, t_exact, kZ, Coefficient::kTransmission);
    EXPECT_NEAR(fe.K / K, 1.0, 1e-9) << spec;
    EXPECT_LT(fe.max_abs_residual, 1e-9);
    EXPECT_EQ(fe.residuals.size(), omega.size());
    EXPECT_NEAR(fe.K_literal_eq1, 4.0 * fe.K, 1e-12 * fe.K);  // a product: round-off only
    const auto fre = bpm::ddt::fit_stiffness(omega, r_exact, kZ, Coefficient::kReflection);
    EXPECT_NEAR(fre.K / K, 1.0, 1e-9) << spec;
  }
  const auto n = noisy_fits(7);
  // The residual is the noise: rms kNoise/sqrt3 = 0.58 % of a ratio <= 1; the
  // sample rms of 301 uniform values scatters by 2.6 % (1 sd) about it: 10 %.
  EXPECT_LT(n.max_rms, 1.1 * kNoise / std::sqrt(3.0));
  for (int s = 0; s < 3; ++s)
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(n.err[s][c], 0.0, kSigmas * n.predicted_sd[s][c])
          << "spec " << kSpecs[s] << " coef " << c;
}

// The sweep behind kSigmas (run with --gtest_also_run_disabled_tests
// --gtest_filter=Ddt.DISABLED_NoiseSweep): per fit the sd of K_fit/K - 1 over
// 1000 seeds against the linearised prediction, the 99th percentile of each
// seed's worst error and the fraction of seeds within the tolerance.
TEST(Ddt, DISABLED_NoiseSweep) {
  constexpr int kSeeds = 1000;
  std::vector<double> worst;
  int passed = 0;
  double sum[3][2] = {}, sq[3][2] = {}, pred[3][2] = {};
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto n = noisy_fits(seed);
    worst.push_back(n.worst);
    bool ok = true;
    for (int s = 0; s < 3; ++s)
      for (int c = 0; c < 2; ++c) ok &= std::abs(n.err[s][c]) <= kSigmas * n.predicted_sd[s][c];
    passed += ok;
    for (int s = 0; s < 3; ++s)
      for (int c = 0; c < 2; ++c)
        sum[s][c] += n.err[s][c], sq[s][c] += n.err[s][c] * n.err[s][c],
            pred[s][c] = n.predicted_sd[s][c];
  }
  for (int s = 0; s < 3; ++s)
    for (int c = 0; c < 2; ++c) {
      const double mean = sum[s][c] / kSeeds;
      const double sd = std::sqrt(sq[s][c] / kSeeds - mean * mean);
      std::printf("spec %.1f %s: mean %+.2e sd %.3e predicted sd %.3e\n", kSpecs[s],
                  c ? "R" : "T", mean, sd, pred[s][c]);
    }
  std::sort(worst.begin(), worst.end());
  const double pass = static_cast<double>(passed) / kSeeds;
  std::printf("worst error per seed: median %.3e, 99th percentile %.3e, max %.3e\n",
              worst[kSeeds / 2], worst[kSeeds * 99 / 100 - 1], worst.back());
  std::printf("seeds with every fit within %.1f predicted sd: %.1f %%\n", kSigmas, 100.0 * pass);
  EXPECT_GE(pass, 0.99);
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
