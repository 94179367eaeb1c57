// The Stepper's set-up and its measures: construction (the first contact
// search, the band layout and the timestep check), the layout after a
// contact update and the neighbour refresh, the health check and the static equilibrium measures.
// The step itself is in stepper.cpp.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bpm/core/neighbours.hpp"
#include "bpm/core/stepper.hpp"
#include "sweep.hpp"

namespace bpm {

Stepper::Stepper(Model& model, StepSettings settings, BoundarySet boundaries)
    : m_(model), s_(settings), b_(std::move(boundaries)),
      sweep_(std::make_unique<detail::Sweep>()) {
  auto& p = m_.particles;
  if (b_.is_boundary.size() != p.size()) b_.is_boundary.assign(p.size(), 0);
  // by ball, so that each band finds its boundary balls as one range
  std::sort(b_.balls.begin(), b_.balls.end(),
            [](const BoundaryBall& a, const BoundaryBall& b) { return a.index < b.index; });
  double r_min = kInf;
  for (double r : p.radius) r_min = std::min(r_min, r);
  skin_ = s_.skin > 0.0 ? s_.skin : 0.1 * (p.size() ? r_min : 1.0);
  if (!(s_.dt > 0.0) || !std::isfinite(s_.dt))
    throw ParamError("timestep dt = " + std::to_string(s_.dt) + " s must be positive");
  if (s_.check_every < 1) s_.check_every = 1;
  update_contacts(m_, skin_);
  layout();
  m_.contact_store.attach(sweep_.get());
  const double dt_crit = critical_timestep(m_);  // summed in the sweep's order
  if (s_.refuse_unstable_dt && s_.dt > dt_crit) {
    m_.contact_store.detach(sweep_.get());  // no destructor runs for a throwing constructor
    std::ostringstream msg;
    msg << "timestep dt = " << s_.dt << " s exceeds the critical timestep " << dt_crit
        << " s of this model (allowed range (0, " << dt_crit << "])";
    throw ParamError(msg.str());
  }
}

// The model gets its histories back, and its list is again its own.
Stepper::~Stepper() {
  if (sweep_) m_.contact_store.detach(sweep_.get());
}
Stepper::Stepper(Stepper&&) noexcept = default;

void Stepper::lay_out_contacts() {
  std::vector<std::uint32_t> boundary_index(b_.balls.size());  // ascending (constructor)
  for (std::size_t k = 0; k < b_.balls.size(); ++k) boundary_index[k] = b_.balls[k].index;
  sweep_->layout(m_.contacts(), m_.laws, static_cast<std::uint32_t>(m_.particles.size()),
                 boundary_index);
}

void Stepper::layout() {
  lay_out_contacts();
  held_.clear();
  x_ref_ = m_.particles.x;
  y_ref_ = m_.particles.y;
}

SweepPaths Stepper::sweep_paths() const { return sweep_->paths(); }

void Stepper::update_neighbours() {
  constexpr int kEvery = 10;
  if (steps_ % kEvery != 0) return;
  const auto& p = m_.particles;
  const long n = static_cast<long>(p.size());
  double worst = 0.0;  // a maximum: the same for any thread count
#pragma omp parallel for reduction(max : worst) schedule(static) if (n > 4096)
  for (long i = 0; i < n; ++i) {
    const double dx = p.x[i] - x_ref_[i], dy = p.y[i] - y_ref_[i];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  // A quarter skin now leaves room for motion until the next check.
  if (std::sqrt(worst) > 0.25 * skin_) {
    update_contacts(m_, skin_);
    layout();
  }
}

void Stepper::check_health() {
  const double ke = kinetic_energy(m_.particles);
  std::ostringstream msg;
  if (!std::isfinite(ke)) {
    msg << "step " << steps_ << " (t = " << time_ << " s): kinetic energy is not finite; "
        << "the run is unstable (dt = " << s_.dt << " s)";
    throw SimulationError(msg.str());
  }
  if (ke > s_.max_kinetic_energy) {
    msg << "step " << steps_ << " (t = " << time_ << " s): kinetic energy " << ke
        << " J exceeds the runaway limit " << s_.max_kinetic_energy << " J";
    throw SimulationError(msg.str());
  }
}

double Stepper::mean_unbalanced_force() const {
  const auto& p = m_.particles;
  if (held_.size() != p.size()) {  // balls held in x or y are not in the measure
    held_.assign(p.size(), 0);
    for (const auto& b : b_.balls)
      if ((b.fixed | b.prescribed) & (kDofX | kDofY)) held_[b.index] = 1;
  }
  double unbalanced = 0.0;
  std::size_t free_balls = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (held_[i]) continue;
    unbalanced += std::sqrt(p.fx[i] * p.fx[i] + p.fy[i] * p.fy[i]);
    ++free_balls;
  }
  return free_balls ? unbalanced / free_balls : 0.0;
}

double Stepper::mean_contact_force() const { return sweep_->mean_contact_force(); }

double Stepper::mean_force_ratio() const {
  const double unbalanced = mean_unbalanced_force(), contact = mean_contact_force();
  return contact == 0.0 ? 0.0 : unbalanced / contact;
}

std::vector<std::uint32_t> step_contact_order(const Model& m) {
  if (const auto* running = m.contact_store.step_order()) return *running;
  Contacts laid_out = m.contacts();
  return detail::make_band_layout(laid_out, static_cast<std::uint32_t>(m.particles.size()),
                                  detail::lane_laws(m.laws))
      .source;
}

ForcesNow forces_now(const Model& m, const std::vector<BoundaryCondition>& conditions) {
  ForcesNow out{m, {}};
  StepSettings s{.dt = 1e-30};
  s.refuse_unstable_dt = false;
  {  // the stepper is done with the copy before it is handed out
    Stepper stepper(out.model, s, build_boundaries(out.model, conditions));
    stepper.step();
    out.boundaries = stepper.boundaries();
  }
  return out;
}

}  // namespace bpm
