// Particle and contact state, stored as structures of arrays.
//
// Disks are 2D with unit thickness t = 1 m, so mass m = rho*pi*r^2*t and
// moment of inertia I = m*r^2/2. All quantities are SI (m, kg, s, N, rad).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bpm {

inline constexpr double kThickness = 1.0;  // m, out-of-plane disk thickness
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;  // exact: doubling keeps every bit
// Per-contact history slots beyond the shear force, for the laws that carry
// more (the parallel bond: its normal force, shear force and moment).
inline constexpr int kBondSlots = 3;

// Named group bits live in a per-particle mask; the names are in GroupNames.
using GroupMask = std::uint32_t;

struct Particles {
  // kinematics: velocities live at half steps (central differences)
  std::vector<double> x, y, theta;     // m, m, rad
  std::vector<double> vx, vy, omega;   // m/s, m/s, rad/s
  // resultant force and moment of the last step
  std::vector<double> fx, fy, moment;  // N, N, N*m
  // physical properties
  std::vector<double> radius, mass, inertia;  // m, kg, kg*m^2
  // what the integrator divides by: 1/mass, unless density scaling or an
  // absorbing boundary has changed the inertia of that ball
  std::vector<double> inv_mass, inv_inertia;
  std::vector<GroupMask> groups;
  std::vector<std::uint32_t> id;  // stable identity, survives re-ordering

  std::size_t size() const { return x.size(); }
  void add(double px, double py, double r, double rho_ball, GroupMask g = 0);
  void resize(std::size_t n);
  // Keep only particles whose keep[i] is true (order preserved).
  void compact(const std::vector<char>& keep);
  // Reorder all arrays: new index k takes old index order[k].
  void permute(const std::vector<std::uint32_t>& order);
  void restore_physical_inertia();
  void set_density(std::size_t i, double rho_ball);
};

// Persistent contact list, each pair once with i < j. The shear force and
// bond state are the contact's history, carried from step to step. The
// neighbour search leaves it ordered by (i, j); the stepper then moves the
// contacts that cross its chunks to the end (see stepper.cpp).
struct Contacts {
  std::vector<std::uint32_t> i, j;
  std::vector<double> shear_force;  // N, component on i along t = (-ny, nx)
  std::vector<std::uint8_t> bonded; // 1 while a contact bond is intact
  std::vector<std::uint8_t> law;    // index into the law table of the model
  // x image of j seen from i in an x-periodic model: the contact's branch is
  // x_j - x_i + image * period (docs/periodic_boundaries.md); 0 otherwise.
  std::vector<std::int8_t> image;
  // Law-defined history (bpm/laws/contact.hpp), zero when a contact forms;
  // only the laws with kCarriesBond read it.
  std::array<std::vector<double>, kBondSlots> bond;

  std::size_t size() const { return i.size(); }
  void clear();
  void push(std::uint32_t a, std::uint32_t b, double fs, std::uint8_t bond_flag,
            std::uint8_t law_id, std::int8_t x_image = 0);
  // Contact k of `from`, with all its history, between balls a and b.
  void push_from(const Contacts& from, std::size_t k, std::uint32_t a, std::uint32_t b);
  void push_from(const Contacts& from, std::size_t k) { push_from(from, k, from.i[k], from.j[k]); }
};

struct GroupNames {
  std::vector<std::string> names;  // bit k of a GroupMask is names[k]
  GroupMask bit(const std::string& name) const;     // throws if unknown
  GroupMask add(const std::string& name);           // returns the new bit
  bool has(const std::string& name) const;
};

}  // namespace bpm
