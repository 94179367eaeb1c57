// The joint cut along a profile (docs/joint_profiles.md#the-cut) and the
// roughness of the ball surfaces it leaves (docs/joint_profiles.md#ball-surface).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bpm/build/joint.hpp"
#include "bpm/core/neighbours.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

bpm::json joint_params() {
  return {{"height_fraction", 0.5}, {"band_half_width_m", 0.0}, {"wall_gap_m", 1.33e-3},
          {"deletion", "fewest"}, {"d_ki", 0.01}, {"d_kf", 1.0}, {"d_radius", 0.1},
          {"friction", 0.5}};
}

bpm::json one_sine(double wavelength, double amplitude) {
  return {{"kind", "sines"}, {"wavelengths_m", {wavelength}}, {"amplitudes_m", {amplitude}},
          {"phases_rad", {0.4}}};
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// No contact and no bond joins a ball of the lower half to one of the upper.
bool halves_apart(const bpm::Model& m) {
  const auto lower = m.groups.bit("lower");
  const auto& p = m.particles;
  auto crosses = [&](std::uint32_t i, std::uint32_t j) {
    return bool(p.groups[i] & lower) != bool(p.groups[j] & lower);
  };
  for (const auto& [i, j] : bpm::find_pairs(p, 0.0))
    if (crosses(i, j)) return false;
  for (std::size_t k = 0; k < m.contacts().size(); ++k)
    if (m.contacts().bonded[k] && crosses(m.contacts().i[k], m.contacts().j[k])) return false;
  return true;
}

const bpm::json& at_spacing(const bpm::json& report, int diameters) {
  for (const auto& at : report.at("surface").at("by_spacing"))
    if (at.at("diameters") == diameters) return at;
  throw std::runtime_error("no spacing of " + std::to_string(diameters) + " diameters");
}

}  // namespace

TEST(ProfileCut, ExplicitFlatCutsTheSameBallsAsThePapersCut) {
  const auto rock = bpm::test::small_bpm(0.04, 0.02, 11);
  auto plain = rock, flat = rock;
  auto j = joint_params();
  const auto plain_report = bpm::cut_joint(plain, bpm::JointParams::from_json(j, plain));
  j["profile"] = {{"kind", "flat"}};
  auto flat_report = bpm::cut_joint(flat, bpm::JointParams::from_json(j, flat));
  EXPECT_TRUE(same_bytes(plain.particles.x, flat.particles.x));
  EXPECT_TRUE(same_bytes(plain.particles.y, flat.particles.y));
  EXPECT_TRUE(same_bytes(plain.particles.groups, flat.particles.groups));
  EXPECT_TRUE(same_bytes(plain.contacts().law, flat.contacts().law));
  // the report only gains the surface and its metrics
  EXPECT_TRUE(flat_report.contains("surface"));
  EXPECT_FALSE(plain_report.contains("surface"));
  flat_report.erase("surface");
  auto& metrics = flat_report["metrics"];
  metrics.erase(metrics.begin() + static_cast<long>(plain_report["metrics"].size()), metrics.end());
  EXPECT_EQ(flat_report.dump(), plain_report.dump());
}

// The shifted upper line is lifted by max_s [z(s) - z(s - o)], for one sine
// 2 a |sin(pi o / lambda)|; the search over 8193 points misses the maximum of
// that sine of amplitude A by at most A (k ds)^2 / 8, ds = width / 8192.
TEST(ProfileCut, MatedAndShiftedSineCutsPartTheHalves) {
  const auto rock = bpm::test::small_bpm(0.09, 0.04, 11);
  const double width = bpm::bounding_box(rock.particles).width();
  const double wavelength = width / 2, amplitude = 5e-3, k = 2 * kPi / wavelength;
  for (double offset : {0.0, 6e-3, -6e-3}) {
    auto m = rock;
    auto j = joint_params();
    j["profile"] = one_sine(wavelength, amplitude);
    j["upper_offset_m"] = offset;
    const auto report = bpm::cut_joint(m, bpm::JointParams::from_json(j, m));
    EXPECT_TRUE(halves_apart(m)) << "offset " << offset;
    EXPECT_GT(m.members("joint_lower").size(), 0u);
    EXPECT_GT(m.members("joint_upper").size(), 0u);
    const double lift = 2 * amplitude * std::abs(std::sin(0.5 * k * offset));
    const double ds = width / 8192;
    EXPECT_NEAR(report["surface"]["upper_lift_m"].get<double>(), lift,
                lift * (k * ds) * (k * ds) / 8 + 1e-15) << "offset " << offset;
  }
}

// The ball surface of a sine 34 ball diameters long follows it. Sampled 4
// diameters apart (5.3 mm, lambda / 8.5) the line is nearly straight from
// one point to the next, so the surface differs from it by the granularity
// a straight cut leaves in the same packing: by the triangle inequality for
// rms values, |Z2_balls - Z2_line| <= Z2 of their difference ~ Z2 of the
// straight cut's surface at that spacing, the tolerance. The amplitude is
// chosen so that the line's Z2 is more than twice that: a surface that did
// not follow the line would miss it by more than the tolerance.
TEST(ProfileCut, BallSurfaceZ2TracksTheInputZ2) {
  const auto rock = bpm::test::small_bpm(0.09, 0.04, 11);
  const double width = bpm::bounding_box(rock.particles).width();
  auto flat = rock, sine = rock;
  auto j = joint_params();
  j["profile"] = {{"kind", "flat"}};
  const auto flat_report = bpm::cut_joint(flat, bpm::JointParams::from_json(j, flat));
  j["profile"] = one_sine(width / 2, 5e-3);
  const auto sine_report = bpm::cut_joint(sine, bpm::JointParams::from_json(j, sine));
  const double input_formula = 2 * kPi * 5e-3 / (width / 2) / std::sqrt(2.0);
  for (const char* half : {"lower", "upper"}) {
    const double granular = at_spacing(flat_report, 4)[half]["balls"]["z2"];
    const auto& at = at_spacing(sine_report, 4)[half];
    const double balls = at["balls"]["z2"], input = at["input"]["z2"];
    std::printf("%s: Z2 balls %.3f, input %.3f (formula %.3f), straight cut's balls %.3f\n", half,
                balls, input, input_formula, granular);
    ASSERT_GT(input, 2 * granular) << half << ": the test would not tell a flat surface apart";
    EXPECT_NEAR(balls, input, granular) << half;
  }
}

TEST(ProfileCut, BadProfileOrOffsetIsRefusedNamingTheKey) {
  const auto m = bpm::test::small_bpm(0.04, 0.02, 11);
  const double width = bpm::bounding_box(m.particles).width();
  auto refused = [&](const bpm::json& j, const std::string& needle) {
    try {
      bpm::JointParams::from_json(j, m);
    } catch (const bpm::InputError& e) {
      return std::string(e.what()).find(needle) != std::string::npos;
    }
    return false;
  };
  auto j = joint_params();
  j["profile"] = one_sine(0.01, 1e-3);
  j["upper_offset_m"] = 1.01 * width;
  EXPECT_TRUE(refused(j, "'upper_offset_m'"));
  j["upper_offset_m"] = -1.01 * width;
  EXPECT_TRUE(refused(j, "'upper_offset_m'"));
  j["upper_offset_m"] = 0.5 * width;
  EXPECT_FALSE(refused(j, "'upper_offset_m'"));
  j["profile"] = one_sine(1.01 * width, 1e-3);  // longer than this specimen's width
  EXPECT_TRUE(refused(j, "'wavelengths_m[0]'"));
  j = joint_params();
  j["upper_offset_m"] = 1e-3;  // nothing to shift
  EXPECT_TRUE(refused(j, "'upper_offset_m'"));
}
