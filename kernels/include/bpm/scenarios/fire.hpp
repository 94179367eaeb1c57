// FIRE, the fast inertial relaxation engine (Bitzek et al. 2006, PRL 97:170201),
// in the form of FIRE 2.0 (Guenole et al. 2020, Comput. Mater. Sci. 175:109584),
// as the static solver of relax.hpp. Formulas and choices: docs/static_solver.md.
//
// After every step of the undamped integrator it looks at the power
// P = sum F.v + M.omega over the free degrees of freedom:
//   P > 0: mix the velocity towards the force, v <- (1 - a) v + a |v| F/|F|,
//          and after n_delay such steps grow dt (x f_inc, up to dt_max) and
//          shrink a (x f_alpha);
//   P <= 0: the system has passed a minimum along its path: stop every ball
//          (v = 0), shrink dt (x f_dec) and reset a. FIRE 2.0's half step
//          back is left out: the shear forces are built from increments,
//          and moving the balls back would not undo them.
// Rotations enter with the ball radius as lever, omega r and M / r, so that
// |v| and |F| add quantities of one unit.
#pragma once
#include "bpm/core/stepper.hpp"

namespace bpm {

struct FireSettings {
  // all timesteps in units of the density-scaled step (relax.hpp), which is 1
  double dt_start = 0.5, dt_max = 1.0, dt_min = 0.02;
  int n_delay = 5;            // P > 0 steps before dt may grow
  double f_inc = 1.1, f_dec = 0.5;
  double alpha_start = 0.25, f_alpha = 0.99;
  // PFC local damping applied by the integrator under FIRE: FIRE alone
  // stalls on the density-scaled BPM (docs/static_solver.md)
  double local_damping = 0.3;
};

// Steers a stepper for as long as it lives (Stepper::steer; the sums and the
// mix are computed inside the step, src/sweep/advance_band.hpp).
class Fire {
 public:
  Fire(Stepper& s, const FireSettings& f);
  ~Fire();
  Fire(const Fire&) = delete;
  Fire& operator=(const Fire&) = delete;
  // Call after every s.step(): the next step's mix and dt.
  void after_step();

 private:
  Stepper& s_;
  FireSettings f_;
  double alpha_;
  int positive_steps_ = 0;
};

}  // namespace bpm
