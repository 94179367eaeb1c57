// Small helpers shared by the physics unit tests (collision, energy,
// absorbing boundary, wave speed, timestep) and the BPM tests (genesis, uniaxial, joint).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <omp.h>
#include <random>
#include <string>
#include <vector>

#include "bpm/build/genesis.hpp"
#include "bpm/build/lattice.hpp"
#include "bpm/core/model.hpp"
#include "bpm/scenarios/wave.hpp"

namespace bpm::test {

// Largest |v| of a record, and largest |a - b| of two records of one length.
inline double max_abs(const std::vector<double>& v) {
  double a = 0.0;
  for (double x : v) a = std::max(a, std::abs(x));
  return a;
}

inline double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n) d = std::max(d, std::abs(a[n] - b[n]));
  return d;
}


// Runs the enclosed code on one OpenMP thread and restores the previous
// setting. For models below 2 x 4096 balls the stepper has a single chunk,
// so a second thread has no work and only adds a barrier per step; on a
// loaded machine that barrier costs far more than the step itself.
class SingleThread {
 public:
  SingleThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(saved_); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int saved_;
};

// Bonds that never break, for lattices that must stay intact.
inline constexpr double kUnbreakable = 1e30;  // N

// A lattice of equal disks, every touching pair bonded with an unbreakable
// bond; strips one ball row deep (strip_depth of half a radius).
inline Model lattice(const std::string& kind, double width, double height, double radius,
                     double kn, double ks, double rho_ball) {
  const LatticeParams lp{kind, width, height, radius, rho_ball,
                         {kn, ks, 0.5, kUnbreakable, kUnbreakable}, 0.5 * radius};
  return build_lattice(lp);
}

// Genesis parameters of a small BPM of the paper's microproperties (Table 1:
// radii 0.50-0.83 mm, kn = 62 GN/m = 2.5 ks, unbreakable bonds) in a
// width x height vessel (m), by the default method (radius scaling from the
// paper study's initial porosity, docs/genesis.md).
inline json small_bpm_params(double width, double height, int seed) {
  return {{"kind", "bpm"}, {"genesis", "radius_scaling"}, {"width_m", width},
          {"height_m", height}, {"radius_min_m", 0.5e-3},
          {"radius_max_m", 0.83e-3}, {"initial_porosity", 0.087}, {"rho_ball_kg_m3", 3150.0},
          {"kn_N_per_m", 6.2e10}, {"ks_N_per_m", 2.48e10}, {"friction", 0.5},
          {"bond_normal_strength_N", kUnbreakable}, {"bond_shear_strength_N", kUnbreakable},
          {"isotropic_stress_Pa", 1e5}, {"bond_gap_m", 1e-9}, {"floater_contacts", 3},
          {"strip_depth_m", 1e-3}, {"equilibrium_ratio", 1e-4}, {"seed", seed}};
}

inline Model small_bpm(double width, double height, int seed) {
  return build_bpm(GenesisParams::from_json(small_bpm_params(width, height, seed)));
}

// Adds a group `name` holding the balls for which pred(i) is true.
template <class Pred>
GroupMask add_group(Model& m, const std::string& name, Pred pred) {
  const GroupMask bit = m.groups.add(name);
  for (std::uint32_t i = 0; i < m.particles.size(); ++i)
    if (pred(i)) m.particles.groups[i] |= bit;
  return bit;
}

// Kinetic energy (J) of the velocities v = (a + b) / 2, per ball, with the
// integrator's masses: with a, b the half-step velocities before and after
// a step this is the kinetic energy at the time of the positions.
inline double centred_kinetic_energy(const Particles& p, const std::vector<double>& ax,
                                     const std::vector<double>& ay,
                                     const std::vector<double>& aw) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double vx = 0.5 * (ax[i] + p.vx[i]), vy = 0.5 * (ay[i] + p.vy[i]);
    const double w = 0.5 * (aw[i] + p.omega[i]);
    e += 0.5 * (vx * vx + vy * vy) / p.inv_mass[i] + 0.5 * w * w / p.inv_inertia[i];
  }
  return e;
}

// m, the distance between the mean heights of two sections' probe balls,
// computed from the model itself (not from the record of the run it checks):
// a wave travels between the probes, which sit up to a radius off the
// nominal section heights.
inline double probe_distance(const Model& m, const Probes& probes, std::size_t lower,
                             std::size_t upper) {
  const double y0 = bounding_box(m.particles).ymin;
  auto mean_height = [&](std::size_t s) {
    double h = 0.0;
    for (auto i : probes.balls[s]) h += m.particles.y[i] - y0;
    return h / static_cast<double>(probes.balls[s].size());
  };
  return mean_height(upper) - mean_height(lower);
}

}  // namespace bpm::test
