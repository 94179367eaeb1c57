// Joint profile generators and roughness measures (docs/joint_profiles.md):
// each measure is checked against the value its formula gives for a
// profile whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "bpm/build/joint_profile.hpp"
#include "bpm/build/roughness.hpp"
#include "io_test_helpers.hpp"

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kWidth = 0.09;  // m, the paper's specimen width

double sinc(double u) { return u == 0.0 ? 1.0 : std::sin(u) / u; }

bpm::json self_affine_params(double hurst, int seed) {
  return {{"kind", "self_affine"}, {"hurst", hurst}, {"rms_height_m", 0.5e-3},
          {"longest_wavelength_m", kWidth}, {"shortest_wavelength_m", kWidth / 1024},
          {"seed", seed}};
}

// The synthesis grid of self_affine_params: 16 nodes per shortest wavelength
// of width/1024, a power of two already.
constexpr std::size_t kGrid = bpm::kSamplesPerShortestWavelength * 1024;

bpm::SampledProfile grid_samples(const bpm::json& j) {
  return bpm::sample_profile(bpm::JointProfile::from_json(j, kWidth), kGrid, kWidth / kGrid);
}

}  // namespace

// The scatter of the estimate: for independent chi-square bins, the log-
// periodogram slope over the 1024 bins between the cut-offs has a standard
// error sqrt((pi^2/6) / sum (ln k - mean)^2) = 0.041, so 0.020 in H. Here the
// amplitudes are exact and only the phases are random, but the Hann window
// mixes neighbouring bins with random phases; over 300 seeds the error of H
// was 0.025 rms, below 0.003 in the mean, at most 0.082. The tolerance of
// 0.1 is 4 standard errors, while a wrong exponent in the synthesis or in
// H = (-slope - 1) / 2 moves H by 0.25 or more.
TEST(ProfileSelfAffine, SpectrumGivesBackTheHurstExponent) {
  for (double hurst : {0.3, 0.5, 0.8})
    for (int seed : {1, 2, 3, 4, 5}) {
      const auto s = grid_samples(self_affine_params(hurst, seed));
      const auto spectrum = bpm::power_spectrum(s.z_m, kWidth / kGrid);
      const double h = bpm::spectral_hurst(spectrum, kWidth, kWidth / 1024);
      std::printf("H %.1f seed %d: recovered %.4f\n", hurst, seed, h);
      EXPECT_NEAR(h, hurst, 0.1) << "seed " << seed;
      // scaled on the grid: rms exact but for rounding
      EXPECT_NEAR(bpm::rms_height(s.z_m), 0.5e-3, 1e-12) << "seed " << seed;
    }
}

TEST(ProfileSelfAffine, SameSeedSameBytesOtherSeedOtherProfile) {
  const auto a = grid_samples(self_affine_params(0.6, 7));
  const auto b = grid_samples(self_affine_params(0.6, 7));
  ASSERT_EQ(a.z_m.size(), b.z_m.size());
  EXPECT_EQ(std::memcmp(a.z_m.data(), b.z_m.data(), a.z_m.size() * sizeof(double)), 0);
  const auto c = grid_samples(self_affine_params(0.6, 8));
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.z_m.size(); ++k) same += a.z_m[k] == c.z_m[k];
  // independent phases: two samples agree only by accident
  EXPECT_LT(same, a.z_m.size() / 100);
}

// Whole numbers of periods over the window: on n equally spaced samples of
// one period sin^2 averages to 1/2 exactly (discrete orthogonality, 2 m < n),
// and the cross terms and the mean vanish, so rms = sqrt(sum a^2 / 2) but
// for rounding. A forward difference over dx sees a sine of wavenumber k with
// slope amplitude a k sinc(k dx / 2), so over the n differences of one period
//   Z2 = sqrt(sum (a k sinc(k dx/2))^2 / 2),
// between sinc(pi dx / lambda_min) times the formula's sqrt(sum (2 pi a / lambda)^2 / 2)
// and the formula itself.
TEST(ProfileSines, RmsAndZ2FollowFromAmplitudesAndWavelengths) {
  const std::vector<double> periods = {3, 7, 20}, amplitudes = {1e-3, 0.4e-3, 0.15e-3};
  std::vector<double> wavelengths;
  for (double m : periods) wavelengths.push_back(kWidth / m);
  const bpm::json j = {{"kind", "sines"}, {"wavelengths_m", wavelengths},
                       {"amplitudes_m", amplitudes}, {"phases_rad", {0.3, 1.1, 2.0}}};
  const auto profile = bpm::JointProfile::from_json(j, kWidth);
  const std::size_t n = 1000;
  const double dx = kWidth / n;
  double square = 0.0, slope_square = 0.0;
  for (std::size_t i = 0; i < periods.size(); ++i) {
    square += amplitudes[i] * amplitudes[i] / 2.0;
    const double slope = kTwoPi * amplitudes[i] / wavelengths[i];
    slope_square += slope * slope / 2.0;
  }
  const double rms = bpm::rms_height(bpm::sample_profile(profile, n, dx).z_m);
  EXPECT_NEAR(rms, std::sqrt(square), 1e-12 * std::sqrt(square));
  // n + 1 samples: the n differences of the whole window
  const double z2 = bpm::z2_slope(bpm::sample_profile(profile, n + 1, dx));
  const double formula = std::sqrt(slope_square);
  const double lowest = sinc(0.5 * kTwoPi * dx / wavelengths.back()) * formula;
  double sampled_square = 0.0;  // the slopes a forward difference sees
  for (std::size_t i = 0; i < periods.size(); ++i) {
    const double k = kTwoPi / wavelengths[i];
    const double slope = amplitudes[i] * k * sinc(0.5 * k * dx);
    sampled_square += slope * slope / 2.0;
  }
  std::printf("Z2 %.6f, formula %.6f, sampling bound %.6f\n", z2, formula, lowest);
  EXPECT_NEAR(z2, std::sqrt(sampled_square), 1e-12 * formula);
  EXPECT_LE(z2, formula * (1.0 + 1e-12));
  EXPECT_GE(z2, lowest * (1.0 - 1e-12));
}

// Wavelengths that are not whole fractions of the window: each shows as the
// spectral bin nearest to it, the wavelength width / round(width / lambda),
// which is within half a bin, |1/found - 1/lambda| <= 1 / (2 width).
TEST(ProfileSines, SpectrumPeaksAtTheNearestBinToEachWavelength) {
  const std::vector<double> wavelengths = {0.0317, 0.0113, 0.0041};
  // power ratios of 1/4 between the lines: far above the Hann sidelobes
  // (-31 dB), so no sidelobe outranks a line
  const bpm::json j = {{"kind", "sines"}, {"wavelengths_m", wavelengths},
                       {"amplitudes_m", {1e-3, 0.5e-3, 0.25e-3}}, {"phases_rad", {0.2, 0.9, 2.5}}};
  const std::size_t n = 1000;
  const double dx = kWidth / n;
  const auto s = bpm::sample_profile(bpm::JointProfile::from_json(j, kWidth), n, dx);
  const auto found = bpm::dominant_wavelengths(bpm::power_spectrum(s.z_m, dx), 3);
  ASSERT_EQ(found.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const double nearest_bin = kWidth / std::round(kWidth / wavelengths[i]);
    std::printf("lambda %.5f m: peak at %.6f m, nearest bin %.6f m\n", wavelengths[i], found[i],
                nearest_bin);
    EXPECT_NEAR(found[i], nearest_bin, 1e-12);
    EXPECT_LE(std::abs(1.0 / found[i] - 1.0 / wavelengths[i]), 0.5 / kWidth);
  }
}

TEST(ProfileFile, PointsAreInterpolatedLinearly) {
  io_test::TempDir dir;
  const std::string path = dir / "profile.txt";
  io_test::write_bytes(path, "# x_m z_m\n0 0\n0.03 0.001\n\n0.09 -0.002\n");
  const auto p = bpm::JointProfile::from_json({{"kind", "file"}, {"path", path}}, kWidth);
  EXPECT_DOUBLE_EQ(p.z(0.015), 0.0005);
  EXPECT_DOUBLE_EQ(p.z(0.06), -0.0005);
  EXPECT_DOUBLE_EQ(p.z(0.09), -0.002);
}

// Each bad input is refused with a message that names what is wrong.
TEST(ProfileParams, BadInputIsRefusedNamingTheKey) {
  io_test::TempDir dir;
  const std::string backwards = dir / "backwards.txt", short_file = dir / "short.txt";
  io_test::write_bytes(backwards, "0 0\n0.05 0\n# a comment\n0.04 0\n0.09 0\n");
  io_test::write_bytes(short_file, "0 0\n0.05 0\n");
  const auto sines = [](std::function<void(bpm::json&)> edit) {
    bpm::json j = {{"kind", "sines"}, {"wavelengths_m", {0.03, 0.01}},
                   {"amplitudes_m", {1e-3, 1e-4}}, {"phases_rad", {0.0, 0.0}}};
    edit(j);
    return j;
  };
  const auto affine = [](std::function<void(bpm::json&)> edit) {
    auto j = self_affine_params(0.5, 1);
    edit(j);
    return j;
  };
  struct Case {
    bpm::json params;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {affine([](auto& j) { j["hurst"] = 0.0; }), {"'hurst'", "(0, 1)"}},
      {affine([](auto& j) { j["hurst"] = 1.0; }), {"'hurst'", "(0, 1)"}},
      {affine([](auto& j) { j["hurst"] = 1.3; }), {"'hurst'", "1.3"}},
      {affine([](auto& j) { j["rms_height_m"] = -1e-3; }), {"'rms_height_m'"}},
      {affine([](auto& j) { j["longest_wavelength_m"] = 0.1; }), {"'longest_wavelength_m'", "0.1"}},
      {affine([](auto& j) { j["shortest_wavelength_m"] = 0.095; }), {"'shortest_wavelength_m'"}},
      {affine([](auto& j) { j["seed"] = 1.5; }), {"'seed'"}},
      {affine([](auto& j) { j.erase("seed"); }), {"missing", "'seed'"}},
      {affine([](auto& j) { j["hurts"] = 0.5; }), {"unknown", "'hurts'"}},
      {sines([](auto& j) { j["wavelengths_m"] = {0.03, 0.1}; }), {"'wavelengths_m[1]'", "0.1"}},
      {sines([](auto& j) { j["wavelengths_m"] = {0.0, 0.01}; }), {"'wavelengths_m[0]'"}},
      {sines([](auto& j) { j["amplitudes_m"] = {1e-3}; }), {"'amplitudes_m'", "1 values"}},
      {sines([](auto& j) { j["phases_rad"] = {0.0, 7.0}; }), {"'phases_rad[1]'"}},
      {sines([](auto& j) { j["period_m"] = 1.0; }), {"unknown", "'period_m'"}},
      {{{"kind", "fractal"}}, {"'kind'", "fractal"}},
      {{{"kind", "flat"}, {"rms_height_m", 1e-3}}, {"unknown", "'rms_height_m'"}},
      {{{"kind", "file"}, {"path", backwards}}, {backwards, "line 4", "line 2", "0.04"}},
      {{{"kind", "file"}, {"path", short_file}}, {"'path'", short_file, "[0, 0.05]"}},
      {{{"kind", "file"}, {"path", dir / "missing.txt"}}, {"missing.txt"}},
  };
  for (const auto& c : cases) {
    try {
      bpm::JointProfile::from_json(c.params, kWidth);
      ADD_FAILURE() << "accepted " << c.params.dump();
    } catch (const bpm::InputError& e) {
      for (const auto& needle : c.needles)
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << c.params.dump() << ": '" << e.what() << "' does not name " << needle;
    }
  }
}
