// Genesis steps 1b-3 on the vessel (see genesis.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bpm/genesis.hpp"
#include "bpm/progress.hpp"
#include "genesis_vessel.hpp"

namespace bpm::detail {

// Step 1b: radii grow linearly from their current (half) size to `full`
// over `steps` steps. Growing gradually rather than at once keeps overlaps
// small, so no disk is pushed through a neighbour.
void grow_to_full_size(Vessel& v, const std::vector<double>& full, long steps, double alpha) {
  const std::vector<double> start = v.r;
  for (long k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(steps);
    for (std::size_t i = 0; i < v.size(); ++i) v.r[i] = start[i] + f * (full[i] - start[i]);
    v.step(alpha);
  }
}

namespace {
void scale_radii(Vessel& v, double factor) {
  for (auto& r : v.r) r *= factor;
}
}  // namespace

// Step 2: a servo on the radii. Every step all radii are scaled by
//   1 + g (sigma0 - sigma) / M,   M = kn / t,
// where sigma is the mean contact stress of the assembly (the wall stress
// lags by a wave crossing of the vessel, which made the servo hunt) and M the order of d sigma / d ln r of
// a linear-contact assembly (Z phi kn / (pi t) with Z ~ 4). The gain g = 0.5
// and the cap of 1e-4 per step keep the servo slower than the assembly's
// response, so it does not overshoot. It stops when sigma is within 10 % of
// sigma0 (Potyondy & Cundall's tolerance) and the force ratio is below tol,
// checked every 50 steps. Returns the product of all factors.
double install_isotropic_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                                GenesisLog& log) {
  const double modulus = v.kn / kThickness;
  double scale = 1.0;
  Progress progress("genesis: isotropic stress", max_cycles);
  long k = 0, settled = 0;
  for (; k < max_cycles; ++k) {
    v.step(alpha);
    progress.update(k, static_cast<double>(k));
    const double s = v.contact_stress();
    const bool within = std::abs(s - sigma0) <= 0.1 * sigma0;
    // 2000 steps (in all) in the dead band also end the stage: near jamming the
    // assembly creeps for far longer without its mean stress changing
    settled += within ? 1 : 0;
    if (k % 50 == 49 && within && (v.mean_force_ratio() < tol || settled > 2000)) break;
    const double f = 1.0 + std::clamp(0.5 * (sigma0 - s) / modulus, -1e-4, 1e-4);
    scale_radii(v, f);
    scale *= f;
  }
  log.steps.push_back({{"stage", "isotropic_stress"}, {"cycles", k + 1}, {"radius_scale", scale},
                       {"mean_stress_Pa", v.mean_stress()}, {"contact_stress_Pa", v.contact_stress()}, {"stress_xx_Pa", v.stress_xx()},
                       {"stress_yy_Pa", v.stress_yy()},
                       {"mean_force_ratio", v.mean_force_ratio()}});
  return scale;
}

namespace {

// Clearance of a disk centred at (px, py) among neighbours `nb` and inside
// the vessel: the largest radius it could have without overlap.
double clearance(const Vessel& v, const std::vector<std::uint32_t>& nb, double px, double py) {
  double c = std::min({px, v.width - px, py, v.height - py});
  for (auto j : nb) c = std::min(c, std::hypot(v.x[j] - px, v.y[j] - py) - v.r[j]);
  return c;
}

// Centre of the largest empty circle of the cage around ball i: a compass
// search (16 directions, halving steps) that maximises the clearance.
std::pair<double, double> cage_centre(const Vessel& v, std::uint32_t i,
                                      const std::vector<std::uint32_t>& nb) {
  double px = v.x[i], py = v.y[i], best = clearance(v, nb, px, py);
  for (double h = 0.25 * v.r[i]; h > 1e-7 * v.r[i]; h *= 0.5) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (int d = 0; d < 16; ++d) {
        const double a = 2.0 * kPi * d / 16.0;
        const double qx = px + h * std::cos(a), qy = py + h * std::sin(a);
        const double c = clearance(v, nb, qx, qy);
        if (c > best) { best = c; px = qx; py = qy; moved = true; }
      }
    }
  }
  return {px, py};
}

}  // namespace

// Step 3: a floater (fewer than k = `min_contacts` ball-ball contacts) moves
// to the centre of the largest empty circle of its cage and takes that
// circle's radius (precisely: the distance to its 3rd nearest neighbour's
// surface) plus u0 = 2 r_mean sigma0 t / kn, the typical overlap at
// sigma0, so that it touches 3 neighbours with contact forces
// of the size that sigma0 gives; no overlap may exceed u_cap = 1e-2 r_mean. Its radius is capped at r_cap, the top of
// the radius distribution, and never shrinks. A floater therefore fills its
// cage without pushing the cage apart, and the stress stays near sigma0.
// The floaters are filled one after the other, each seeing the ones filled
// before it, in up to 3 passes, and the assembly is not cycled afterwards:
// cycling would knock the filled floaters off their cage centres, where the
// u0 overlaps hold them, and they would float again. The bonds of step 4 then
// hold them where they are. Returns 1 (no radius factor of all balls).
double reduce_floaters(Vessel& v, int min_contacts, double r_cap, double sigma0, double tol,
                       double alpha, long max_cycles, GenesisLog& log) {
  auto floaters = [&] {
    const auto c = v.contact_counts();
    std::vector<std::uint32_t> f;
    for (std::uint32_t i = 0; i < c.size(); ++i)
      if (c[i] < min_contacts) f.push_back(i);
    return f;
  };
  double r_mean = 0.0;
  for (double r : v.r) r_mean += r / static_cast<double>(v.size());
  const double u0 = 2.0 * r_mean * sigma0 * kThickness / v.kn;
  const double u_cap = 1e-2 * r_mean;
  auto list = floaters();
  log.floaters_before = list.size();
  (void)tol; (void)alpha; (void)max_cycles;
  for (int round = 0; round < 3 && !list.empty() && min_contacts > 0; ++round) {
    std::size_t grown = 0;
    for (auto i : list) {
      std::vector<std::uint32_t> nb;  // balls within 4 radii
      for (std::uint32_t j = 0; j < v.size(); ++j)
        if (j != i && std::abs(v.x[j] - v.x[i]) < 4.0 * r_cap && std::abs(v.y[j] - v.y[i]) < 4.0 * r_cap)
          nb.push_back(j);
      const auto [px, py] = cage_centre(v, i, nb);
      // the k-th nearest surface: the search may stop on a ridge between
      // two nearest neighbours, a little short of the third
      std::vector<double> gaps;
      for (auto j : nb) gaps.push_back(std::hypot(v.x[j] - px, v.y[j] - py) - v.r[j]);
      if (gaps.size() < static_cast<std::size_t>(min_contacts)) continue;
      std::nth_element(gaps.begin(), gaps.begin() + (min_contacts - 1), gaps.end());
      // in an elongated cage the k-th neighbour is far: never overlap any
      // neighbour by more than u_cap, and leave such a floater floating
      const double r_new = std::min({r_cap, gaps[min_contacts - 1] + u0,
                                     clearance(v, nb, px, py) + u_cap});
      if (r_new <= v.r[i]) continue;
      v.x[i] = px; v.y[i] = py; v.r[i] = r_new;
      v.vx[i] = v.vy[i] = 0.0;
      ++grown;
    }
    log.floaters_grown += grown;
    v.rebuild();
    log.steps.push_back({{"stage", "floaters"}, {"round", round}, {"floaters", list.size()},
                         {"grown", grown}});
    if (grown == 0) break;
    list = floaters();
  }
  log.floaters_after = list.size();
  return 1.0;
}

}  // namespace bpm::detail
