// The step of the explicit integrator (the algorithm is in bpm/core/stepper.hpp
// and docs/step_loop.md) and the boundary balls' part of it. The contact
// forces and the free balls' advance are the sweep's (src/sweep/sweep.cpp).
#include "bpm/core/stepper.hpp"

#include <algorithm>
#include <cmath>

#include "bpm/core/local_damping.hpp"
#include "sweep.hpp"

namespace bpm {

void Stepper::step() {
  update_neighbours();
  if (sweep_->needs_layout()) lay_out_contacts();  // the model's list was edited since
  compute_forces_and_advance();
  time_ += s_.dt;
  ++steps_;
  if (steps_ % s_.check_every == 0) check_health();
}

void Stepper::compute_forces_and_advance() {
  detail::SweepStep sweep_step;
  sweep_step.dt = s_.dt;
  sweep_step.alpha = s_.local_damping;
  sweep_step.measure = measure_;
  sweep_step.steered = steered_;
  sweep_step.steer = steer_;
  sweep_step.is_boundary = b_.is_boundary.data();
  sweep_->forces_and_advance(m_, sweep_step, {&Stepper::advance_boundary_balls_of, this});
}

std::array<double, 3> Stepper::advance_boundary_balls_of(void* self, std::size_t begin,
                                                         std::size_t end) {
  return static_cast<Stepper*>(self)->advance_boundary_balls(begin, end);
}

// Dashpot force -c v with v centred in time, (v_old + v_new)/2, solved for
// v_new: stable for any c and without the one-step lag of an explicit dashpot.
static double advance_damped(double v, double force, double inv_m, double c, double dt) {
  const double a = 0.5 * c * inv_m * dt;
  return ((1.0 - a) * v + force * inv_m * dt) / (1.0 + a);
}

// Boundary balls [begin, end) of b_.balls: loads, dashpots, prescribed and
// fixed velocities, then central differences. Each reads only its own ball,
// whose forces are complete once its band is computed, so the sweep calls
// it band by band while the band is in cache.
std::array<double, 3> Stepper::advance_boundary_balls(std::size_t begin, std::size_t end) {
  auto& p = m_.particles;
  const double dt = s_.dt, alpha = s_.local_damping;
  const double t_force = time_, t_velocity = time_ + 0.5 * dt;
  std::array<double, 3> sums{0.0, 0.0, 0.0};  // steering: power, v2, f2
  for (std::size_t k = begin; k < end; ++k) {
    const BoundaryBall& b = b_.balls[k];
    const auto q = b.index;
    double fx = p.fx[q] + b.load_x;
    double fy = p.fy[q] + b.load_y;
    double mz = p.moment[q];
    if (b.dynamic_y >= 0) fy += b.dynamic_scale * b_.dynamic_stresses[b.dynamic_y](t_force);
    p.fx[q] = fx;
    p.fy[q] = fy;
    if (steered_) steer_boundary_ball(k, fx, fy, mz);  // mixes p.vx[q], p.vy[q], p.omega[q]
    if (alpha > 0.0) {
      fx = locally_damped(fx, p.vx[q], alpha);
      fy = locally_damped(fy, p.vy[q], alpha);
      mz = locally_damped(mz, p.omega[q], alpha);
    }
    double vx = advance_damped(p.vx[q], fx, p.inv_mass[q], b.damp_x, dt);
    double vy = advance_damped(p.vy[q], fy, p.inv_mass[q], b.damp_y, dt);
    double w = p.omega[q] + mz * p.inv_inertia[q] * dt;
    if (b.prescribed & kDofX) vx = b_.histories[b.history_x](t_velocity);
    if (b.prescribed & kDofY) vy = b_.histories[b.history_y](t_velocity);
    if (b.fixed & kDofX) vx = 0.0;
    if (b.fixed & kDofY) vy = 0.0;
    if (b.fixed & kDofRot) w = 0.0;
    p.vx[q] = vx;
    p.vy[q] = vy;
    p.omega[q] = w;
    p.x[q] += vx * dt;
    p.y[q] += vy * dt;
    p.theta[q] += w * dt;
    if (steered_) add_steer_sums(b, sums);
  }
  return sums;
}

}  // namespace bpm
