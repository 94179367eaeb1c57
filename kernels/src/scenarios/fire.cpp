#include "bpm/scenarios/fire.hpp"

#include <algorithm>
#include <cmath>

namespace bpm {

Fire::Fire(Stepper& s, const FireSettings& f) : s_(s), f_(f), alpha_(f.alpha_start) {
  // the settings' steps are in units of the stepper's step
  f_.dt_start *= s.dt();
  f_.dt_max *= s.dt();
  f_.dt_min *= s.dt();
  s_.set_dt(f_.dt_start);
  s_.steer({1.0, 0.0});  // the first step only measures
}

Fire::~Fire() { s_.stop_steering(); }

// The stepper summed, over the free degrees of freedom of the step just
// taken, the power at the time of the forces and |v|^2, |F|^2
// (advance_band.hpp); this sets the next step's mix and dt.
void Fire::after_step() {
  const double power = s_.steer_power();
  if (power > 0.0) {
    const double v2 = s_.steer_speed_squared(), f2 = s_.steer_force_squared();
    const double push = f2 > 0.0 ? alpha_ * std::sqrt(v2 / f2) : 0.0;
    s_.steer({1.0 - alpha_, push});
    if (++positive_steps_ > f_.n_delay) {
      s_.set_dt(std::min(s_.dt() * f_.f_inc, f_.dt_max));
      alpha_ *= f_.f_alpha;
    }
    return;
  }
  // uphill: every ball stops before the next kick
  s_.steer({0.0, 0.0});
  positive_steps_ = 0;
  s_.set_dt(std::max(s_.dt() * f_.f_dec, f_.dt_min));
  alpha_ = f_.alpha_start;
}

}  // namespace bpm
