// A static relaxation must not read a broken state as equilibrium. Its test
// is "mean unbalanced force / mean contact force below the ratio"; every
// comparison with a NaN is false, so a NaN contact force once read as a ratio
// of 0 (equilibrium) when the stage scaled by a reference force, as the joint
// compression does. Forces that are not finite now stop the stage
// (SimulationError), with either scaling and either solver.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/relax.hpp"
#include "physics_helpers.hpp"

namespace {

using namespace bpm;

RelaxResult relax_with_a_lost_ball(StaticSolver solver, double reference_force) {
  Model m = test::lattice("hexagonal", 0.02, 0.04, 6.65e-4, 6.2e10, 2.48e10, 2977.0);
  auto boundaries = build_boundaries(m, compression_boundaries(m, 1e6));
  Stepper s(m, static_step_settings(), std::move(boundaries));
  // a ball in the middle whose position is lost: its contacts' forces are NaN
  const auto mid = nearest_ball(m.particles, 0.01, 0.02);
  m.particles.x[mid] = std::numeric_limits<double>::quiet_NaN();
  RelaxSettings r;
  r.solver = solver;
  r.reference_force = reference_force;
  r.check_every = 100;  // before the stepper's own health check (every 1000 steps)
  r.max_steps = 600;
  return relax(s, r, "refusal test");
}

TEST(RelaxRefusals, ForcesThatAreNotFiniteStopTheStage) {
  for (auto solver : {StaticSolver::kFire, StaticSolver::kLocalDamping})
    for (double reference : {0.0, 1.0}) {  // N: the plain ratio, and the joint's scaling
      EXPECT_THROW(relax_with_a_lost_ball(solver, reference), SimulationError)
          << "solver " << static_cast<int>(solver) << ", reference force " << reference << " N";
    }
}

}  // namespace
