// The sides released for shear (shear_sides.hpp) and the static shear probe
// (joint_probe.cpp), on the hexagonal lattice, whose response to simple shear
// is known exactly (docs/joint_shear.md#the-sides).
//
// Equilibrium: a relaxed state under compression_boundaries, with its sides
// held in x, keeps every side ball's x force at zero when the sides are held
// in y instead and loaded with their reactions: the loads are the same force
// sums with the sign turned, so the check is to round-off.
//
// Simple shear: under u = gamma y with every disk turned by the rigid
// rotation -gamma/2, each contact across a row gap (at +-60 deg) carries the
// horizontal force (kn + ks) / 4 * du, du the rows' relative x offset
// (docs/hexagonal_elasticity.md: the affine state, and its moments, vanish at
// every disk, the strip's ends included: an end disk with three contacts
// (0, +-60 deg) has no x force and no moment, and one with five has only a
// y force, which its side's y hold takes). A top load T along x is then
// carried by every row gap, whose m contacts share it: du = 4 T / (m (kn + ks)).
// What breaks it: the held bottom row does not turn, and the top row and the
// five-contact end disks carry a moment; each is a local disturbance, which
// the gauge, 15 rows from the bottom and the top, sees decayed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/shear_sides.hpp"
#include "bpm/core/stepper.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10, kRhoBall = 2977.0;
constexpr double kRow = 1.7320508075688772 * kR;  // m between row centres
constexpr int kRows = 46;

bpm::Model block(int width_balls) {
  return bpm::test::lattice("hexagonal", width_balls * 2 * kR, 2 * kR + (kRows - 0.75) * kRow, kR,
                            kKn, kKs, kRhoBall);
}

double row_y(const bpm::Model& m, int row) { return bounding_box(m.particles).ymin + kR + row * kRow; }

bpm::JointCompressParams probe_params() {
  bpm::JointCompressParams p;
  p.relax.ratio = 1e-8;
  p.relax.max_steps = 2000000;
  p.gauge_half_length = 8 * kRow;  // rows 15 and 31 about row 23
  p.gauge_band = 0.2 * kR;         // one row each
  p.probe_stress = 2e5;
  p.probe_ratio = 1e-8;
  return p;
}

// Contacts between the rows at y_lo and y_lo + kRow.
long contacts_across(const bpm::Model& m, double y_lo) {
  long n = 0;
  const auto& p = m.particles;
  for (std::size_t k = 0; k < m.contacts().size(); ++k) {
    const double a = p.y[m.contacts().i[k]], b = p.y[m.contacts().j[k]];
    if (std::abs(std::min(a, b) - y_lo) < 0.1 * kR && std::abs(std::max(a, b) - y_lo - kRow) < 0.1 * kR)
      ++n;
  }
  return n;
}

// Largest |fx| over the side balls after one force evaluation under `set`.
double side_force_after_one_step(const bpm::Model& m, bpm::BoundarySet set) {
  bpm::Model copy = m;
  bpm::StepSettings s{.dt = 1e-30};
  s.refuse_unstable_dt = false;
  bpm::Stepper st(copy, s, std::move(set));
  st.step();
  const auto bottom = copy.members("bottom");  // its corners are held in x
  double worst = 0.0;
  for (const char* side : {"left", "right"})
    for (auto i : copy.members(side))
      if (std::find(bottom.begin(), bottom.end(), i) == bottom.end())
        worst = std::max(worst, std::abs(copy.particles.fx[i]));
  return worst;
}

}  // namespace

TEST(ShearSides, ReleasedSidesKeepTheirEquilibrium) {
  auto m = block(20);
  bpm::JointCompressParams cp = probe_params();
  cp.stresses = {1e6};
  bpm::compress_normal(m, cp);  // the sides now push on their walls (Poisson)
  const auto held = bpm::compression_boundaries(m, 1e6);
  const auto reaction = bpm::held_reactions_x(m, held);
  const double largest = *std::max_element(reaction.begin(), reaction.end(),
                                           [](double a, double b) { return std::abs(a) < std::abs(b); });
  ASSERT_GT(std::abs(largest), 1.0);  // N: the check below is not of zeros
  bpm::Model work = m;
  auto released = bpm::build_boundaries(work, bpm::sides_held_in_y(held));
  const double unloaded = side_force_after_one_step(work, released);
  bpm::load_free_balls_x(released, reaction);
  const double loaded = side_force_after_one_step(work, released);
  EXPECT_GT(unloaded, 0.5 * std::abs(largest));
  EXPECT_LT(loaded, 1e-12 * std::abs(largest));  // the same sums, negated: round-off
}

namespace {

// The probe's offset of the upper gauge row over the lower one, per +dtau,
// over the affine value, in a strip `width_balls` wide.
double probe_over_affine(int width_balls) {
  auto m = block(width_balls);
  const auto cp = probe_params();
  const double mid = row_y(m, 23);
  bpm::add_gauge_bands(m, mid, cp);
  EXPECT_EQ(m.members("gauge_upper").size() + m.members("gauge_lower").size(),
            static_cast<std::size_t>(2 * (width_balls - 1)));  // one odd (shorter) row each
  bpm::JointCompressParams load = cp;
  load.stresses = {1e6};
  bpm::compress_normal(m, load);  // a compressed state, as the joint's are
  const auto probe = bpm::probe_increment(m, 1e6, cp);
  // the top load T of a shear stress dtau (bf_depth's share over the strip)
  bpm::Model loads = m;
  const auto set = bpm::shear_probe_boundaries(loads, 1e6, cp.probe_stress);
  const auto without = bpm::shear_probe_boundaries(loads, 1e6, 0.0);
  double T = 0.0;  // N, what the shear stress adds to the balls' x loads
  for (std::size_t k = 0; k < set.balls.size(); ++k) T += set.balls[k].load_x - without.balls[k].load_x;
  // Eq. 5 on equal disks: the top's loads sum to the stress times the strip's width
  EXPECT_NEAR(T / (cp.probe_stress * bpm::bounding_box(m.particles).width() * bpm::kThickness), 1.0,
              1e-12);
  double expected = 0.0;  // offset of the upper gauge row over the lower one per +dtau
  for (int row = 15; row < 31; ++row)
    expected += 4 * T / (contacts_across(m, row_y(m, row)) * (kKn + kKs));
  // the half-ratio relaxation moves it by far less than the tolerances below
  EXPECT_NEAR((probe.shear_plus_half - probe.shear_minus_half) / (probe.shear_plus - probe.shear_minus),
              1.0, 1e-5);
  return 0.5 * (probe.shear_plus - probe.shear_minus) / expected;
}

}  // namespace

// The strip's edges make it more compliant than the affine field by a first-
// order term a / n (n disks across; measured 1.17, 0.57 and 0.28 % at 20, 40
// and 80, a = 0.22): halving it from 20 to 40 is that order, and Richardson's
// 2 r(40) - r(20) removes it, leaving the second-order b / (20 * 40), 3e-4
// from the same three widths (b = 0.26). Allowed: 1e-3.
TEST(ShearSides, ShearProbeOfTheLatticeGivesItsRowGapStiffness) {
  const double r20 = probe_over_affine(20), r40 = probe_over_affine(40);
  EXPECT_GT(r40 - 1.0, 0.0);
  EXPECT_NEAR((r20 - 1.0) / (r40 - 1.0), 2.0, 0.2);
  EXPECT_NEAR(2.0 * r40 - r20, 1.0, 1e-3);
}
