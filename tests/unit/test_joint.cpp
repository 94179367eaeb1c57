// Joint generation and the hard squeeze of the joint law (Resende et al.
// 2010, Sect. 2.5, Figs. 6-8).
#include <gtest/gtest.h>

#include <cmath>

#include "bpm/core/boundary.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/build/lattice.hpp"
#include "bpm/core/neighbours.hpp"
#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::Model small_lattice() {
  const bpm::LatticeParams lp{"hexagonal", 0.02,  0.03, 0.665e-3, 2977.0,
                              {6.2e10, 2.48e10, 0.5, 1e30, 1e30}, 1e-3};
  return bpm::build_lattice(lp);
}

bpm::json joint_params() {
  return {{"height_fraction", 0.5}, {"band_half_width_m", 0.7e-3}, {"wall_gap_m", 1.33e-3},
          {"deletion", "nearer"}, {"d_ki", 0.01}, {"d_kf", 1.0}, {"d_radius", 0.1},
          {"friction", 0.5}};
}

bool halves_apart(const bpm::Model& m, double y) {
  const auto& p = m.particles;
  for (const auto& [i, j] : bpm::find_pairs(p, 0.0))
    if ((p.y[i] < y) != (p.y[j] < y)) return false;
  for (std::size_t k = 0; k < m.contacts().size(); ++k)  // the list also holds open pairs
    if (m.contacts().bonded[k] && (p.y[m.contacts().i[k]] < y) != (p.y[m.contacts().j[k]] < y))
      return false;
  return true;
}

}  // namespace

// Both deletion rules part the halves of an unorganised packing; the greedy
// cover needs fewer balls (in the paper's specimen 54 against 62).
TEST(Joint, FewestDeletionPartsTheHalvesWithFewerBalls) {
  const auto rock = bpm::test::small_bpm(0.04, 0.02, 11);
  std::size_t deleted[2];
  for (const char* how : {"nearer", "fewest"}) {
    auto m = rock;
    auto j = joint_params();
    j["band_half_width_m"] = 0.0;
    j["deletion"] = how;
    const auto report = bpm::cut_joint(m, bpm::JointParams::from_json(j, m));
    EXPECT_TRUE(halves_apart(m, report["joint_y_m"])) << how;
    deleted[std::string(how) == "fewest"] = report["balls_deleted"].get<std::size_t>();
  }
  EXPECT_LT(deleted[1], deleted[0]);
  EXPECT_GT(deleted[1], 0u);
}

TEST(Joint, NoContactOrBondJoinsTheHalves) {
  auto m = small_lattice();
  const std::size_t n0 = m.particles.size();
  const auto report = bpm::cut_joint(m, bpm::JointParams::from_json(joint_params(), m));
  const double y = report["joint_y_m"];
  const auto& p = m.particles;
  for (const auto& [i, j] : bpm::find_pairs(p, 0.0))
    EXPECT_EQ(p.y[i] < y, p.y[j] < y) << "balls " << i << " and " << j << " touch across";
  for (std::size_t k = 0; k < m.contacts().size(); ++k)
    EXPECT_EQ(p.y[m.contacts().i[k]] < y, p.y[m.contacts().j[k]] < y) << "a bond crosses";
  EXPECT_EQ(report["balls_deleted"].get<std::size_t>() + p.size(), n0);
  EXPECT_GT(m.members("joint_lower").size(), 0u);
  EXPECT_GT(m.members("joint_upper").size(), 0u);
  EXPECT_GT(report["aperture_mean_m"].get<double>(), 0.0);
  ASSERT_EQ(m.laws.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<bpm::JointBilinearLaw>(m.laws[1]));
}

TEST(Joint, NewContactsAcrossTheJointUseTheJointLaw) {
  auto m = small_lattice();
  bpm::cut_joint(m, bpm::JointParams::from_json(joint_params(), m));
  const auto lower = m.members("joint_lower"), upper = m.members("joint_upper");
  EXPECT_EQ(m.law_for_pair(lower.front(), upper.front()), 1);
  EXPECT_EQ(m.law_for_pair(upper.front(), lower.front()), 1);
  EXPECT_EQ(m.law_for_pair(lower.front(), lower.back()), 0);
  // not only the walls: any two balls of opposite halves
  const auto low_half = m.members("lower"), up_half = m.members("upper");
  EXPECT_EQ(m.law_for_pair(low_half.front(), up_half.back()), 1);
}

TEST(Joint, BadParametersAreRefused) {
  const auto m = small_lattice();
  auto refused = [&](const char* key, double value) {
    auto j = joint_params();
    j[key] = value;
    try {
      bpm::JointParams::from_json(j, m);
    } catch (const bpm::InputError& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused("d_ki", 0.0));
  EXPECT_TRUE(refused("d_ki", 1.5));
  EXPECT_TRUE(refused("d_kf", 0.0));
  EXPECT_TRUE(refused("d_kf", 1.01));
  EXPECT_TRUE(refused("d_radius", -0.1));
  EXPECT_TRUE(refused("band_half_width_m", 1.0));  // wider than the 30 mm specimen
  auto j = joint_params();
  j["deletion"] = "random";
  EXPECT_THROW(bpm::JointParams::from_json(j, m), bpm::InputError);
  j.erase("deletion");  // required, like every other key: no hidden default
  try {
    bpm::JointParams::from_json(j, m);
    ADD_FAILURE() << "a missing 'deletion' was accepted";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'deletion'"), std::string::npos) << e.what();
  }
}

// Fig. 7: with too soft a contact, opposite balls pass through each other and
// the repulsion reverses. The bilinear law stiffens to the rock's kn after
// d_radius * r_min, so even a load far above the paper's 120 MPa keeps the
// overlap well below the radius and the centres in order.
TEST(Joint, HardSqueezeNeverCrossesCentres) {
  const double r = 0.665e-3, kn = 6.2e10;
  bpm::Model m;
  m.laws.push_back(bpm::LinearBondedLaw{{kn, kn / 2.5, 0.5, 1e30, 1e30}});
  m.laws.push_back(bpm::JointBilinearLaw{{kn, kn / 2.5, 0.01, 1.0, 0.1, 0.5}});
  const auto lo = m.groups.add("joint_lower"), up = m.groups.add("joint_upper");
  m.pair_rules.push_back({lo, up, 1});
  m.particles.add(0.0, 0.0, r, 3150.0, lo);
  m.particles.add(0.0, 2.0 * r, r, 3150.0, up);
  // 10x the force of 120 MPa on one ball (sigma * 2r * t)
  bpm::BoundaryCondition bottom, top;
  bottom.group = "joint_lower";
  bottom.fixed = bpm::kDofX | bpm::kDofY | bpm::kDofRot;
  top.group = "joint_upper";
  top.fixed = bpm::kDofX | bpm::kDofRot;
  top.stress_y = -10.0 * 120e6;
  auto b = bpm::build_boundaries(m, {bottom, top});
  bpm::Stepper s(m, {.dt = 1e-8, .local_damping = 0.7, .skin = 0.2 * r}, std::move(b));
  double max_overlap = 0.0;
  for (int k = 0; k < 20000; ++k) {
    s.step();
    ASSERT_GT(m.particles.y[1], m.particles.y[0]) << "centres crossed at step " << k;
    max_overlap = std::max(max_overlap, 2.0 * r - (m.particles.y[1] - m.particles.y[0]));
  }
  // static overlap from the bilinear law: F = kn (d_ki U* + d_kf (U - U*))
  const double force = 10.0 * 120e6 * 2.0 * r, u_star = 0.1 * r;
  const double u_static = u_star + (force / kn - 0.01 * u_star) / 1.0;
  // 20000 steps at local damping 0.7 leave the pair at rest to far below
  // 1e-3 of the overlap; 1e-3 tells the second branch (kn) from the first
  // (0.01 kn, which would give an overlap ~100x larger) and from a d_kf 0.2 %
  // off, and it is what "static" means for this check.
  EXPECT_NEAR(2.0 * r - (m.particles.y[1] - m.particles.y[0]), u_static, 1e-3 * u_static);
  EXPECT_LT(max_overlap, 0.5 * r);  // Fig. 7's failure is an overlap near 2r: half a radius is far from it
}
