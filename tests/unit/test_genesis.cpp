// Genesis of the BPM on a small vessel: bad input, determinism, packing sanity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "bpm/genesis.hpp"
#include "bpm/io.hpp"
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

TEST(Genesis, RefusesImpossiblePorosity) {
  auto j = small_params();
  j["porosity"] = 0.05;  // below the densest packing of disks
  const auto e = error_of(j);
  EXPECT_NE(e.find("porosity"), std::string::npos) << e;
  EXPECT_NE(e.find("0.05"), std::string::npos) << e;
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
  const auto p = bpm::GenesisParams::from_json(small_params());
  // (1 - n) W H / (pi <r^2>), <r^2> = (a^2 + ab + b^2) / 3
  const double r2 = (0.25e-6 + 0.5e-3 * 0.83e-3 + 0.83e-3 * 0.83e-3) / 3.0;
  EXPECT_NEAR(static_cast<double>(p.particle_count()),
              0.857 * 0.012 * 0.02 / (bpm::kPi * r2), 1.0);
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
  // the released specimen carries no net stress
  const auto s = bpm::average_stress(a);
  EXPECT_LT(std::abs(s[0]) + std::abs(s[1]), 0.1 * p.isotropic_stress);
  std::remove(fa.c_str());
  std::remove(fb.c_str());
}

// A 60 x 60 mm vessel (about 2,200 disks, one second): the genesis keeps the
// drawn radii (the isotropic stress is installed by the walls), fills the
// floaters, and keeps its boundary strips a few diameters deep at most.
TEST(Genesis, SquareVesselRadiiFloatersStrips) {
  auto j = small_params();
  j["width_m"] = 0.06;
  j["height_m"] = 0.06;
  j["seed"] = 1;
  const auto p = bpm::GenesisParams::from_json(j);
  bpm::GenesisLog log;
  auto m = bpm::build_bpm(p, &log);
  const auto& r = m.particles.radius;
  ASSERT_GT(r.size(), 2000u);
  // (a) every radius in [r_min, r_max]
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  EXPECT_GE(*lo, p.r_min);
  EXPECT_LE(*hi, p.r_max);
  const auto rep = bpm::bpm_packing_report(m, log);
  EXPECT_EQ(rep["radius_histogram"]["below_range"].get<std::size_t>(), 0u);
  EXPECT_EQ(rep["radius_histogram"]["above_range"].get<std::size_t>(), 0u);
  // (b) floaters (fewer than 3 bonds) at most 1 %
  EXPECT_LE(rep["floater_fraction"].get<double>(), 0.01);
  // (c) release deletes only a few unbonded balls, and no strip is deeper
  // than two largest diameters
  EXPECT_LE(log.balls_deleted, r.size() / 100);
  for (const char* g : {"bottom", "top", "left", "right"}) {
    const double d = m.meta["strip_depth_m"][g].get<double>();
    EXPECT_LE(d, 4.0 * p.r_max) << g;
    EXPECT_GE(d, p.strip_depth) << g;
  }
  // the bounding box stays within a radius of the vessel the servo left
  const auto b = bpm::bounding_box(m.particles);
  EXPECT_LT(b.width(), log.vessel_width + p.r_max);
  EXPECT_LT(b.height(), log.vessel_height + p.r_max);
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
