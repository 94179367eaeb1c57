// Critical timestep of central differences (docs/paper.md; PFC2D):
//   dt_crit = min_i min( sqrt(m_i / sum_c (kn+ks)), sqrt(I_i / sum_c ks r_i^2) )
// In a lattice every ball has the same mass, so the smallest value is that of
// an interior ball, the one with most contacts: 6 in a hexagonal lattice, 4
// in a rectangular one. Here the expected value is computed by hand from the
// mass of one ball and its coordination, and compared with
// critical_timestep(model). The arithmetic is exact up to round-off, hence
// the 1e-12 relative tolerances.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "bpm/core/boundary.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

// critical_timestep and the hand formula do a sqrt of a ratio of a few sums:
// round-off of ~1e-16 each; 1e-12 fails any factor of a stiffness or a mass.
constexpr double kRoundOff = 1e-12;

struct LatticeCase {
  const char* kind;
  int coordination;  // contacts of an interior ball
  double kn, ks, rho, r;
};

std::string case_name(const LatticeCase& c) {
  std::ostringstream s;
  s << c.kind << "_kn" << c.kn << "_ks" << c.ks;
  std::string n = s.str();
  for (auto& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}
// gtest prints the parameter into the test's name: a readable one.
void PrintTo(const LatticeCase& c, std::ostream* os) { *os << case_name(c); }

// A lattice of about 12 x 12 balls and the index of a ball in its middle.
Model small_lattice(const LatticeCase& c) {
  return test::lattice(c.kind, 24.0 * c.r, 24.0 * c.r, c.r, c.kn, c.ks, c.rho);
}

int contacts_of(const Model& m, std::uint32_t b) {
  int n = 0;
  for (std::size_t k = 0; k < m.contacts().size(); ++k) n += (m.contacts().i[k] == b) | (m.contacts().j[k] == b);
  return n;
}

std::uint32_t middle_ball(const Model& m) {
  const Box box = bounding_box(m.particles);
  return bpm::nearest_ball(m.particles, 0.5 * (box.xmin + box.xmax), 0.5 * (box.ymin + box.ymax));
}

// By hand: one interior ball, m = rho pi r^2 t, I = m r^2/2, n contacts.
double hand_critical_timestep(const LatticeCase& c) {
  const double mass = c.rho * kPi * c.r * c.r * kThickness;
  const double inertia = 0.5 * mass * c.r * c.r;
  const double translation = std::sqrt(mass / (c.coordination * (c.kn + c.ks)));
  const double rotation =
      c.ks > 0.0 ? std::sqrt(inertia / (c.coordination * c.ks * c.r * c.r)) : kInf;
  return std::min(translation, rotation);
}

class CriticalTimestep : public ::testing::TestWithParam<LatticeCase> {};

TEST_P(CriticalTimestep, MatchesInteriorBallByHand) {
  const auto& c = GetParam();
  const Model m = small_lattice(c);
  ASSERT_EQ(contacts_of(m, middle_ball(m)), c.coordination);
  const double expected = hand_critical_timestep(c);
  const double got = critical_timestep(m);
  std::printf("[%s kn=%g ks=%g] critical_timestep %.12g s, by hand %.12g s\n", c.kind, c.kn,
              c.ks, got, expected);
  EXPECT_NEAR(got / expected, 1.0, kRoundOff);
}

INSTANTIATE_TEST_SUITE_P(
    Lattices, CriticalTimestep,
    ::testing::Values(
        // the paper's packings (Table 1): translation governs
        LatticeCase{"rectangular", 4, 6.2e10, 0.0, 3438.0, 0.665e-3},
        LatticeCase{"hexagonal", 6, 6.2e10, 6.2e10, 2977.0, 0.665e-3},
        LatticeCase{"hexagonal", 6, 6.2e10, 2.48e10, 2977.0, 0.665e-3},
        // ks = 3 kn: sqrt(I/(6 ks r^2)) = sqrt(m/(12 ks)) is below
        // sqrt(m/(6 (kn+ks))), so the rotational limit governs
        LatticeCase{"hexagonal", 6, 1e10, 3e10, 2500.0, 1.0e-3},
        LatticeCase{"rectangular", 4, 3e10, 1.2e10, 2500.0, 1.0e-3}),
    [](const ::testing::TestParamInfo<LatticeCase>& info) { return case_name(info.param); });

// The paper's dt = 5e-8 s sits just under the critical step of its
// hexagonal packing (docs/paper.md).
TEST(CriticalTimestepPaper, PaperTimestepIsJustBelowCritical) {
  const LatticeCase c{"hexagonal", 6, 6.2e10, 2.48e10, 2977.0, 0.665e-3};
  const double dt_crit = critical_timestep(small_lattice(c));
  EXPECT_LT(5e-8, dt_crit);
  EXPECT_GT(5e-8, 0.5 * dt_crit);
}

// Parses the number that follows `key` in `text`; NaN if absent.
double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return NAN;
  std::istringstream in(text.substr(at + key.size()));
  double v = NAN;
  in >> v;
  return v;
}

TEST(CriticalTimestepStepper, RefusesTimestepAboveCriticalNamingTheRange) {
  const LatticeCase c{"hexagonal", 6, 6.2e10, 2.48e10, 2977.0, 0.665e-3};
  Model m = small_lattice(c);
  const double dt_crit = critical_timestep(m);
  const double dt = 1.001 * dt_crit;
  try {
    Stepper stepper(m, StepSettings{.dt = dt}, BoundarySet{});
    FAIL() << "a Stepper with dt = 1.001 dt_crit was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("timestep"), std::string::npos) << msg;
    EXPECT_NE(msg.find("allowed range"), std::string::npos) << msg;
    // the message gives dt and the range (0, dt_crit], to the 6 digits it prints
    EXPECT_NEAR(number_after(msg, "dt = ") / dt, 1.0, 1e-5) << msg;
    EXPECT_NEAR(number_after(msg, "(0, ") / dt_crit, 1.0, 1e-5) << msg;
  }
  // just below is accepted
  Model ok = small_lattice(c);
  EXPECT_NO_THROW(Stepper(ok, StepSettings{.dt = 0.999 * dt_crit}, BoundarySet{}));
}

// The absorbing strip halves its balls' density (Sect. 2.9), which divides
// their critical step by sqrt(2).
TEST(CriticalTimestepAbsorbing, HalvedDensityLowersItBySqrt2) {
  const LatticeCase c{"hexagonal", 6, 6.2e10, 2.48e10, 2977.0, 0.665e-3};
  const double dt0 = critical_timestep(small_lattice(c));
  const double cp = lattice_cp(c.kind, c.kn, c.ks, c.rho);
  const double cs = lattice_cs(c.kind, c.kn, c.ks, c.rho);

  // (a) an absorbing strip across the middle rows: its balls are interior
  // balls (6 contacts) at half density, so the minimum is dt0/sqrt(2)
  {
    Model m = small_lattice(c);
    const Box box = bounding_box(m.particles);
    const double yc = 0.5 * (box.ymin + box.ymax);
    test::add_group(m, "band", [&](std::uint32_t i) { return std::abs(m.particles.y[i] - yc) < 3.0 * c.r; });
    BoundaryCondition band;
    band.group = "band";
    band.absorbing = Absorbing{1, c.rho, cp, cs};
    auto b = build_boundaries(m, {band});
    const double dt_half = critical_timestep(m);
    std::printf("critical step %.9g s, with a half-density interior strip %.9g s (ratio %.9f)\n",
                dt0, dt_half, dt0 / dt_half);
    EXPECT_NEAR(dt0 / dt_half, std::sqrt(2.0), kRoundOff);
    // a step that was fine before is now refused
    const double dt = 0.9 * dt0;
    EXPECT_GT(dt, dt_half);
    EXPECT_THROW(Stepper(m, StepSettings{.dt = dt}, std::move(b)), InputError);
  }
  // (b) the absorbing top strip of the wave tests: a top ball of the
  // hexagonal lattice has 4 contacts (2 beside, 2 below), so at half mass its
  // step is sqrt((m/2)/(4 (kn+ks))), below the interior sqrt(m/(6 (kn+ks)))
  {
    Model m = small_lattice(c);
    BoundaryCondition top;
    top.group = "top";
    top.absorbing = Absorbing{1, c.rho, cp, cs};
    auto b = build_boundaries(m, {top});
    const double mass = c.rho * kPi * c.r * c.r * kThickness;
    const double expected = std::sqrt(0.5 * mass / (4.0 * (c.kn + c.ks)));
    EXPECT_NEAR(critical_timestep(m) / expected, 1.0, kRoundOff);
    // and without the absorber the same strip does not lower it
    Model plain = small_lattice(c);
    BoundaryCondition held;
    held.group = "top";
    held.fixed = kDofX;
    auto b2 = build_boundaries(plain, {held});
    EXPECT_NEAR(critical_timestep(plain) / dt0, 1.0, kRoundOff);
  }
}

// wave_critical_timestep, against which the packing stage checks the waves'
// dt (docs/timestep.md), is the step of the wave run itself: the model once
// the wave test's boundaries are built. By hand it is a top-row ball's at
// half mass: 4 springs in the hexagonal lattice, 3 in the rectangular one.
TEST(CriticalTimestepWaveRun, PackingCheckIsTheWaveRunsStep) {
  for (const auto& [c, top_springs] : {std::pair{LatticeCase{"hexagonal", 6, 6.2e10, 2.48e10, 2977.0, 0.665e-3}, 4},
                                       std::pair{LatticeCase{"rectangular", 4, 6.2e10, 0.0, 3438.0, 0.665e-3}, 3}}) {
    Model m = small_lattice(c);
    const double predicted = wave_critical_timestep(m);
    const double mass = c.rho * kPi * c.r * c.r * kThickness;
    const double by_hand = std::sqrt(0.5 * mass / (top_springs * (c.kn + c.ks)));
    EXPECT_NEAR(predicted / by_hand, 1.0, kRoundOff) << c.kind;
    WaveTestParams w{};
    w.frequency = 2e4;
    w.amplitude = 1e-3;
    w.shift_periods = 1.5;
    w.absorb_cp = lattice_cp(c.kind, c.kn, c.ks, c.rho);
    w.absorb_cs = lattice_cs(c.kind, c.kn, c.ks, c.rho);
    auto b = build_boundaries(m, wave_test_boundaries(m, w));
    EXPECT_NEAR(predicted / critical_timestep(m), 1.0, kRoundOff) << c.kind;
  }
}

}  // namespace
