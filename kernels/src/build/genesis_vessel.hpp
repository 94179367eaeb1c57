// The vessel stage of the genesis (internal): frictionless disks in a
// rectangle of four frictionless walls, translation only.
//
// Contacts and walls are linear springs of stiffness kn. The integrator is
// central differences with PFC local damping and density scaling: dt = 1 and
// every ball has the mass m = 8 kn. Central differences are stable while
// omega_max dt < 2; by Gershgorin omega_max^2 <= 2 sum_c k / m, so 8 kn keeps
// every ball with up to 8 springs (contacts plus walls) stable. Only the
// equilibrium matters here, not the dynamics, so equal masses are fine.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "bpm/core/neighbours.hpp"
#include "bpm/core/progress.hpp"

namespace bpm::detail {

struct Vessel {
  double width, height, kn;
  std::vector<double> x, y, r, vx, vy, fx, fy;

  Vessel(double w, double h, double k) : width(w), height(h), kn(k) {}
  std::size_t size() const { return x.size(); }

  // One step with local damping `alpha`; radii may have changed before it.
  void step(double alpha);
  // Steps until mean_force_ratio() < tol (checked every 50 steps); returns
  // the number of steps taken. Throws SimulationError after max_steps.
  long cycle(long max_steps, double tol, double alpha, const char* label);
  // Mean |unbalanced force| over mean |contact force| (walls included).
  double mean_force_ratio() const;
  // Wall stresses of the last step, Pa: (left + right)/(2H), (bottom + top)/(2W).
  double stress_xx() const { return 0.5 * (wall_[0] + wall_[1]) / height; }
  double stress_yy() const { return 0.5 * (wall_[2] + wall_[3]) / width; }
  double mean_stress() const { return 0.5 * (stress_xx() + stress_yy()); }
  // Mean stress of the whole assembly from its contacts (walls included),
  // p = (1/2A) sum_c f_c . d_c, d the centre-to-contact-partner distance.
  // Unlike the wall stress it carries no delay of a wave crossing the vessel.
  double contact_stress() const { return 0.5 * virial_ / (width * height); }
  // Its components, Pa: (1/A) sum_c f_x d_x and (1/A) sum_c f_y d_y.
  double contact_stress_xx() const { return virial_xx_ / (width * height); }
  double contact_stress_yy() const { return virial_yy_ / (width * height); }
  // Ball-ball contacts (overlap > 0) per ball.
  std::vector<int> contact_counts() const;
  // Gaps (m) from ball i to its candidate neighbours, ascending; walls not included.
  std::vector<double> neighbour_gaps(std::uint32_t i) const;
  // Stretches the vessel and every ball centre affinely by (sx, sy); radii
  // are not touched. Geometrically the same as scaling the radii by 1/s,
  // but the radius distribution stays as drawn.
  void stretch(double sx, double sy);
  // Candidate pairs within `skin` of touching (i < j, sorted).
  void rebuild();
  void invalidate() { stale_ = true; }
  long steps = 0;

 private:
  void maybe_rebuild();
  std::vector<std::uint32_t> pi_, pj_;
  PairSearch search_;
  Particles search_balls_;
  std::vector<PairImage> pairs_;
  std::vector<double> x_ref_, y_ref_, r_ref_;
  double skin_ = 0.0;
  double affine_ = 0.0;  // m, bound on pair closing by stretch() since rebuild
  bool stale_ = true;
  std::array<double, 4> wall_{};  // N: left, right, bottom, top
  double contact_sum_ = 0.0, unbalanced_sum_ = 0.0, virial_ = 0.0, virial_xx_ = 0.0, virial_yy_ = 0.0;
  std::size_t contact_count_ = 0;
};

}  // namespace bpm::detail
