// The contact force kernel of the step loop (internal to the library).
#pragma once
#include <cmath>
#include <cstdint>

#include "bpm/laws.hpp"

namespace bpm::detail {

// Force on i (fx, fy; j gets the opposite) and torques on i and j.
struct PairForce {
  double fx, fy, mi, mj;
};

// What the kernel reads of one ball.
struct BallState {
  double x, y, vx, vy, omega, radius;
};

// One contact between balls a (= i) and b (= j), given their states: the
// geometry of the contact, then the law, then the forces in the global frame.
template <class Law>
[[gnu::always_inline]] inline PairForce pair_force(const Law& law, const BallState& a,
                                                   const BallState& b, double dt,
                                                   double& shear, std::uint8_t& bonded) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  const double inv_d = 1.0 / d;
  const double nx = dx * inv_d, ny = dy * inv_d;
  const double u = a.radius + b.radius - d;
  const double li = a.radius - 0.5 * u, lj = b.radius - 0.5 * u;  // centre to contact point
  // relative velocity of j w.r.t. i at the contact point, along t = (-ny, nx)
  const double vt =
      -(b.vx - a.vx) * ny + (b.vy - a.vy) * nx - b.omega * lj - a.omega * li;
  const ContactGeometry g{u, a.radius < b.radius ? a.radius : b.radius, vt, dt};
  const ContactResponse r = law.force(g, ContactHistory{shear, bonded != 0});
  shear = r.next.shear_force;
  bonded = r.next.bonded;
  const double fs = r.next.shear_force, fn = r.normal_force;
  return {-fn * nx - fs * ny, -fn * ny + fs * nx, li * fs, lj * fs};
}

// Everything the kernel reads, as raw pointers for the inner loop.
struct ContactKernel {
  const double *x, *y, *vx, *vy, *omega, *radius;
  const std::uint32_t* cj;
  const std::uint8_t* law_id;
  double* shear;
  std::uint8_t* bonded;
  const ContactLaw* laws;
  double dt;

  BallState ball(std::uint32_t q) const {
    return {x[q], y[q], vx[q], vy[q], omega[q], radius[q]};
  }
  // Contact k between balls i and cj[k], with a known law type.
  template <class Law>
  PairForce eval(const Law& law, std::uint32_t i, std::size_t k) const {
    return pair_force(law, ball(i), ball(cj[k]), dt, shear[k], bonded[k]);
  }
  // Any law, chosen per contact from the law table.
  PairForce operator()(std::uint32_t i, std::size_t k) const {
    const ContactLaw& law = laws[law_id[k]];
    if (const auto* linear = std::get_if<LinearBondedLaw>(&law)) return eval(*linear, i, k);
    return eval(std::get<JointBilinearLaw>(law), i, k);
  }
};

}  // namespace bpm::detail
