// The contact force kernel of the step loop (internal to the library).
#pragma once
#include <cmath>

#include "bpm/laws.hpp"

namespace bpm::detail {

// Force on i (fx, fy; j gets the opposite) and torques on i and j.
struct PairForce {
  double fx, fy, mi, mj;
};

// Everything the kernel reads, as raw pointers for the inner loop.
struct ContactKernel {
  const double *x, *y, *vx, *vy, *omega, *radius;
  const std::uint32_t* cj;
  const std::uint8_t* law_id;
  double* shear;
  std::uint8_t* bonded;
  const ContactLaw* laws;
  double dt;

  // Contact k between balls i and cj[k], with a known law type.
  template <class Law>
  [[gnu::always_inline]] inline PairForce eval(const Law& law, std::uint32_t i,
                                               std::size_t k) const {
    // signed indices: what vector gathers take
    const auto j = static_cast<std::int32_t>(cj[k]);
    const auto ii = static_cast<std::int32_t>(i);
    return eval_pair(law, ii, j, k);
  }

  template <class Law>
  [[gnu::always_inline]] inline PairForce eval_pair(const Law& law, std::int32_t i,
                                                    std::int32_t j, std::size_t k) const {
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    const double ri = radius[i], rj = radius[j];
    const double u = ri + rj - d;
    const double li = ri - 0.5 * u, lj = rj - 0.5 * u;  // centre to contact point
    // relative velocity of j w.r.t. i at the contact point, along t = (-ny, nx)
    const double vt =
        -(vx[j] - vx[i]) * ny + (vy[j] - vy[i]) * nx - omega[j] * lj - omega[i] * li;
    const ContactGeometry g{u, ri < rj ? ri : rj, vt, dt};
    const ContactResponse r = law.force(g, ContactHistory{shear[k], bonded[k] != 0});
    shear[k] = r.next.shear_force;
    bonded[k] = r.next.bonded;
    const double fs = r.next.shear_force, fn = r.normal_force;
    return {-fn * nx - fs * ny, -fn * ny + fs * nx, li * fs, lj * fs};
  }

  // Any law, chosen per contact from the law table.
  PairForce operator()(std::uint32_t i, std::size_t k) const {
    const ContactLaw& law = laws[law_id[k]];
    if (const auto* linear = std::get_if<LinearBondedLaw>(&law)) return eval(*linear, i, k);
    return eval(std::get<JointBilinearLaw>(law), i, k);
  }
};

}  // namespace bpm::detail
