// The sweep keeps its own order of the contacts, so a model's list is never
// reordered by a stepper, and the model still reads the newest histories and
// hands edits to the running step (bpm/core/contact_store.hpp,
// docs/step_loop.md#determinism).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kDt = 5e-8;  // s, below the small BPM's critical step

// A small BPM with random velocities and spins, so that every contact's
// shear force changes from the first step.
bpm::Model moving_bpm() {
  bpm::Model m = bpm::test::small_bpm(0.03, 0.03, 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto& p = m.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.01 * u(rng);  // m/s
    p.vy[i] = 0.01 * u(rng);
    p.omega[i] = 10.0 * u(rng);  // rad/s
  }
  return m;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool in_ij_order(const bpm::Contacts& c) {
  for (std::size_t k = 1; k < c.size(); ++k)
    if (c.i[k - 1] > c.i[k] || (c.i[k - 1] == c.i[k] && c.j[k - 1] >= c.j[k])) return false;
  return true;
}

}  // namespace

// The first contact refresh leaves the list in (i, j) order; the sweep's own
// order is another, and the model's list keeps the first while it runs.
TEST(ContactStore, AStepperLeavesTheModelsOrderAlone) {
  bpm::Model m = moving_bpm();
  bpm::Stepper stepper(m, {.dt = kDt}, bpm::BoundarySet{});
  const auto* order = m.contact_store.step_order();
  ASSERT_NE(order, nullptr);
  std::vector<std::uint32_t> identity(order->size());
  for (std::uint32_t k = 0; k < identity.size(); ++k) identity[k] = k;
  ASSERT_NE(*order, identity) << "the sweep's order must differ, or this test proves nothing";
  stepper.run(20);
  EXPECT_TRUE(in_ij_order(m.contacts()));
}

// Read while the stepper runs, copied while it runs, or read after it is
// gone: the same histories, and not those of the start.
TEST(ContactStore, ReadsDuringARunSeeTheNewestHistories) {
  bpm::Model running = moving_bpm(), finished = moving_bpm();
  bpm::Stepper live(running, {.dt = kDt}, bpm::BoundarySet{});
  const std::vector<double> start = running.contacts().shear_force;
  live.run(60);
  {
    bpm::Stepper gone(finished, {.dt = kDt}, bpm::BoundarySet{});
    gone.run(60);
  }
  const bpm::Model copy = running;
  EXPECT_FALSE(same_bytes(running.contacts().shear_force, start));
  EXPECT_TRUE(same_bytes(running.contacts().shear_force, finished.contacts().shear_force));
  EXPECT_TRUE(same_bytes(copy.contacts().shear_force, finished.contacts().shear_force));
  EXPECT_TRUE(same_bytes(running.contacts().bonded, finished.contacts().bonded));
  EXPECT_TRUE(same_bytes(running.particles.x, finished.particles.x));
}

// Breaking a ball's bonds through edit_contacts() in the middle of a run:
// the bonds stay broken (the sweep's older copy does not overwrite them),
// and the steps after the edit move the balls otherwise than without it.
TEST(ContactStore, AnEditDuringARunReachesTheNextSteps) {
  bpm::Model edited = moving_bpm(), plain = moving_bpm();
  bpm::Stepper a(edited, {.dt = kDt}, bpm::BoundarySet{});
  bpm::Stepper b(plain, {.dt = kDt}, bpm::BoundarySet{});
  a.run(30);
  b.run(30);
  const std::uint32_t ball = edited.contacts().i[0];
  std::vector<std::size_t> broken;
  {
    auto& c = edited.edit_contacts();
    for (std::size_t k = 0; k < c.size(); ++k)
      if ((c.i[k] == ball || c.j[k] == ball) && c.bonded[k]) {
        c.bonded[k] = 0;
        broken.push_back(k);
      }
  }
  ASSERT_FALSE(broken.empty());
  a.run(30);
  b.run(30);
  for (auto k : broken) EXPECT_EQ(edited.contacts().bonded[k], 0) << "contact " << k;
  EXPECT_FALSE(same_bytes(edited.particles.x, plain.particles.x));
}

// An edit that changes the list's length, read before the next step: the
// sums over the contacts must not use the sweep's layout of the old list.
// With the model's own order they equal those of a copy, which no stepper
// runs on, and the step's order is a permutation of the new list.
TEST(ContactStore, SumsAfterAnEditThatShortensTheListUseTheNewList) {
  bpm::Model m = moving_bpm();
  bpm::Stepper stepper(m, {.dt = kDt}, bpm::BoundarySet{});
  stepper.run(10);
  {
    auto& c = m.edit_contacts();
    const std::size_t half = c.size() / 2;
    bpm::Contacts kept;
    for (std::size_t k = 0; k < half; ++k) kept.push_from(c, k);
    c = std::move(kept);
  }
  const bpm::Model copy = m;
  EXPECT_EQ(bpm::critical_timestep(m), bpm::critical_timestep(copy));
  auto order = bpm::step_contact_order(m);
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> all(m.contacts().size());
  for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
  EXPECT_EQ(order, all);
  stepper.run(10);  // and the run goes on with the shorter list
  EXPECT_EQ(m.contacts().size(), copy.contacts().size());
}
