// The sweep chooses each band's path by the flag of the law its contacts use
// (docs/step_loop.md#the-paths), not by the law's place in the model's law
// table. Two models that differ only in where the linear law stands in the
// table must take the same paths and step to the same bits. A band whose
// contacts use two laws runs contact by contact; where the lanes would have
// used window groups, which keep the contact-by-contact order of additions,
// and every path rounds like the one-contact law, it gives the same bits.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "bpm/core/laws.hpp"
#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

// m's balls jittered by 1e-3 of a radius and given random velocities and
// spins, so that every contact carries normal and shear force.
bpm::Model stirred(bpm::Model m) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto& p = m.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += 1e-3 * p.radius[i] * u(rng);
    p.y[i] += 1e-3 * p.radius[i] * u(rng);
    p.vx[i] = 0.01 * u(rng);  // m/s
    p.vy[i] = 0.01 * u(rng);
    p.omega[i] = 10.0 * u(rng);  // rad/s
  }
  return m;
}

// The same model with a joint law put first in its table: the rock's
// contacts, and any that form, use the linear law at `index`.
bpm::Model with_linear_law_at(bpm::Model m, std::uint8_t index) {
  const bpm::ContactLaw linear = m.laws[0];
  m.laws = {bpm::JointBilinearLaw{{6.2e10, 2.48e10, 0.1, 0.8, 0.05, 0.6}}};
  while (m.laws.size() < index) m.laws.push_back(linear);
  m.laws.insert(m.laws.begin() + index, linear);
  for (auto& law : m.edit_contacts().law) law = index;
  const bpm::GroupMask all = m.groups.add("all");
  for (auto& g : m.particles.groups) g |= all;
  m.pair_rules = {bpm::PairRule{all, all, index}};
  return m;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

struct Stepped {
  bpm::Model model;
  bpm::SweepPaths paths;
};

Stepped steps(bpm::Model m, int n) {
  bpm::Stepper stepper(m, {.dt = 5e-8}, bpm::BoundarySet{});
  const bpm::SweepPaths paths = stepper.sweep_paths();
  stepper.run(n);
  return {std::move(m), paths};
}

void expect_same_state(const bpm::Model& a, const bpm::Model& b) {
  const auto &p = a.particles, &q = b.particles;
  EXPECT_TRUE(same_bits(p.x, q.x));
  EXPECT_TRUE(same_bits(p.y, q.y));
  EXPECT_TRUE(same_bits(p.vx, q.vx));
  EXPECT_TRUE(same_bits(p.omega, q.omega));
  EXPECT_TRUE(same_bits(p.fx, q.fx));
  EXPECT_TRUE(same_bits(p.moment, q.moment));
  EXPECT_TRUE(same_bits(a.contacts().shear_force, b.contacts().shear_force));
}

}  // namespace

TEST(SweepPaths, TheLanePathsFollowTheLawNotItsPlace) {
  // some 9,300 balls: octet groups, two chunks
  const bpm::Model start =
      stirred(bpm::test::lattice("hexagonal", 0.09, 0.16, 0.665e-3, 6.2e10, 2.48e10, 2977.0));
  const Stepped first = steps(start, 200), second = steps(with_linear_law_at(start, 1), 200);
  const std::size_t n = first.model.contacts().size();
  ASSERT_EQ(n, second.model.contacts().size());
  // the lattice's bands are octet bands, but for a few contacts at the edges
  EXPECT_GT(first.paths.octet + first.paths.grouped, 0.9 * n);
  EXPECT_EQ(second.paths.octet, first.paths.octet);
  EXPECT_EQ(second.paths.grouped, first.paths.grouped);
  EXPECT_EQ(second.paths.single, first.paths.single);
  expect_same_state(first.model, second.model);
  EXPECT_GT(bpm::test::max_abs(first.model.contacts().shear_force), 0.0);
}

// On a BPM the bands keep the window groups, stored in the same order as
// contact by contact, so the two-law bands must give the same bits.
TEST(SweepPaths, ABandOfTwoLawsRunsContactByContactToTheSameBits) {
  const bpm::Model start = stirred(bpm::test::small_bpm(0.03, 0.03, 3));
  // every other contact on a second copy of the linear law
  bpm::Model mixed = with_linear_law_at(start, 1);
  mixed.laws.push_back(mixed.laws[1]);
  auto& mc = mixed.edit_contacts();
  for (std::size_t k = 0; k < mc.size(); k += 2) mc.law[k] = 2;
  const Stepped plain = steps(start, 200), two_laws = steps(mixed, 200);
  ASSERT_EQ(plain.paths.octet, 0u);
  EXPECT_GT(plain.paths.grouped, 0.5 * plain.model.contacts().size());
  EXPECT_EQ(two_laws.paths.octet + two_laws.paths.grouped, 0u);
  EXPECT_EQ(two_laws.paths.single, two_laws.model.contacts().size());
  expect_same_state(plain.model, two_laws.model);
}
