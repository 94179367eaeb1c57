#include "bpm/core/boundary.hpp"

#include <map>

namespace bpm {

double strip_bf_depth(const Model& m, const std::string& group, double l_bound) {
  const auto balls = m.members(group);
  if (balls.empty()) throw InputError("boundary strip '" + group + "' holds no ball");
  return l_bound / (2.0 * m.mean_radius() * static_cast<double>(balls.size()));
}

static int add_history(std::vector<History>& list, const History& h) {
  if (!h) return -1;
  list.push_back(h);
  return static_cast<int>(list.size()) - 1;
}

BoundarySet build_boundaries(Model& m, const std::vector<BoundaryCondition>& conditions) {
  auto& p = m.particles;
  BoundarySet set;
  set.is_boundary.assign(p.size(), 0);
  std::map<std::uint32_t, BoundaryBall> balls;  // ordered: deterministic
  std::vector<char> halved(p.size(), 0);
  for (const auto& bc : conditions) {
    const int hx = add_history(set.histories, bc.velocity_x);
    const int hy = add_history(set.histories, bc.velocity_y);
    const int dyn = add_history(set.dynamic_stresses, bc.dynamic_stress_y);
    for (auto i : m.members(bc.group)) {
      auto& b = balls[i];
      b.index = i;
      b.fixed |= bc.fixed;
      if (hx >= 0) { b.prescribed |= kDofX; b.history_x = hx; }
      if (hy >= 0) { b.prescribed |= kDofY; b.history_y = hy; }
      const double width = 2.0 * p.radius[i] * kThickness;  // m^2 of section per metre
      b.load_x += bc.bf_depth * bc.stress_x * width;
      b.load_y += bc.bf_depth * bc.stress_y * width;
      if (dyn >= 0) {
        b.dynamic_y = dyn;
        b.dynamic_scale = bc.bf_depth * width * (bc.absorbing ? 2.0 : 1.0);
      }
      if (bc.absorbing) {
        const auto& a = *bc.absorbing;
        const double zn = bc.bf_depth * a.rho * a.c_p * width;  // N*s/m
        const double zs = bc.bf_depth * a.rho * a.c_s * width;
        (a.normal_axis == 0 ? b.damp_x : b.damp_y) += zn;
        (a.normal_axis == 0 ? b.damp_y : b.damp_x) += zs;
        if (!halved[i]) {  // the strip stands for half a continuing medium
          p.inv_mass[i] *= 2.0;
          p.inv_inertia[i] *= 2.0;
          halved[i] = 1;
        }
      }
    }
  }
  for (auto& [i, b] : balls) {
    set.is_boundary[i] = 1;
    set.balls.push_back(b);
  }
  return set;
}

}  // namespace bpm
