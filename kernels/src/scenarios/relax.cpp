#include "bpm/scenarios/relax.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "bpm/core/progress.hpp"

namespace bpm {

namespace {
// Density scaling with a margin: masses for a timestep 1.25 dt, so that a
// ball may gain 50 % more contact stiffness before the next rescaling. A ball
// without contacts would keep its physical mass, and the first contact it
// made would blow it away at dt = 1; it gets the mass of one rock contact.
void scale_for_static(Model& m, double dt, StiffnessSums& scratch) {
  const double margin = 1.25 * dt;
  auto& p = m.particles;
  // scale_densities leaves a ball without contacts alone: mark them first
  std::fill(p.inv_mass.begin(), p.inv_mass.end(), -1.0);
  scale_densities(m, margin, scratch);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] >= 0.0) continue;  // scaled already
    const auto b = law_stiffness(m.laws.at(0), p.radius[i]);
    const double k = b.normal + b.shear;
    p.inv_mass[i] = 1.0 / (k * margin * margin);
    p.inv_inertia[i] = 1.0 / (k * p.radius[i] * p.radius[i] * margin * margin);
  }
}

// The equilibrium measure of the settings (see RelaxSettings::reference_force).
// Forces that are not finite stop the stage: every comparison with a NaN is
// false, so a NaN would otherwise read as a ratio of 0, equilibrium. An
// unbalanced force with no contact force to scale it is no equilibrium either.
double ratio_of(const Stepper& s, const RelaxSettings& r, long step) {
  const double unbalanced = s.mean_unbalanced_force(), contact = s.mean_contact_force();
  if (!std::isfinite(unbalanced) || !std::isfinite(contact))
    throw SimulationError("static relaxation, step " + std::to_string(step) +
                          ": the forces are not finite (mean unbalanced " +
                          std::to_string(unbalanced) + " N, mean contact " +
                          std::to_string(contact) + " N); the run is unstable");
  const double scale = r.reference_force <= 0.0 ? contact : std::min(contact, r.reference_force);
  if (scale > 0.0) return unbalanced / scale;
  return unbalanced > 0.0 ? kInf : 0.0;
}

// Moves every ball by d and gives it the velocity of that move over the next
// step, which the contact laws read as the step's relative motion (their
// shear increments); the steering then stops every ball before the kick.
// A degree of freedom a boundary holds is not moved.
void apply_prediction(Stepper& s, const Displacement& d) {
  auto& p = s.model().particles;
  const double rate = 1.0 / s.dt();
  auto move = [&](std::size_t i, std::uint8_t held) {
    if (!(held & kDofX)) {
      p.x[i] += d.x[i];
      p.vx[i] = d.x[i] * rate;
    }
    if (!(held & kDofY)) {
      p.y[i] += d.y[i];
      p.vy[i] = d.y[i] * rate;
    }
    if (!(held & kDofRot)) {
      p.theta[i] += d.theta[i];
      p.omega[i] = d.theta[i] * rate;
    }
  };
  const BoundarySet& b = s.boundaries();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!b.is_boundary[i]) move(i, 0);
  for (const BoundaryBall& ball : b.balls) move(ball.index, ball.fixed | ball.prescribed);
  s.steer({0.0, 0.0});
}
}  // namespace

StaticSolver static_solver_from_json(const json& j, StaticSolver fallback) {
  if (!j.contains("static_solver")) return fallback;
  const std::string name = require_string(j, "static_solver");
  if (name == "fire") return StaticSolver::kFire;
  if (name == "local_damping") return StaticSolver::kLocalDamping;
  throw ParamError("parameter 'static_solver' = \"" + name + "\" is not one of fire, local_damping");
}

bool load_predictor_from_json(const json& j) { return optional_bool(j, "load_predictor", true); }

StepSettings static_step_settings(double damping) {
  StepSettings s{.dt = 1.0};
  s.local_damping = damping;
  s.refuse_unstable_dt = false;  // density scaling makes dt = 1 stable
  s.check_every = 1000;
  return s;
}

RelaxResult relax(Stepper& s, const RelaxSettings& r, const std::string& label) {
  RelaxResult out;
  const double dt = s.dt();  // the step the masses are scaled for
  const bool fire = r.solver == StaticSolver::kFire;
  s.set_damping(fire ? r.fire.local_damping : r.damping);
  StiffnessSums scratch;  // kept for the rescaling in the loop
  scale_for_static(s.model(), dt, scratch);
  std::optional<Fire> steer;
  if (fire) steer.emplace(s, r.fire);
  if (r.predicted) apply_prediction(s, *r.predicted);
  Progress progress(label, r.max_steps);
  // The contact forces' magnitudes are summed only in the steps whose
  // equilibrium is tested (a square root a contact): the test reads the last
  // step alone, and the sum moves nothing.
  auto tested = [&r](long step) {
    return (step >= r.min_steps && step % r.check_every == 0) || step == r.max_steps;
  };
  while (out.steps < r.max_steps) {
    s.measure_forces(tested(out.steps + 1));
    s.step();
    if (steer) steer->after_step();
    else if (r.predicted && out.steps == 0) s.stop_steering();
    ++out.steps;
    progress.update(out.steps);
    if (out.steps < r.min_steps || out.steps % r.check_every != 0) continue;
    out.ratio = ratio_of(s, r, out.steps);
    if (out.ratio < r.ratio) {
      out.converged = true;
      break;
    }
    scale_for_static(s.model(), dt, scratch);  // new contacts add stiffness
  }
  if (!out.converged) out.ratio = ratio_of(s, r, out.steps);
  s.measure_forces(true);  // as before the loop: later steps of the caller's are summed
  s.set_dt(dt);
  return out;
}

}  // namespace bpm
