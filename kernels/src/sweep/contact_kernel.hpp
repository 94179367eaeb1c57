// The contact force kernel of the step loop (internal to the library).
#pragma once
#include <cmath>
#include <cstdint>

#include "bpm/core/laws.hpp"

namespace bpm::detail {

// Force on i (fx, fy; j gets the opposite) and torques on i and j, for one
// contact (T = double) or eight (T = Lanes).
template <class T>
struct PairForceT {
  T fx, fy, mi, mj;
};
using PairForce = PairForceT<double>;

// What the kernel reads of one ball (or of eight).
template <class T>
struct BallStateT {
  T x, y, vx, vy, omega, radius;
};
using BallState = BallStateT<double>;

// One contact between balls a (= i) and b (= j), given their states and
// the branch (dx, dy) from a's centre to b's: the geometry of the contact,
// then the law, then the forces in the global frame. The history is updated
// in place.
template <class Law, class T, class M>
[[gnu::always_inline]] inline PairForceT<T> branch_force(const Law& law, const BallStateT<T>& a,
                                                         const BallStateT<T>& b, T dx, T dy,
                                                         double dt, ContactHistoryT<T, M>& h) {
  const T d = lane_sqrt(dx * dx + dy * dy);
  const T inv_d = 1.0 / d;
  const T nx = dx * inv_d, ny = dy * inv_d;
  const T u = a.radius + b.radius - d;
  const T li = a.radius - 0.5 * u, lj = b.radius - 0.5 * u;  // centre to contact point
  // relative velocity of j w.r.t. i at the contact point, along t = (-ny, nx)
  const T vt = -(b.vx - a.vx) * ny + (b.vy - a.vy) * nx - b.omega * lj - a.omega * li;
  ContactGeometryT<T> g{u, a.radius < b.radius ? a.radius : b.radius, vt, dt};
  if constexpr (Law::kCarriesBond) {  // only these laws read the rates
    g.normal_rate = -((b.vx - a.vx) * nx + (b.vy - a.vy) * ny);
    g.rotation_rate = b.omega - a.omega;
  }
  const auto r = law.force(g, h);
  h = r.next;
  const T fs = r.shear_force, fn = r.normal_force;
  PairForceT<T> f{-fn * nx - fs * ny, -fn * ny + fs * nx, li * fs, lj * fs};
  if constexpr (Law::kCarriesBond) {
    f.mi -= r.moment;
    f.mj += r.moment;
  }
  return f;
}

// The branch from the two centres: every contact but those across the seam
// of an x-periodic model (ContactKernel::seam).
template <class Law, class T, class M>
[[gnu::always_inline]] inline PairForceT<T> pair_force(const Law& law, const BallStateT<T>& a,
                                                       const BallStateT<T>& b, double dt,
                                                       ContactHistoryT<T, M>& h) {
  return branch_force(law, a, b, b.x - a.x, b.y - a.y, dt, h);
}

// The lane paths keep the shear force and the bond flag in registers.
template <class Law, class T, class M>
[[gnu::always_inline]] inline PairForceT<T> pair_force(const Law& law, const BallStateT<T>& a,
                                                       const BallStateT<T>& b, double dt,
                                                       T& shear, M& bonded) {
  static_assert(!Law::kCarriesBond, "the lane paths carry no bond slots");
  ContactHistoryT<T, M> h{shear, bonded};
  const PairForceT<T> f = pair_force(law, a, b, dt, h);
  shear = h.shear_force;
  bonded = h.bonded;
  return f;
}

// Everything the kernel reads, as raw pointers for the inner loop.
struct ContactKernel {
  const double *x, *y, *vx, *vy, *omega, *radius;
  const std::uint32_t* cj;
  const std::uint8_t* law_id;
  double* shear;
  std::uint8_t* bonded;
  std::array<double*, kBondSlots> bond;
  const ContactLaw* laws;
  double dt;
  // x-periodic models: each contact's x image and the period (m); the band
  // layout sends every contact with an image to the seams (band_layout.cpp)
  const std::int8_t* image = nullptr;
  double period = 0.0;

  BallState ball(std::uint32_t q) const {
    return {x[q], y[q], vx[q], vy[q], omega[q], radius[q]};
  }
  // Contact k between balls i and cj[k], with a known law type: its history
  // from the contact list, and back.
  // The branch gets dx_shift (m) added along x.
  template <class Law>
  PairForce eval(const Law& law, std::uint32_t i, std::size_t k, double dx_shift = 0.0) const {
    ContactHistory h{shear[k], bonded[k] != 0};
    if constexpr (Law::kCarriesBond)
      for (int s = 0; s < kBondSlots; ++s) h.bond[s] = bond[s][k];
    const BallState a = ball(i), b = ball(cj[k]);
    // no shift: the branch exactly as pair_force forms it, so that the
    // contacts of other models keep every bit
    const double dx = dx_shift != 0.0 ? (b.x - a.x) + dx_shift : b.x - a.x;
    const PairForce f = branch_force(law, a, b, dx, b.y - a.y, dt, h);
    shear[k] = h.shear_force;
    bonded[k] = h.bonded;
    if constexpr (Law::kCarriesBond)
      for (int s = 0; s < kBondSlots; ++s) bond[s][k] = h.bond[s];
    return f;
  }
  // Any law, chosen per contact from the law table.
  PairForce operator()(std::uint32_t i, std::size_t k) const {
    return std::visit([&](const auto& law) { return eval(law, i, k); }, laws[law_id[k]]);
  }
  // A seam contact: between chunks, or across the x period with its image.
  PairForce seam(std::uint32_t i, std::size_t k) const {
    const double shift = image && image[k] ? image[k] * period : 0.0;
    return std::visit([&](const auto& law) { return eval(law, i, k, shift); }, laws[law_id[k]]);
  }
};

}  // namespace bpm::detail
