// The integration half of the fused sweep: central differences for the
// free balls of one band, with optional PFC local damping and optional
// FIRE steering (bpm/scenarios/fire.hpp, docs/static_solver.md).
//
// Steering mixes each velocity with the ball's resultant of the step before,
// v <- keep v + push F_last (rotation: omega <- keep omega + push M_last / r^2,
// i.e. omega r mixed with M / r), before the kick. The band then returns the
// sums FIRE decides by, over its free balls, at the time of the new forces:
// the power F.v(t) with v(t) = v(t + dt/2) - F dt / 2m, |v|^2 and |F|^2
// (rotations with the radius as lever).
#pragma once
#include <cmath>
#include <cstdint>

#include "bpm/core/local_damping.hpp"
#include "bpm/core/state.hpp"
#include "bpm/core/stepper.hpp"
#include "accumulators.hpp"

namespace bpm::detail {

struct SteerSums {
  double power = 0.0, v2 = 0.0, f2 = 0.0;  // W, (m/s)^2, N^2
};

// Balls [b, e) with their accumulated forces, which are stored as the balls'
// resultants and cleared for the next step. Boundary balls keep their state
// (the stepper moves them). Written with selects instead of branches, and
// with the options decided outside the loop, so that it compiles to plain
// vector code.
template <bool kDamped, bool kSteered>
inline SteerSums advance_band(Particles& p, std::uint32_t b, std::uint32_t e, Accumulators acc,
                              const std::uint8_t* boundary, double alpha, double dt,
                              Steering steer) {
  double *x = p.x.data() + b, *y = p.y.data() + b, *theta = p.theta.data() + b;
  double *vx = p.vx.data() + b, *vy = p.vy.data() + b, *omega = p.omega.data() + b;
  double *fx_out = p.fx.data() + b, *fy_out = p.fy.data() + b, *m_out = p.moment.data() + b;
  double *fx_in = acc.fx + b, *fy_in = acc.fy + b, *m_in = acc.m + b;
  const double *inv_m = p.inv_mass.data() + b, *inv_i = p.inv_inertia.data() + b;
  const double* radius = p.radius.data() + b;
  const std::uint8_t* held = boundary + b;
  const long n = e - b;
  const double h = 0.5 * dt;
  double power = 0.0, v2 = 0.0, f2 = 0.0;
#pragma omp simd reduction(+ : power, v2, f2)
  for (long q = 0; q < n; ++q) {
    double fx = fx_in[q], fy = fy_in[q], mz = m_in[q];
    fx_in[q] = 0.0; fy_in[q] = 0.0; m_in[q] = 0.0;
    double ux = vx[q], uy = vy[q], w = omega[q];
    if constexpr (kSteered) {
      const double r = radius[q];
      ux = steer.keep * ux + steer.push * fx_out[q];
      uy = steer.keep * uy + steer.push * fy_out[q];
      w = steer.keep * w + steer.push * m_out[q] / (r * r);
    }
    fx_out[q] = fx; fy_out[q] = fy; m_out[q] = mz;
    if constexpr (kDamped) {  // PFC local damping (bpm/core/local_damping.hpp)
      fx = locally_damped(fx, ux, alpha);
      fy = locally_damped(fy, uy, alpha);
      mz = locally_damped(mz, w, alpha);
    }
    // a held ball takes zero steps here: dt_q = 0
    const double dt_q = held[q] ? 0.0 : dt;
    if constexpr (kSteered) {
      ux = held[q] ? vx[q] : ux;
      uy = held[q] ? vy[q] : uy;
      w = held[q] ? omega[q] : w;
    }
    ux += fx * inv_m[q] * dt_q; uy += fy * inv_m[q] * dt_q;
    w += mz * inv_i[q] * dt_q;
    vx[q] = ux; vy[q] = uy; omega[q] = w;
    x[q] += ux * dt_q; y[q] += uy * dt_q; theta[q] += w * dt_q;
    if constexpr (kSteered) {  // the free balls' sums, with the undamped resultant
      const double fr = fx_out[q], gr = fy_out[q], mr = m_out[q], r = radius[q];
      const double free = held[q] ? 0.0 : 1.0;
      power += free * (fr * ux + gr * uy + mr * w -
                       h * ((fr * fr + gr * gr) * inv_m[q] + mr * mr * inv_i[q]));
      v2 += free * (ux * ux + uy * uy + w * w * r * r);
      f2 += free * (fr * fr + gr * gr + mr * mr / (r * r));
    }
  }
  return {power, v2, f2};
}

}  // namespace bpm::detail
