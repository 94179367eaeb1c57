// Genesis of the BPM on a small vessel: bad input, determinism, packing sanity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "bpm/build/genesis.hpp"
#include "bpm/core/io.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::json small_params() { return bpm::test::small_bpm_params(0.012, 0.02, 7); }

std::string error_of(const bpm::json& j) {
  try {
    bpm::GenesisParams::from_json(j);
  } catch (const bpm::InputError& e) {
    return e.what();
  }
  return "";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

// The old method's genesis: N from the final porosity, walls that move.
bpm::json servo_params() {
  auto j = small_params();
  j["genesis"] = "vessel_servo";
  j.erase("initial_porosity");
  j["porosity"] = 0.143;
  return j;
}

TEST(Genesis, RefusesImpossiblePorosity) {
  struct Case { const char* method; const char* key; double value; const char* shown; };
  // vessel_servo: below the densest packing of disks; radius_scaling: an
  // initial porosity so low that the grown disks would overlap by more than
  // the vessel stage's contact search holds
  for (const Case c : {Case{"vessel_servo", "porosity", 0.05, "= 0.05 "},
                       Case{"radius_scaling", "initial_porosity", 0.01, "= 0.01 "},
                       Case{"radius_scaling", "initial_porosity", 0.6, "= 0.6 "}}) {
    auto j = std::string(c.method) == "vessel_servo" ? servo_params() : small_params();
    j[c.key] = c.value;
    const auto e = error_of(j);
    EXPECT_NE(e.find(c.key), std::string::npos) << e;
    EXPECT_NE(e.find(c.shown), std::string::npos) << e;
  }
}

TEST(Genesis, RefusesTheOtherMethodsPorosityAndUnknownMethods) {
  auto j = small_params();
  j["porosity"] = 0.143;  // a key radius_scaling does not use
  auto e = error_of(j);
  EXPECT_NE(e.find("'porosity' is not a key of genesis \"radius_scaling\""), std::string::npos) << e;
  j = servo_params();
  j["initial_porosity"] = 0.087;
  e = error_of(j);
  EXPECT_NE(e.find("'initial_porosity' is not a key"), std::string::npos) << e;
  j = small_params();
  j["genesis"] = "grow";
  e = error_of(j);
  EXPECT_NE(e.find("'genesis' = \"grow\""), std::string::npos) << e;
  EXPECT_NE(e.find("vessel_servo"), std::string::npos) << e;
}

TEST(Genesis, RefusesEmptyRadiusRange) {
  auto j = small_params();
  j["radius_min_m"] = 0.9e-3;
  const auto e = error_of(j);
  EXPECT_NE(e.find("radius range is empty"), std::string::npos) << e;
  EXPECT_NE(e.find("radius_max_m"), std::string::npos) << e;
}

TEST(Genesis, RefusesVesselSmallerThanADisk) {
  auto j = small_params();
  j["width_m"] = 1.0e-3;  // narrower than the largest disk (1.66 mm)
  const auto e = error_of(j);
  EXPECT_NE(e.find("width_m"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(Genesis, ParticleCountFollowsPorosity) {
  // (1 - n) W H / (pi <r^2>), <r^2> = (a^2 + ab + b^2) / 3, with n the
  // initial porosity of radius_scaling and the final one of vessel_servo
  const double r2 = (0.25e-6 + 0.5e-3 * 0.83e-3 + 0.83e-3 * 0.83e-3) / 3.0;
  const auto p = bpm::GenesisParams::from_json(small_params());
  // 0.5: the count is the formula rounded to an integer
  EXPECT_NEAR(static_cast<double>(p.particle_count()),
              0.913 * 0.012 * 0.02 / (bpm::kPi * r2), 0.5);
  const auto q = bpm::GenesisParams::from_json(servo_params());
  EXPECT_NEAR(static_cast<double>(q.particle_count()),
              0.857 * 0.012 * 0.02 / (bpm::kPi * r2), 0.5);
  // the paper's specimen: 90 x 600 mm at n0 = 0.087 holds the paper's 34,773
  auto j = small_params();
  j["width_m"] = 0.09;
  j["height_m"] = 0.6;
  const auto paper = bpm::GenesisParams::from_json(j);
  // The formula gives 34,774; n0 = 0.087 is given to three digits, and its
  // +-0.0005 moves N by 0.0005 / 0.913 = 0.055 %, 19 disks (the report's 2 %
  // judges the packed specimen, not this count)
  EXPECT_NEAR(static_cast<double>(paper.particle_count()), 34773.0, 0.0005 / 0.913 * 34773.0);
}

TEST(Genesis, SmallVesselIsDeterministicAndBonded) {
  const auto p = bpm::GenesisParams::from_json(small_params());
  bpm::GenesisLog log;
  const auto a = bpm::build_bpm(p, &log);
  const auto b = bpm::build_bpm(p);
  const std::string fa = ::testing::TempDir() + "genesis_a.bin";
  const std::string fb = ::testing::TempDir() + "genesis_b.bin";
  bpm::save_state(fa, a);
  bpm::save_state(fb, b);
  EXPECT_EQ(slurp(fa), slurp(fb)) << "same seed, different state files";
  auto j = small_params();
  j["seed"] = 8;
  const auto c = bpm::build_bpm(bpm::GenesisParams::from_json(j));
  EXPECT_NE(a.particles.x, c.particles.x);
  const auto r = bpm::bpm_packing_report(a, log);
  EXPECT_EQ(r["n_particles"].get<std::size_t>() + r["balls_deleted_unbonded"].get<std::size_t>(),
            p.particle_count());
  EXPECT_GT(r["coordination_number"].get<double>(), 3.0);
  EXPECT_LT(r["porosity"].get<double>(), 0.25);
  for (const char* g : {"bottom", "top", "left", "right"}) EXPECT_GT(a.members(g).size(), 0u) << g;
  // the released specimen carries no net stress: what the relaxation leaves
  // (force ratio 1e-4) is far below a tenth of the installed sigma0, which the
  // bound tells apart from a specimen still under its installation stress
  const auto s = bpm::average_stress(a);
  EXPECT_LT(std::abs(s[0]) + std::abs(s[1]), 0.1 * p.isotropic_stress);
  std::remove(fa.c_str());
  std::remove(fb.c_str());
}

namespace {

// Checks shared by both methods on a 60 x 60 mm vessel (about 2,200 disks,
// a second): radii fill the range the method promises, floaters are filled,
// few balls are deleted, and the strips are a few diameters deep at most.
void expect_sound_specimen(const bpm::GenesisParams& p, const bpm::Model& m,
                           const bpm::GenesisLog& log, double r_lo, double r_hi) {
  const auto& r = m.particles.radius;
  ASSERT_GT(r.size(), 2000u);
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  EXPECT_GE(*lo, r_lo * (1.0 - 1e-12));
  EXPECT_LE(*hi, r_hi * (1.0 + 1e-12));
  const auto rep = bpm::bpm_packing_report(m, log);
  EXPECT_EQ(rep["radius_histogram"]["below_range"].get<std::size_t>(), 0u);
  EXPECT_EQ(rep["radius_histogram"]["above_range"].get<std::size_t>(), 0u);
  // floaters (fewer than 3 bonds) away from the walls: at most 1 %, the
  // genesis' promise. The layer along a wall has neighbours on one side only
  // and floats more often; it is 8 % of this small square's balls (one
  // diameter of a 60 mm side), against 1.3 % of the paper's specimen.
  const auto box = bpm::bounding_box(m.particles);
  std::vector<int> bonds(r.size(), 0);
  for (std::size_t k = 0; k < m.contacts().size(); ++k)
    if (m.contacts().bonded[k]) { ++bonds[m.contacts().i[k]]; ++bonds[m.contacts().j[k]]; }
  std::size_t inner = 0, inner_floaters = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& q = m.particles;
    const double edge = std::min({q.x[i] - box.xmin, box.xmax - q.x[i], q.y[i] - box.ymin,
                                  box.ymax - q.y[i]});
    if (edge < 2.0 * p.r_max) continue;
    ++inner;
    inner_floaters += bonds[i] < 3 ? 1 : 0;
  }
  EXPECT_LE(static_cast<double>(inner_floaters), 0.01 * static_cast<double>(inner));
  EXPECT_LE(log.balls_deleted, r.size() / 100);
  for (const char* g : {"bottom", "top", "left", "right"}) {
    const double d = m.meta["strip_depth_m"][g].get<double>();
    EXPECT_LE(d, 4.0 * p.r_max) << g;
    EXPECT_GE(d, p.strip_depth) << g;
  }
  // the bounding box stays within a radius of the vessel step 2 left
  const auto b = bpm::bounding_box(m.particles);
  EXPECT_LT(b.width(), log.vessel_width + p.r_max);
  EXPECT_LT(b.height(), log.vessel_height + p.r_max);
}

bpm::json square(bpm::json j) {
  j["width_m"] = 0.06;
  j["height_m"] = 0.06;
  j["seed"] = 1;
  return j;
}

}  // namespace

// Potyondy & Cundall's order: the vessel does not move, every radius is
// multiplied by one factor s, and the stress reached is sigma0.
TEST(Genesis, RadiusScalingKeepsTheVesselAndScalesTheRadii) {
  const auto p = bpm::GenesisParams::from_json(square(small_params()));
  bpm::GenesisLog log;
  const auto m = bpm::build_bpm(p, &log);
  const double s = log.radius_scale_factor;
  EXPECT_EQ(log.vessel_width, p.width);
  EXPECT_EQ(log.vessel_height, p.height);
  // n0 = 8.7 % overlaps: the disks must shrink, but not below the random
  // loose packing of disks (area fraction 0.77, s^2 = 0.77 / 0.913)
  EXPECT_LT(s, 1.0);
  EXPECT_GT(s, std::sqrt(0.77 / 0.913));
  expect_sound_specimen(p, m, log, s * p.r_min, s * p.r_max);
  // step 2 stopped within Potyondy & Cundall's 10 % of sigma0
  const auto& stage = log.steps.at(1);
  ASSERT_EQ(stage.at("stage"), "radius_scaling");
  EXPECT_NEAR(stage.at("contact_stress_Pa").get<double>(), p.isotropic_stress,
              0.1 * p.isotropic_stress);
  // disk area = s^2 times the drawn area, but for the floaters refilled in
  // step 3 and the balls deleted in step 4 (each under 1 % of N)
  double area = 0.0;
  for (double r : m.particles.radius) area += bpm::kPi * r * r;
  EXPECT_NEAR(area / (p.width * p.height), (1.0 - p.porosity) * s * s,
              0.02 * (1.0 - p.porosity) * s * s);
}

// The earlier method keeps the drawn radii and moves the walls.
TEST(Genesis, VesselServoKeepsTheDrawnRadii) {
  const auto p = bpm::GenesisParams::from_json(square(servo_params()));
  bpm::GenesisLog log;
  const auto m = bpm::build_bpm(p, &log);
  EXPECT_EQ(log.radius_scale_factor, 1.0);
  EXPECT_GT(log.vessel_area_factor, 1.0);  // 14.3 % is below jamming: the walls give way
  expect_sound_specimen(p, m, log, p.r_min, p.r_max);
}

// An outlier ball far below the specimen must not turn the bottom strip into
// a slab: the depth is capped at two largest diameters.
TEST(Genesis, StripDepthIsCappedAgainstAnOutlier) {
  auto j = small_params();
  const auto p = bpm::GenesisParams::from_json(j);
  auto m = bpm::build_bpm(p);
  const auto b = bpm::bounding_box(m.particles);
  m.particles.add(0.5 * (b.xmin + b.xmax), b.ymin - 0.05, p.r_min, p.rho_ball);
  const auto d = bpm::assign_bpm_strips(m, p.strip_depth);
  for (double di : d) EXPECT_LE(di, 4.0 * p.r_max);
}

// The interior porosity sums the disk area inside a window. The part of a
// disk inside an axis-aligned box is, by symmetry, the whole disk when it is
// inside, half when its centre is on an edge, a quarter on a corner and none
// outside; for a chord cut at distance a from the centre it is
//   r^2 (pi/2 + asin(a/r)) + a sqrt(r^2 - a^2)  (the larger segment).
// The midpoint rule promises 1e-4 of pi r^2.
TEST(Genesis, DiskAreaInsideABox) {
  const bpm::Box w{0.0, 1.0, 0.0, 2.0};
  const double r = 0.1, full = bpm::kPi * r * r, tol = 1e-4 * full;
  EXPECT_EQ(bpm::disk_area_in(w, 0.5, 1.0, r), full);
  EXPECT_NEAR(bpm::disk_area_in(w, 0.0, 1.0, r), 0.5 * full, tol);
  EXPECT_NEAR(bpm::disk_area_in(w, 0.5, 2.0, r), 0.5 * full, tol);
  EXPECT_NEAR(bpm::disk_area_in(w, 1.0, 0.0, r), 0.25 * full, tol);
  EXPECT_EQ(bpm::disk_area_in(w, -0.2, 1.0, r), 0.0);
  const double a = 0.04;  // centre a inside the right edge
  const double segment = r * r * (0.5 * bpm::kPi + std::asin(a / r)) + a * std::sqrt(r * r - a * a);
  EXPECT_NEAR(bpm::disk_area_in(w, 1.0 - a, 1.0, r), segment, tol);
}
