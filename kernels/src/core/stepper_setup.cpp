// The Stepper's set-up and its measures: construction (the first contact
// search, the band layout and the timestep check), the layout after a
// contact update and the neighbour refresh, the health check and the static equilibrium measures.
// The step itself is in stepper.cpp.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bpm/neighbours.hpp"
#include "bpm/stepper.hpp"
#include "band_layout.hpp"
#include "contact_group.hpp"

namespace bpm {

Stepper::Stepper(Model& model, StepSettings settings, BoundarySet boundaries)
    : m_(model), s_(settings), b_(std::move(boundaries)) {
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
  const double dt_crit = critical_timestep(m_);
  if (s_.refuse_unstable_dt && s_.dt > dt_crit) {
    std::ostringstream msg;
    msg << "timestep dt = " << s_.dt << " s exceeds the critical timestep " << dt_crit
        << " s of this model (allowed range (0, " << dt_crit << "])";
    throw ParamError(msg.str());
  }
}

Stepper::~Stepper() = default;
Stepper::Stepper(Stepper&&) noexcept = default;

void Stepper::contacts_changed() { layout(); }

void Stepper::layout() {
  const auto& p = m_.particles;
  auto& c = m_.contacts;
  // Bands whose contacts all use law 0 take the eight-lane paths when that
  // law's flag allows them (bpm/laws/contact.hpp).
  const bool law0_linear = law_uses_lanes(m_.laws[0]);
  layout_ = std::make_unique<detail::BandLayout>(
      detail::make_band_layout(c, static_cast<std::uint32_t>(p.size()), law0_linear));
  const auto& L = *layout_;
  const std::size_t chunks = L.chunk_begin.size() - 1;
  seam_force_.assign(4 * L.seams.size(), 0.0);
  band_linear_.assign(L.band_begin.size() - 1, 0);
  for (std::size_t b = 0; b + 1 < L.band_begin.size(); ++b) {
    bool linear = law0_linear;
    for (auto k = L.band_begin[b]; k < L.band_begin[b + 1] && linear; ++k) linear = c.law[k] == 0;
    band_linear_[b] = linear;
  }
  // Accumulators: cache-line aligned, padded for the last window, cleared
  // as each ball moves.
  const std::size_t stride = (p.size() + detail::kWindow + 7) / 8 * 8;
  acc_storage_.assign(3 * stride + 8, 0.0);
  double* base = acc_storage_.data();
  while (reinterpret_cast<std::uintptr_t>(base) % 64 != 0) ++base;
  acc_ = {base, base + stride, base + 2 * stride};
  band_boundary_begin_.assign(1, 0);
  for (std::size_t ch = 0; ch < chunks; ++ch)
    for (std::uint32_t b = L.chunk_begin[ch]; b < L.chunk_begin[ch + 1]; b += detail::kBand) {
      const std::uint32_t e = std::min(L.chunk_begin[ch + 1], b + detail::kBand);
      auto k = band_boundary_begin_.back();
      while (k < b_.balls.size() && b_.balls[k].index < e) ++k;
      band_boundary_begin_.push_back(k);
    }
  chunk_contact_force_.assign(chunks, 0.0);
  chunk_contact_count_.assign(chunks, 0);
  held_.clear();
  x_ref_ = p.x;
  y_ref_ = p.y;
}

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

double Stepper::mean_contact_force() const {
  double contact = 0.0;
  std::size_t forces = 0;
  for (std::size_t ch = 0; ch < chunk_contact_force_.size(); ++ch) {
    contact += chunk_contact_force_[ch];
    forces += chunk_contact_count_[ch];
  }
  for (std::size_t s = 0; s < layout_->seams.size(); ++s) {
    contact += std::sqrt(seam_force_[4 * s] * seam_force_[4 * s] +
                         seam_force_[4 * s + 1] * seam_force_[4 * s + 1]);
    ++forces;
  }
  return forces ? contact / forces : 0.0;
}

double Stepper::mean_force_ratio() const {
  const double unbalanced = mean_unbalanced_force(), contact = mean_contact_force();
  return contact == 0.0 ? 0.0 : unbalanced / contact;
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
