// PFC local damping, the one routine every integrator of the code applies:
// the free balls' vector loop (src/sweep/advance_band.hpp), the boundary
// balls (src/core/stepper.cpp) and the genesis vessel
// (src/build/genesis_vessel.cpp). Formula and why: docs/static_solver.md#local-damping-pfc.
#pragma once
#include <cmath>

namespace bpm {

// The resultant f (N, or N m for a moment) of a degree of freedom moving at
// v (m/s or rad/s), damped by alpha in [0, 1):
//   f - alpha |f| sign(v)
// It opposes the motion and scales with the force, not with the velocity.
// sign(0) is +1 (copysign), so a ball at rest is damped as if moving forward.
[[gnu::always_inline]] inline double locally_damped(double f, double v, double alpha) {
  return f - alpha * std::abs(f) * std::copysign(1.0, v);
}

}  // namespace bpm
