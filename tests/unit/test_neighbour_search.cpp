// The neighbour searches against a search of every pair: the cell search of
// find_pairs and PairSearch, plain and x-periodic, and the genesis floaters'
// box search (BoxCells) while balls move. Exact equality: the step loops sum
// each ball's forces in the pairs' order, so a search that found the same
// pairs in another order would change the results' last bits.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "bpm/core/neighbours.hpp"
#include "bpm/core/stepper.hpp"  // SimulationError
#include "box_cells.hpp"  // internal: the floater reduction's box search

namespace {

// Disks of radii in [r, 1.7 r] at uniform random centres in W x H, in random
// index order (as the genesis places them): overlapping, touching and apart.
bpm::Particles random_disks(std::size_t n, double width, double height, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, width), uy(0.0, height), ur(5e-4, 8.5e-4);
  bpm::Particles p;
  for (std::size_t k = 0; k < n; ++k) p.add(ux(rng), uy(rng), ur(rng), 2650.0);
  return p;
}

// Every pair i < j with gap below skin, in (i, j) order; across a period with
// the image that brings j nearest to i.
std::vector<bpm::PairImage> every_pair(const bpm::Particles& p, double skin,
                                       const bpm::PeriodicX& per) {
  std::vector<bpm::PairImage> out;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[j] - p.x[i];
      const std::int8_t image = per.nearest_image(dx);
      if (image) dx += image * per.width;
      const double dy = p.y[j] - p.y[i], cut = p.radius[i] + p.radius[j] + skin;
      if (dx * dx + dy * dy < cut * cut) out.push_back({i, j, image});
    }
  return out;
}

void expect_same_pairs(const std::vector<bpm::PairImage>& got,
                       const std::vector<bpm::PairImage>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].i, want[k].i) << "pair " << k;
    EXPECT_EQ(got[k].j, want[k].j) << "pair " << k;
    EXPECT_EQ(got[k].image, want[k].image) << "pair " << k;
  }
}

TEST(NeighbourSearch, CellSearchFindsEveryPairInPairOrder) {
  const auto p = random_disks(3000, 0.06, 0.04, 3);
  for (double skin : {0.0, 1e-4, 5e-4}) {
    const auto want = every_pair(p, skin, bpm::PeriodicX{});
    ASSERT_GT(want.size(), p.size());  // a dense assembly, not a few pairs
    expect_same_pairs(bpm::find_pairs(p, skin, bpm::PeriodicX{}), want);
  }
}

TEST(NeighbourSearch, CellSearchAcrossAPeriod) {
  auto p = random_disks(2000, 0.03, 0.04, 5);
  const bpm::PeriodicX per{0.0, 0.03};
  const auto want = every_pair(p, 2e-4, per);
  std::size_t across = 0;
  for (const auto& q : want) across += q.image != 0;
  ASSERT_GT(across, 10u);  // pairs that touch only through the period
  expect_same_pairs(bpm::find_pairs(p, 2e-4, per), want);
}

// One PairSearch used on assemblies of other sizes keeps no stale work.
TEST(NeighbourSearch, ReusedSearchEqualsAFreshOne) {
  bpm::PairSearch search;
  std::vector<bpm::PairImage> pairs;
  for (auto [n, seed] : {std::pair{2500, 7u}, {400, 8u}, {1800, 9u}}) {
    const auto p = random_disks(static_cast<std::size_t>(n), 0.05, 0.03, seed);
    search.find(p, 3e-4, bpm::PeriodicX{}, pairs);
    expect_same_pairs(pairs, every_pair(p, 3e-4, bpm::PeriodicX{}));
  }
}

// A ball thrown far out (an unstable run) would need a grid of more cells
// than memory holds: the search stops and says so, where it crawled before
// (every ball in one cell once the cell count overflowed an int).
TEST(NeighbourSearch, ABallFarOutStopsTheSearch) {
  auto p = random_disks(500, 0.02, 0.02, 13);
  p.x[17] = 4e6;  // m
  try {
    bpm::find_pairs(p, 1e-4, bpm::PeriodicX{});
    FAIL() << "no error";
  } catch (const bpm::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("a ball has left the model"), std::string::npos) << e.what();
  }
  p.x[17] = 0.5;  // far, but a grid that size is fine
  expect_same_pairs(bpm::find_pairs(p, 1e-4, bpm::PeriodicX{}), every_pair(p, 1e-4, bpm::PeriodicX{}));
}

// The box search gives what a scan of every ball gives, also after balls
// have moved across cells and out of the vessel.
TEST(NeighbourSearch, BoxCellsEqualsAScanAfterMoves) {
  const double width = 0.02, height = 0.03, half = 4.0 * 8.5e-4;
  bpm::detail::Vessel v(width, height, 1e9);
  const auto p = random_disks(1500, width, height, 11);
  v.x = p.x;
  v.y = p.y;
  v.r = p.radius;
  bpm::detail::BoxCells cells(v, half);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> jump(-2.5 * half, 2.5 * half);
  std::vector<std::uint32_t> got;
  for (std::uint32_t i = 0; i < v.size(); i += 3) {
    std::vector<std::uint32_t> want;
    for (std::uint32_t j = 0; j < v.size(); ++j)
      if (j != i && std::abs(v.x[j] - v.x[i]) < half && std::abs(v.y[j] - v.y[i]) < half)
        want.push_back(j);
    cells.near(v, i, got);
    ASSERT_EQ(got, want) << "ball " << i;
    v.x[i] += jump(rng);  // some land outside the vessel
    v.y[i] += jump(rng);
    cells.moved(v, i);
  }
}

}  // namespace
