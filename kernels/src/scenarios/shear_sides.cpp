#include "bpm/scenarios/shear_sides.hpp"

#include "bpm/core/stepper.hpp"

namespace bpm {

std::vector<double> held_reactions_x(const Model& m, const std::vector<BoundaryCondition>& held) {
  const ForcesNow now = forces_now(m, held);
  // a boundary ball's fx is its contact forces plus its loads: the hold
  // cancels it, and a load of minus it does the same
  std::vector<double> reaction(m.particles.size(), 0.0);
  for (const auto& b : now.boundaries.balls)
    if (b.fixed & kDofX) reaction[b.index] = -now.model.particles.fx[b.index];
  return reaction;
}

void load_free_balls_x(BoundarySet& set, const std::vector<double>& reaction_x) {
  for (auto& b : set.balls)
    if (!(b.fixed & kDofX) && !(b.prescribed & kDofX)) b.load_x += reaction_x[b.index];
}

std::vector<BoundaryCondition> sides_held_in_y(std::vector<BoundaryCondition> held) {
  for (auto& c : held)
    if (c.group == "left" || c.group == "right")
      c.fixed = static_cast<std::uint8_t>((c.fixed & ~kDofX) | kDofY);
  return held;
}

}  // namespace bpm
