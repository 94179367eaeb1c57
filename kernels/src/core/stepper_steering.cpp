// FIRE's steering inside the step (bpm/scenarios/fire.hpp, docs/static_solver.md):
// the boundary balls' part of it and the sums FIRE reads. The free balls'
// part is in src/sweep/advance_band.hpp.
#include <algorithm>

#include "bpm/core/stepper.hpp"
#include "sweep.hpp"

namespace bpm {

void Stepper::steer(Steering mix) {
  if (!steered_) {  // the boundary balls' resultants of the last step
    const auto& p = m_.particles;
    steer_last_.resize(3 * b_.balls.size());
    for (std::size_t k = 0; k < b_.balls.size(); ++k) {
      const auto q = b_.balls[k].index;
      steer_last_[3 * k] = p.fx[q];
      steer_last_[3 * k + 1] = p.fy[q];
      steer_last_[3 * k + 2] = p.moment[q];
    }
  }
  steer_ = mix;
  steered_ = true;
}

double Stepper::steer_power() const { return sweep_->steer_sum(0); }
double Stepper::steer_speed_squared() const { return sweep_->steer_sum(1); }
double Stepper::steer_force_squared() const { return sweep_->steer_sum(2); }

// The mix of advance_band.hpp for a boundary ball, with its resultant of
// the step before (kept in steer_last_, as the sweep has overwritten p.fx),
// which is then replaced by this step's.
void Stepper::steer_boundary_ball(std::size_t k, double fx, double fy, double mz) {
  auto& p = m_.particles;
  double* last = steer_last_.data() + 3 * k;
  const auto q = b_.balls[k].index;
  const double r = p.radius[q];
  p.vx[q] = steer_.keep * p.vx[q] + steer_.push * last[0];
  p.vy[q] = steer_.keep * p.vy[q] + steer_.push * last[1];
  p.omega[q] = steer_.keep * p.omega[q] + steer_.push * last[2] / (r * r);
  last[0] = fx; last[1] = fy; last[2] = mz;
}

// The free dofs' part of the steering sums (advance_band.hpp), after the move.
void Stepper::add_steer_sums(const BoundaryBall& b, std::array<double, 3>& sums) const {
  const auto& p = m_.particles;
  const auto q = b.index;
  const auto held = static_cast<std::uint8_t>(b.fixed | b.prescribed);
  const double h = 0.5 * s_.dt, r = p.radius[q];
  const double f[3] = {p.fx[q], p.fy[q], p.moment[q] / r};
  const double v[3] = {p.vx[q], p.vy[q], p.omega[q] * r};
  const double inv[3] = {p.inv_mass[q], p.inv_mass[q], p.inv_inertia[q] * r * r};
  const std::uint8_t dof[3] = {kDofX, kDofY, kDofRot};
  for (int d = 0; d < 3; ++d) {
    if (held & dof[d]) continue;
    sums[0] += f[d] * v[d] - h * f[d] * f[d] * inv[d];
    sums[1] += v[d] * v[d];
    sums[2] += f[d] * f[d];
  }
}

}  // namespace bpm
