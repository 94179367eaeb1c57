#include "bpm/scenarios/column_balance.hpp"

#include <algorithm>
#include <cmath>

namespace bpm {

namespace {

double worst_of(const std::vector<double>& e) {
  double w = 0.0;
  for (double v : e) w = std::max(w, std::abs(v));
  return w;
}

// The section of height y in `n` sections of the box.
int section_of(double y, const Box& b, int n) {
  return std::clamp(static_cast<int>((y - b.ymin) / b.height() * n), 0, n - 1);
}

// The 1D correction of the header comment, as a displacement of every ball
// the boundaries do not hold in y (x and rotations are left to the relaxation).
Displacement correction(const Model& m, const BoundarySet& b, const std::vector<double>& e,
                        const Displacement& path, double path_stress) {
  const auto& p = m.particles;
  const Box box = bounding_box(p);
  const int n = static_cast<int>(e.size());
  const double h = box.height() / n;
  std::vector<double> path_y(n, 0.0), count(n, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int k = section_of(p.y[i], box, n);
    path_y[k] += path.y[i];
    count[k] += 1.0;
  }
  // at each section's centre, integrated from the held bottom (0) upwards
  std::vector<double> du(n, 0.0);
  double below = 0.0, sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = count[k] > 0.0 ? path_y[k] / count[k] : below;
    sum -= e[k] * (u - below) / path_stress;
    du[k] = sum;
    below = u;
  }
  Displacement d{std::vector<double>(p.size(), 0.0), std::vector<double>(p.size(), 0.0),
                 std::vector<double>(p.size(), 0.0)};
  std::vector<char> held(p.size(), 0);
  for (const BoundaryBall& ball : b.balls) held[ball.index] = (ball.fixed | ball.prescribed) & kDofY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (held[i]) continue;
    const double t = (p.y[i] - box.ymin) / h - 0.5;  // in section centres
    if (t <= 0.0) {
      d.y[i] = du[0] * std::max(0.0, 1.0 + t / 0.5);  // from 0 at the bottom
      continue;
    }
    const int k = std::min(static_cast<int>(t), n - 2);
    const double w = std::min(t - k, 1.0);
    d.y[i] = n > 1 ? du[k] * (1.0 - w) + du[k + 1] * w : du[0];
  }
  return d;
}

}  // namespace

std::vector<double> section_errors(const Model& m, const std::vector<BoundaryCondition>& conditions,
                                   int sections) {
  const ForcesNow now = forces_now(m, conditions);
  const auto& p = now.model.particles;
  std::vector<char> held(p.size(), 0);
  for (const BoundaryBall& b : now.boundaries.balls) held[b.index] = b.fixed & kDofY;
  const Box box = bounding_box(p);
  std::vector<double> force(sections, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!held[i]) force[section_of(p.y[i], box, sections)] += p.fy[i];
  std::vector<double> e(sections, 0.0);
  double above = 0.0;  // N, the unbalanced y force of everything above
  for (int k = sections - 1; k >= 0; --k) {
    above += force[k];
    e[k] = above / (box.width() * kThickness);
  }
  return e;
}

int balance_sections(const Model& m) {
  const double h = bounding_box(m.particles).height();
  return std::max(4, static_cast<int>(h / (32.0 * m.mean_radius())));
}

BalanceResult balance_column(Stepper& stepper, const std::vector<BoundaryCondition>& conditions,
                             const Displacement& path, double path_stress,
                             RelaxSettings settings, double tolerance, int max_corrections,
                             const std::string& label) {
  Model& m = stepper.model();
  const int n = balance_sections(m);
  BalanceResult r;
  for (;;) {
    const std::vector<double> e = section_errors(m, conditions, n);
    r.worst = worst_of(e);
    r.converged = r.worst <= tolerance;
    if (r.converged || r.corrections == max_corrections || path_stress == 0.0) return r;
    const Displacement move = correction(m, stepper.boundaries(), e, path, path_stress);
    settings.predicted = &move;
    const RelaxResult relaxed = relax(stepper, settings, label);
    ++r.corrections;
    r.steps += relaxed.steps;
    r.relaxed = relaxed.converged;
    if (!r.relaxed) return r;
  }
}

}  // namespace bpm
