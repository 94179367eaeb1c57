// A model: the particles, their persistent contacts, named groups, the
// contact laws and how new contacts choose a law. This is what a state file
// holds, and what every executable reads or writes.
#pragma once
#include <vector>

#include "bpm/core/laws.hpp"
#include "bpm/core/contact_store.hpp"
#include "bpm/core/state.hpp"

namespace bpm {

// A new contact between a ball of group `a` and a ball of group `b` (either
// order) uses law `law`. Contacts matching no rule use law 0, the rock.
struct PairRule {
  GroupMask a = 0, b = 0;
  std::uint8_t law = 0;
};

// x-periodic lateral boundaries (docs/periodic_boundaries.md): the specimen
// repeats with period `width` along x. Centres are kept in [x0, x0 + width),
// wrapped back at each neighbour refresh; between refreshes a ball may stray
// past the seam, and its contacts' images (Contacts::image) stay valid.
// width 0: not periodic.
struct PeriodicX {
  double x0 = 0.0;     // m, left edge of the period
  double width = 0.0;  // m, the period W
  bool on() const { return width > 0.0; }
  // x moved into [x0, x0 + width) by whole periods.
  double wrap(double x) const;
  // The image n (-1, 0 or 1 for wrapped centres) that makes dx + n W shortest.
  std::int8_t nearest_image(double dx) const;
};

struct Model {
  Particles particles;
  // The persistent contacts, read with contacts() and changed with
  // edit_contacts(): a running stepper holds their newer histories
  // (contact_store.hpp), and the list keeps its order.
  ContactStore contact_store;
  const Contacts& contacts() const { return contact_store.get(); }
  Contacts& edit_contacts() { return contact_store.edit(); }
  GroupNames groups;
  std::vector<ContactLaw> laws;  // laws[0] is the rock
  std::vector<PairRule> pair_rules;
  json meta = json::object();    // how the model was built (kind, box, densities)
  PeriodicX periodic_x;          // off unless the packing asked for it

  std::uint8_t law_for_pair(std::uint32_t i, std::uint32_t j) const;
  std::vector<std::uint32_t> members(const std::string& group) const;
  double total_mass() const;
  double mean_radius() const;
};

// Deletes the balls whose keep[i] is 0, and every contact that touched one;
// the other contacts keep their history. Ball order is preserved.
void remove_particles(Model& m, const std::vector<char>& keep);

// The branch of contact k, from the centre of i to that of j (m), with the
// contact's x image.
struct Branch {
  double dx, dy;
};
Branch contact_branch(const Model& m, std::size_t k);

// Bounding box of the disks themselves (centre +- radius), m.
struct Box {
  double xmin, xmax, ymin, ymax;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};
Box bounding_box(const Particles& p);
// m^2, the part of the disk of radius r centred at (x, y) that lies inside
// w: exact for a disk wholly inside or outside, else by the midpoint rule
// over 256 strips (relative error below 1e-4 of pi r^2).
double disk_area_in(const Box& w, double x, double y, double r);
// The mean of a per-ball value v over `balls`, summed in their order; 0 for none.
double mean_over(const std::vector<double>& v, const std::vector<std::uint32_t>& balls);
// Index of the ball whose centre is nearest to (x, y) m; 0 for an empty set.
std::uint32_t nearest_ball(const Particles& p, double x, double y);

// Critical central-difference timestep, the PFC estimate
//   dt_crit = min_i min( sqrt(m_i / sum_c (kn+ks)),  sqrt(I_i / sum_c ks r_i^2) )
// over the contacts that carry force, using each law's largest stiffness.
// Uses the integrator's masses (so halved boundary densities count).
double critical_timestep(const Model& m);

// Kinetic energy (J) with the stored half-step velocities, and the energy
// stored in the contact springs (J): 1/2 Fn^2/kn + 1/2 Fs^2/ks.
double kinetic_energy(const Particles& p);
double spring_energy(const Model& m);

// Density scaling for static runs (PFC2D): every ball gets the mass and
// inertia that make `dt` its critical timestep, m_i = dt^2 * sum_c (kn+ks).
void scale_densities(Model& m, double dt);

// Per-ball sums of translational (kn+ks, N/m) and rotational (ks r^2 plus
// the law's own, N*m/rad) stiffness over the contacts that carry force, the
// sums both functions above use. A static run rescales its densities every
// few hundred steps: it keeps one of these and passes it to the overload
// below, which reuses its storage (no allocation in the step loop,
// docs/step_loop.md#allocations).
struct StiffnessSums {
  std::vector<double> translation, rotation;
};
void scale_densities(Model& m, double dt, StiffnessSums& scratch);

}  // namespace bpm
