// Side strips released for shear (docs/joint_shear.md#the-sides).
//
// A compressed specimen is held at its sides in x: the wall takes whatever
// horizontal reaction the rock pushes with. A plane S wave (motion along x)
// and a static shear probe need the sides free in x. For a plane shear
// field u_y = 0 and sigma_xx is unchanged, so the sides are held in y instead
// and each side ball keeps, as a constant load, the x reaction the wall gave
// it: the state stays in equilibrium, and any shear motion is free.
#pragma once
#include <vector>

#include "bpm/core/boundary.hpp"
#include "bpm/core/model.hpp"

namespace bpm {

// N, per particle: the x force each x-held ball of `held` needs to stay in
// equilibrium at the model's present positions (0 for the others), from one
// force evaluation of a copy (the model is not changed).
std::vector<double> held_reactions_x(const Model& m, const std::vector<BoundaryCondition>& held);

// Adds reaction_x as a constant x load to every ball of `set` that is free
// in x (neither held nor prescribed there).
void load_free_balls_x(BoundarySet& set, const std::vector<double>& reaction_x);

// `held` with its "left" and "right" strips held in y instead of x.
std::vector<BoundaryCondition> sides_held_in_y(std::vector<BoundaryCondition> held);

}  // namespace bpm
