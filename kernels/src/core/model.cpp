#include "bpm/core/model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bpm {

double PeriodicX::wrap(double x) const {
  if (!on()) return x;
  const double shifted = x - width * std::floor((x - x0) / width);
  // round-off of the floor can leave x0 + width itself: that is x0
  return shifted >= x0 + width ? shifted - width : shifted;
}

std::int8_t PeriodicX::nearest_image(double dx) const {
  return on() ? static_cast<std::int8_t>(-std::lround(dx / width)) : 0;
}

void ContactStore::attach(ContactMirror* m) {
  if (mirror_ && mirror_ != m)
    throw std::logic_error("a second stepper on a model that one is running on");
  mirror_ = m;
}

void ContactStore::detach(ContactMirror* m) {
  if (mirror_ != m) return;
  sync();
  mirror_ = nullptr;
}

Branch contact_branch(const Model& m, std::size_t k) {
  const auto& p = m.particles;
  const auto& c = m.contacts();
  const auto i = c.i[k], j = c.j[k];
  const double dx = p.x[j] - p.x[i];
  const std::int8_t n = c.image[k];
  return {n ? dx + n * m.periodic_x.width : dx, p.y[j] - p.y[i]};
}

std::uint8_t Model::law_for_pair(std::uint32_t i, std::uint32_t j) const {
  const GroupMask gi = particles.groups[i], gj = particles.groups[j];
  for (const auto& r : pair_rules)
    if (((gi & r.a) && (gj & r.b)) || ((gi & r.b) && (gj & r.a))) return r.law;
  return 0;
}

std::vector<std::uint32_t> Model::members(const std::string& group) const {
  const GroupMask bit = groups.bit(group);
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < particles.size(); ++i)
    if (particles.groups[i] & bit) out.push_back(i);
  return out;
}

double Model::total_mass() const {
  double s = 0.0;
  for (double m : particles.mass) s += m;
  return s;
}

double Model::mean_radius() const {
  double s = 0.0;
  for (double r : particles.radius) s += r;
  return particles.size() ? s / static_cast<double>(particles.size()) : 0.0;
}

void remove_particles(Model& m, const std::vector<char>& keep) {
  const std::size_t n = m.particles.size();
  std::vector<std::uint32_t> new_index(n, 0);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) new_index[i] = next++;
  Contacts kept;
  const auto& c = m.contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (keep[c.i[k]] && keep[c.j[k]])
      kept.push_from(c, k, new_index[c.i[k]], new_index[c.j[k]]);
  m.edit_contacts() = std::move(kept);
  m.particles.compact(keep);
}

double disk_area_in(const Box& w, double x, double y, double r) {
  if (x - r >= w.xmin && x + r <= w.xmax && y - r >= w.ymin && y + r <= w.ymax)
    return kPi * r * r;
  const double x0 = std::max(w.xmin, x - r), x1 = std::min(w.xmax, x + r);
  if (x1 <= x0 || y + r <= w.ymin || y - r >= w.ymax) return 0.0;
  constexpr int kStrips = 256;
  const double h = (x1 - x0) / kStrips;
  double area = 0.0;
  for (int k = 0; k < kStrips; ++k) {
    const double dx = x0 + (k + 0.5) * h - x;
    const double half = std::sqrt(std::max(0.0, r * r - dx * dx));
    area += std::max(0.0, std::min(w.ymax, y + half) - std::max(w.ymin, y - half)) * h;
  }
  return area;
}

Box bounding_box(const Particles& p) {
  Box b{kInf, -kInf, kInf, -kInf};
  for (std::size_t i = 0; i < p.size(); ++i) {
    b.xmin = std::min(b.xmin, p.x[i] - p.radius[i]);
    b.xmax = std::max(b.xmax, p.x[i] + p.radius[i]);
    b.ymin = std::min(b.ymin, p.y[i] - p.radius[i]);
    b.ymax = std::max(b.ymax, p.y[i] + p.radius[i]);
  }
  return b;
}

std::uint32_t nearest_ball(const Particles& p, double x, double y) {
  std::uint32_t best = 0;
  double best_d = kInf;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const double d = std::hypot(p.x[i] - x, p.y[i] - y);
    if (d < best_d) { best_d = d; best = i; }
  }
  return best;
}

static double overlap_of(const Model& m, std::size_t k) {
  const auto& p = m.particles;
  const Branch b = contact_branch(m, k);
  const auto& c = m.contacts();
  return p.radius[c.i[k]] + p.radius[c.j[k]] - std::hypot(b.dx, b.dy);
}

// The sums of StiffnessSums (model.hpp) over the contacts that carry force
// now, into s, whose storage is reused.
static void stiffness_sums(const Model& m, StiffnessSums& s) {
  const auto& p = m.particles;
  s.translation.assign(p.size(), 0.0);
  s.rotation.assign(p.size(), 0.0);
  const auto& c = m.contacts();
  // in the order the step sums forces while a stepper runs, so that a ball's
  // sum does not depend on the order of the model's list
  const auto* order = m.contact_store.step_order();
  for (std::size_t n = 0; n < c.size(); ++n) {
    const std::size_t k = order ? (*order)[n] : n;
    const auto i = c.i[k], j = c.j[k];
    if (!c.bonded[k] && overlap_of(m, k) <= 0.0) continue;
    const auto b = law_stiffness(m.laws[c.law[k]], std::min(p.radius[i], p.radius[j]));
    s.translation[i] += b.normal + b.shear;
    s.translation[j] += b.normal + b.shear;
    // apart, not as one sum: the compiler fuses "+= a * b" into one rounding,
    // and the sums must stay what they were before laws had a rotation bound
    s.rotation[i] += b.shear * p.radius[i] * p.radius[i];
    s.rotation[j] += b.shear * p.radius[j] * p.radius[j];
    s.rotation[i] += b.rotation;
    s.rotation[j] += b.rotation;
  }
}

double critical_timestep(const Model& m) {
  StiffnessSums s;
  stiffness_sums(m, s);
  const auto& p = m.particles;
  double dt = kInf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (s.translation[i] > 0.0 && p.inv_mass[i] > 0.0)
      dt = std::min(dt, std::sqrt(1.0 / (p.inv_mass[i] * s.translation[i])));
    if (s.rotation[i] > 0.0 && p.inv_inertia[i] > 0.0)
      dt = std::min(dt, std::sqrt(1.0 / (p.inv_inertia[i] * s.rotation[i])));
  }
  return dt;
}

void scale_densities(Model& m, double dt) {
  StiffnessSums s;
  scale_densities(m, dt, s);
}

void scale_densities(Model& m, double dt, StiffnessSums& s) {
  stiffness_sums(m, s);
  auto& p = m.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (s.translation[i] <= 0.0) continue;  // a free ball keeps its own inertia
    p.inv_mass[i] = 1.0 / (s.translation[i] * dt * dt);
    // balls with no shear stiffness still need a finite rotational inertia
    const double krot = s.rotation[i] > 0.0 ? s.rotation[i]
                                            : s.translation[i] * p.radius[i] * p.radius[i];
    p.inv_inertia[i] = 1.0 / (krot * dt * dt);
  }
}

double mean_over(const std::vector<double>& v, const std::vector<std::uint32_t>& balls) {
  double s = 0.0;
  for (auto i : balls) s += v[i];
  return balls.empty() ? 0.0 : s / static_cast<double>(balls.size());
}

double kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) / p.inv_mass[i] +
         0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
  return e;
}

double spring_energy(const Model& m) {
  const auto& p = m.particles;
  const auto& c = m.contacts();
  double e = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto i = c.i[k], j = c.j[k];
    const double u = overlap_of(m, k);
    const double r_min = std::min(p.radius[i], p.radius[j]);
    ContactHistory h{c.shear_force[k], c.bonded[k] != 0};
    for (int s = 0; s < kBondSlots; ++s) h.bond[s] = c.bond[s][k];
    e += law_stored_energy(m.laws[c.law[k]], {u, r_min, 0.0, 0.0}, h);
  }
  return e;
}

}  // namespace bpm
