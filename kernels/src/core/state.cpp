#include "bpm/core/state.hpp"

#include <stdexcept>

namespace bpm {

void Particles::add(double px, double py, double r, double rho_ball, GroupMask g) {
  x.push_back(px); y.push_back(py); theta.push_back(0.0);
  vx.push_back(0.0); vy.push_back(0.0); omega.push_back(0.0);
  fx.push_back(0.0); fy.push_back(0.0); moment.push_back(0.0);
  radius.push_back(r);
  const double m = rho_ball * kPi * r * r * kThickness;
  mass.push_back(m);
  inertia.push_back(0.5 * m * r * r);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.5 * m * r * r));
  groups.push_back(g);
  id.push_back(static_cast<std::uint32_t>(id.size()));
}

template <class F>
static void for_each_array(Particles& p, F&& f) {
  f(p.x); f(p.y); f(p.theta); f(p.vx); f(p.vy); f(p.omega);
  f(p.fx); f(p.fy); f(p.moment); f(p.radius); f(p.mass); f(p.inertia);
  f(p.inv_mass); f(p.inv_inertia); f(p.groups); f(p.id);
}

void Particles::resize(std::size_t n) {
  for_each_array(*this, [n](auto& v) { v.resize(n); });
}

void Particles::compact(const std::vector<char>& keep) {
  for_each_array(*this, [&keep](auto& v) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (keep[i]) v[k++] = v[i];
    v.resize(k);
  });
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
  for_each_array(*this, [&order](auto& v) {
    auto old = v;
    for (std::size_t k = 0; k < order.size(); ++k) v[k] = old[order[k]];
  });
}

void Particles::restore_physical_inertia() {
  for (std::size_t i = 0; i < size(); ++i) {
    inv_mass[i] = 1.0 / mass[i];
    inv_inertia[i] = 1.0 / inertia[i];
  }
}

void Particles::set_density(std::size_t i, double rho_ball) {
  const double r = radius[i];
  mass[i] = rho_ball * kPi * r * r * kThickness;
  inertia[i] = 0.5 * mass[i] * r * r;
  inv_mass[i] = 1.0 / mass[i];
  inv_inertia[i] = 1.0 / inertia[i];
}

void Contacts::clear() {
  i.clear(); j.clear(); shear_force.clear(); bonded.clear(); law.clear(); image.clear();
  for (auto& slot : bond) slot.clear();
}

void Contacts::push(std::uint32_t a, std::uint32_t b, double fs, std::uint8_t bond_flag,
                    std::uint8_t law_id, std::int8_t x_image) {
  i.push_back(a); j.push_back(b); shear_force.push_back(fs);
  bonded.push_back(bond_flag); law.push_back(law_id); image.push_back(x_image);
  for (auto& slot : bond) slot.push_back(0.0);
}

void Contacts::push_from(const Contacts& from, std::size_t k, std::uint32_t a, std::uint32_t b) {
  i.push_back(a); j.push_back(b); shear_force.push_back(from.shear_force[k]);
  bonded.push_back(from.bonded[k]); law.push_back(from.law[k]); image.push_back(from.image[k]);
  for (int s = 0; s < kBondSlots; ++s) bond[s].push_back(from.bond[s][k]);
}

GroupMask GroupNames::bit(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return GroupMask{1} << k;
  throw std::invalid_argument("unknown group '" + name + "'");
}

GroupMask GroupNames::add(const std::string& name) {
  if (has(name)) return bit(name);
  if (names.size() >= 32) throw std::length_error("at most 32 groups");
  names.push_back(name);
  return GroupMask{1} << (names.size() - 1);
}

bool GroupNames::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

}  // namespace bpm
