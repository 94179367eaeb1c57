// x-periodic lattices (docs/periodic_boundaries.md): the contacts across
// the seam, the refusal of widths that do not repeat, wrapping under a
// rigid translation, the state file, and independence of the thread count.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "band_layout.hpp"
#include "bpm/core/io.hpp"
#include "bpm/build/lattice.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10, kRho = 2977.0;

LatticeParams periodic_params(const char* kind, int disks_across, double height) {
  return {kind, 2.0 * kR * disks_across, height, kR, kRho,
          {kKn, kKs, 0.5, test::kUnbreakable, test::kUnbreakable}, 0.5 * kR, true};
}

int rows_of(const Model& m) {
  int rows = 0;  // distinct row heights
  std::vector<double> ys(m.particles.y);
  std::sort(ys.begin(), ys.end());
  for (std::size_t k = 0; k < ys.size(); ++k) rows += k == 0 || ys[k] - ys[k - 1] > 0.1 * kR;
  return rows;
}

// Every disk of an interior row has all its neighbours, the seam included:
// 6 in the hexagonal lattice, 4 in the rectangular one; the first and last
// rows lack the row beyond. Each contact is one diameter long (to round-off
// of the lattice coordinates, ~1e-16 m), through its image.
void check_lattice(const char* kind, int across, int per_disk, int per_row) {
  const Model m = build_lattice(periodic_params(kind, across, 20 * kR));
  ASSERT_TRUE(m.periodic_x.on());
  const int rows = rows_of(m);
  ASSERT_EQ(static_cast<int>(m.particles.size()), rows * across);
  std::vector<int> count(m.particles.size(), 0);
  int across_seam = 0;
  for (std::size_t k = 0; k < m.contacts().size(); ++k) {
    ++count[m.contacts().i[k]];
    ++count[m.contacts().j[k]];
    across_seam += m.contacts().image[k] != 0;
    const Branch b = contact_branch(m, k);
    EXPECT_NEAR(std::hypot(b.dx, b.dy), 2.0 * kR, 1e-12 * kR) << "contact " << k;
  }
  const double y_lo = *std::min_element(m.particles.y.begin(), m.particles.y.end());
  const double y_hi = *std::max_element(m.particles.y.begin(), m.particles.y.end());
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    const double y = m.particles.y[i];
    const bool edge_row = y - y_lo < 0.1 * kR || y_hi - y < 0.1 * kR;
    EXPECT_EQ(count[i], edge_row ? per_disk - per_row : per_disk) << "ball " << i;
  }
  // hexagonal: one contact along each row and one diagonal per row pair
  // cross the seam; rectangular: one per row
  const int expected = std::string(kind) == "hexagonal" ? 2 * rows - 1 : rows;
  EXPECT_EQ(across_seam, expected);
  EXPECT_TRUE(m.members("left").empty());
  EXPECT_TRUE(m.members("right").empty());
  EXPECT_FALSE(m.members("top").empty());
}

TEST(PeriodicLattice, EveryDiskHasItsNeighboursAcrossTheSeam) {
  check_lattice("hexagonal", 8, 6, 2);
  check_lattice("rectangular", 8, 4, 1);
}

TEST(PeriodicLattice, RefusesAWidthThatIsNotWholeDiameters) {
  json j = {{"kind", "hexagonal"}, {"width_m", 0.0901}, {"height_m", 0.02},
            {"radius_m", kR}, {"rho_ball_kg_m3", kRho}, {"kn_N_per_m", kKn},
            {"ks_N_per_m", kKs}, {"friction", 0.5}, {"bond_normal_strength_N", 1e30},
            {"bond_shear_strength_N", 1e30}, {"strip_depth_m", 0.5 * kR}, {"periodic_x", true}};
  try {
    LatticeParams::from_json(j);
    FAIL() << "a width of 67.74 diameters was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'width_m' = 0.0901"), std::string::npos) << what;
    EXPECT_NE(what.find("periodic_x"), std::string::npos) << what;
    EXPECT_NE(what.find("0.08911"), std::string::npos) << what;  // 67 diameters
    EXPECT_NE(what.find("0.09044"), std::string::npos) << what;  // 68
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  j["width_m"] = 3 * 2.0 * kR;  // whole, but too narrow for the search
  EXPECT_THROW(LatticeParams::from_json(j), InputError);
  j["width_m"] = 67 * 2.0 * kR;
  EXPECT_TRUE(LatticeParams::from_json(j).periodic_x);
  j["periodic_x"] = "yes";
  EXPECT_THROW(LatticeParams::from_json(j), InputError);
  j.erase("periodic_x");
  j["width_m"] = 0.0901;  // any width without it
  EXPECT_FALSE(LatticeParams::from_json(j).periodic_x);
}

// A rigid translation along x through more than one period: every disk
// crosses the seam and is wrapped back, its contacts change image, and the
// lattice must stay exactly as it was, stress free. A wrong image makes a
// bonded contact a period long (a force of kn W ~ 1e9 N); a lost contact
// changes the count. What is left is round-off: centres are O(W) = 1e-2 m
// and move by v dt each step, each addition rounding by ~1e-18 m, a random
// walk of ~1e-16 m over 2e4 steps; kn times 1e-14 m bounds the forces that
// leaves with a wide margin (6e-4 N).
TEST(PeriodicLattice, RigidTranslationAcrossTheSeamStaysStressFree) {
  const test::SingleThread one_thread;
  Model m = build_lattice(periodic_params("hexagonal", 8, 12 * kR));
  const auto x_start = m.particles.x;
  const std::size_t contacts = m.contacts().size();
  const double dt = 0.2 * critical_timestep(m);
  const double v = 2e-3 * kR / dt;  // m/s: 2e-3 r per step, a refresh every 20 steps
  for (auto& vx : m.particles.vx) vx = v;
  Stepper s(m, StepSettings{.dt = dt}, BoundarySet{});
  const double period = m.periodic_x.width;
  const long steps = static_cast<long>(std::ceil(1.25 * period / (v * dt)));
  double worst_force = 0.0;
  for (long n = 0; n < steps; ++n) {
    s.step();
    for (std::size_t i = 0; i < m.particles.size(); ++i)
      worst_force = std::max(worst_force, std::hypot(m.particles.fx[i], m.particles.fy[i]));
  }
  std::printf("rigid translation by %.3f periods in %ld steps: largest ball force %.3g N\n",
              steps * v * dt / period, steps, worst_force);
  EXPECT_LT(worst_force, kKn * 1e-14);
  EXPECT_EQ(m.contacts().size(), contacts);
  // each centre where the translation puts it, modulo W (a refresh wraps it)
  const double shift = v * dt * static_cast<double>(steps);
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    double expected = m.periodic_x.wrap(x_start[i] + shift);
    double d = m.particles.x[i] - expected;
    d -= period * std::round(d / period);
    EXPECT_NEAR(d, 0.0, 1e-12) << "ball " << i;
    EXPECT_NEAR(m.particles.vx[i], v, 1e-9 * v);
  }
}

TEST(PeriodicLattice, StateFileKeepsThePeriodAndTheImages) {
  const Model m = build_lattice(periodic_params("hexagonal", 6, 10 * kR));
  const auto path = std::filesystem::temp_directory_path() / "bpm_periodic_state.bin";
  save_state(path.string(), m);
  const Model back = load_state(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.periodic_x.x0, m.periodic_x.x0);
  EXPECT_EQ(back.periodic_x.width, m.periodic_x.width);
  EXPECT_EQ(back.contacts().image, m.contacts().image);
  // a lattice with sides stores neither
  LatticeParams sides = periodic_params("hexagonal", 6, 10 * kR);
  sides.periodic_x = false;
  const Model held = build_lattice(sides);
  save_state(path.string(), held);
  const Model held_back = load_state(path.string());
  std::filesystem::remove(path);
  EXPECT_FALSE(held_back.periodic_x.on());
  EXPECT_EQ(held_back.contacts().image, std::vector<std::int8_t>(held.contacts().size(), 0));
}

// An S wave test on a periodic lattice of two chunks gives the same traces
// with one and two threads: the seam contacts are added in a fixed order.
TEST(PeriodicLattice, WaveTracesDoNotDependOnTheThreadCount) {
  const LatticeParams lp = periodic_params("hexagonal", 30, 0.5);
  WaveTestParams w{5e4, 8.8e-3, 1.5, 5e-8, 4e-5, {0.006, 0.02}, 3, 5800.0, 3700.0, 1};
  w.polarization = Polarization::S;
  auto run = [&](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    Model m = build_lattice(lp);
    const Traces t = run_wave_test(m, w, false);
    omp_set_num_threads(saved);
    return t;
  };
  {
    Model m = build_lattice(lp);
    auto c = m.contacts();
    const auto layout = detail::make_band_layout(
        c, static_cast<std::uint32_t>(m.particles.size()), detail::lane_laws(m.laws));
    ASSERT_GE(layout.chunk_begin.size(), 3u) << "one chunk: the comparison would be vacuous";
  }
  const Traces one = run(1), two = run(2);
  ASSERT_EQ(one.data.size(), two.data.size());
  for (std::size_t ch = 0; ch < one.data.size(); ++ch) EXPECT_EQ(one.data[ch], two.data[ch]);
  EXPECT_GT(test::max_abs(one.channel("s1p0_vx")), 0.1 * w.amplitude);  // the wave got there
}

}  // namespace
