#include <gtest/gtest.h>
#include "bpm/lattice.hpp"
TEST(Smoke, BuildsLattice) {
  const bpm::LatticeParams lp{"hexagonal", 0.09, 0.6, 0.665e-3, 6.2e10, 2.48e10, 2977.0, 0.5, 1e30, 1e30, 1e-3};
  auto m = bpm::build_lattice(lp);
  EXPECT_GT(m.particles.size(), 30000u);
}
