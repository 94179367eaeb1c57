// Genesis steps 1b-3 on the vessel (see genesis.hpp and docs/genesis.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bpm/build/genesis.hpp"
#include "bpm/core/progress.hpp"
#include "bpm/core/stepper.hpp"
#include "box_cells.hpp"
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

// Step 2: a servo on the WALLS, as in PFC's genesis: the radii are left as
// drawn (so every radius stays in [r_min, r_max]) and the right and top walls
// move. Every step the width and height, and with them every ball centre
// (affinely: the assembly follows at once instead of after a wave crossing,
// which let a plain wall servo overshoot by far), are scaled by
//   1 + g (sigma - sigma0) / M,   M = kn / t,
// with sigma the xx (for the width) or yy (for the height) contact stress of
// the assembly, walls included (the wall stress lags by a wave crossing of
// the vessel, which made a servo hunt), and M the order of d sigma / d ln L
// of a linear-contact assembly. The gain g = 0.5 and the cap of 1e-4 per
// step keep the servo slower than the assembly's response. It stops when
// both stresses are within 10 % of sigma0 (Potyondy & Cundall's tolerance)
// and the force ratio is below tol, checked every 50 steps; 2000 steps (in
// all) in the band also end it, since near jamming the assembly creeps for
// far longer without its stress changing. Returns the area factor of the
// vessel (final / initial W H).
double install_isotropic_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                                GenesisLog& log) {
  const double modulus = v.kn / kThickness;
  const double area0 = v.width * v.height;
  Progress progress("genesis: isotropic stress", max_cycles);
  long k = 0, settled = 0;
  for (; k < max_cycles; ++k) {
    v.step(alpha);
    progress.update(k);
    const double sx = v.contact_stress_xx(), sy = v.contact_stress_yy();
    const bool within = std::abs(sx - sigma0) <= 0.1 * sigma0 && std::abs(sy - sigma0) <= 0.1 * sigma0;
    settled += within ? 1 : 0;
    if (k % 50 == 49 && within && (v.mean_force_ratio() < tol || settled > 2000)) break;
    v.stretch(1.0 + std::clamp(0.5 * (sx - sigma0) / modulus, -1e-4, 1e-4),
              1.0 + std::clamp(0.5 * (sy - sigma0) / modulus, -1e-4, 1e-4));
  }
  // as in scale_radii_to_stress: a rock bonded at some other stress would be a different rock
  if (k == max_cycles)
    throw SimulationError("genesis: the wall servo did not reach the isotropic stress in " +
                          std::to_string(max_cycles) + " steps (contact stresses xx " +
                          std::to_string(v.contact_stress_xx()) + " Pa and yy " +
                          std::to_string(v.contact_stress_yy()) + " Pa, wanted " +
                          std::to_string(sigma0) + " Pa within 10 % each)");
  const double area_factor = v.width * v.height / area0;
  log.steps.push_back({{"stage", "isotropic_stress"}, {"cycles", k + 1},
                       {"vessel_width_m", v.width}, {"vessel_height_m", v.height},
                       {"vessel_area_factor", area_factor},
                       {"mean_stress_Pa", v.mean_stress()}, {"contact_stress_Pa", v.contact_stress()},
                       {"contact_stress_xx_Pa", v.contact_stress_xx()},
                       {"contact_stress_yy_Pa", v.contact_stress_yy()},
                       {"stress_xx_Pa", v.stress_xx()}, {"stress_yy_Pa", v.stress_yy()},
                       {"mean_force_ratio", v.mean_force_ratio()}});
  return area_factor;
}

// Step 2 of radius_scaling, as Potyondy & Cundall install sigma0: the
// vessel stays W x H and every radius is multiplied by one common factor
//   1 - g (p - sigma0) / M,   M = kn / t,
// each step, with p the mean contact stress of the assembly, walls included
// (the average of its two direct stresses), M the order of dp / d ln r of a
// linear-contact assembly, g = 0.5 and a cap of 1e-4 per step. A radius
// change reaches every contact at once, so, unlike a wall servo, this one
// does not wait for a wave to cross the vessel. The stopping rule is the
// wall servo's: p within 10 % of sigma0 (Potyondy & Cundall's tolerance) and
// the force ratio below tol, checked every 50 steps, or 2000 steps in the
// band. Returns the product of the factors.
double scale_radii_to_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                             GenesisLog& log) {
  const double modulus = v.kn / kThickness;
  Progress progress("genesis: radius scaling", max_cycles);
  double factor = 1.0;
  long k = 0, settled = 0;
  for (; k < max_cycles; ++k) {
    v.step(alpha);
    progress.update(k);
    const double p = v.contact_stress();
    const bool within = std::abs(p - sigma0) <= 0.1 * sigma0;
    settled += within ? 1 : 0;
    if (k % 50 == 49 && within && (v.mean_force_ratio() < tol || settled > 2000)) break;
    const double f = 1.0 - std::clamp(0.5 * (p - sigma0) / modulus, -1e-4, 1e-4);
    for (auto& r : v.r) r *= f;
    factor *= f;
  }
  // a rock bonded at some other stress would be a different rock: stop
  if (k == max_cycles)
    throw SimulationError("genesis: radius scaling did not reach the isotropic stress in " +
                          std::to_string(max_cycles) + " steps (mean contact stress " +
                          std::to_string(v.contact_stress()) + " Pa, wanted " +
                          std::to_string(sigma0) + " Pa within 10 %)");
  log.steps.push_back({{"stage", "radius_scaling"}, {"cycles", k + 1},
                       {"radius_scale_factor", factor},
                       {"contact_stress_Pa", v.contact_stress()},
                       {"contact_stress_xx_Pa", v.contact_stress_xx()},
                       {"contact_stress_yy_Pa", v.contact_stress_yy()},
                       {"stress_xx_Pa", v.stress_xx()}, {"stress_yy_Pa", v.stress_yy()},
                       {"mean_force_ratio", v.mean_force_ratio()}});
  return factor;
}

namespace {

// Clearance of a disk centred at (px, py) among neighbours `nb` and inside
// the vessel: the largest radius it could have without overlap.
double clearance(const Vessel& v, const std::vector<std::uint32_t>& nb, double px, double py) {
  double c = std::min({px, v.width - px, py, v.height - py});
  for (auto j : nb) {
    const double dx = v.x[j] - px, dy = v.y[j] - py;
    // |(dx, dy)| >= max(|dx|, |dy|): a ball that bound puts beyond c cannot
    // lower the minimum, so its hypot is skipped and c is the same bits; the
    // margin, 1e-9 r, is far above hypot's rounding (1e-16 of the distance)
    if (std::max(std::abs(dx), std::abs(dy)) - v.r[j] > c + 1e-9 * v.r[j]) continue;
    c = std::min(c, std::hypot(dx, dy) - v.r[j]);
  }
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

// Largest disk of radius in [r_lo, r_hi] that touches three balls of `nb`
// and overlaps none: a vertex of the additively weighted Voronoi diagram of
// the cage (the point whose surface distance to three neighbours is equal),
// found by Newton's method from (px, py) for every triple of the 6 nearest
// neighbours. The compass search of cage_centre stalls on the ridge between
// two neighbours; this finds the third. Walls are not neighbours (the vessel
// goes away), but the centre must stay half a radius inside the vessel.
// Returns {x, y, rho}, rho = 0 if none.
constexpr double kWallInside = 0.5;  // centre at least half a radius inside the vessel
std::array<double, 3> touching_three(const Vessel& v, const std::vector<std::uint32_t>& nb,
                                     double px, double py, double r_lo, double r_hi) {
  std::vector<std::pair<double, std::uint32_t>> near;
  for (auto j : nb) near.push_back({std::hypot(v.x[j] - px, v.y[j] - py) - v.r[j], j});
  const std::size_t k = std::min<std::size_t>(10, near.size());
  std::partial_sort(near.begin(), near.begin() + k, near.end());
  std::array<double, 3> best{0.0, 0.0, 0.0};
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b)
      for (std::size_t c = b + 1; c < k; ++c) {
        const std::uint32_t id[3] = {near[a].second, near[b].second, near[c].second};
        double qx = px, qy = py;
        bool ok = false;
        for (int it = 0; it < 30; ++it) {
          double g[3] = {}, ux[3] = {}, uy[3] = {};
          bool on_a_centre = false;  // no direction from a ball's own centre
          for (int m = 0; m < 3; ++m) {
            const double dx = qx - v.x[id[m]], dy = qy - v.y[id[m]], d = std::hypot(dx, dy);
            if (d == 0.0) { on_a_centre = true; break; }
            g[m] = d - v.r[id[m]]; ux[m] = dx / d; uy[m] = dy / d;
          }
          if (on_a_centre) break;
          const double f1 = g[0] - g[1], f2 = g[0] - g[2];
          if (std::abs(f1) + std::abs(f2) < 1e-13) { ok = true; break; }
          const double a11 = ux[0] - ux[1], a12 = uy[0] - uy[1];
          const double a21 = ux[0] - ux[2], a22 = uy[0] - uy[2];
          const double det = a11 * a22 - a12 * a21;
          if (std::abs(det) < 1e-12) break;
          double sx = (f1 * a22 - f2 * a12) / det, sy = (a11 * f2 - a21 * f1) / det;
          const double step = std::hypot(sx, sy), lim = 0.25 * r_hi;
          if (step > lim) { sx *= lim / step; sy *= lim / step; }
          qx -= sx; qy -= sy;
        }
        if (!ok) continue;
        const double rho = std::hypot(qx - v.x[id[0]], qy - v.y[id[0]]) - v.r[id[0]];
        if (rho < r_lo || rho > r_hi || rho <= best[2]) continue;
        if (std::hypot(qx - px, qy - py) > r_hi) continue;  // stay in the cage
        if (std::min({qx, v.width - qx, qy, v.height - qy}) < kWallInside * rho) continue;
        double clear = kInf;  // no other ball may be closer than the three
        for (auto j : nb) clear = std::min(clear, std::hypot(v.x[j] - qx, v.y[j] - qy) - v.r[j]);
        if (clear < rho - 1e-12 * r_hi) continue;
        best = {qx, qy, rho};
      }
  return best;
}

}  // namespace

// Step 3: a floater (fewer than k = `min_contacts` ball-ball contacts) first
// goes to the vertex of its cage where a disk with radius rho in
// [r_lo, r_cap - u0] touches three balls (touching_three), and takes the
// radius rho + u0. Only where its cage has no such vertex, it moves
// to the centre of the largest empty circle of its cage and takes that
// circle's radius (precisely: the distance to its 3rd nearest neighbour's
// surface) plus u0 = 2 r_mean sigma0 t / kn, the typical overlap at
// sigma0, so that it touches 3 neighbours with contact forces
// of the size that sigma0 gives; no overlap may exceed u_cap = 1e-2 r_mean. Either way its radius is capped at r_cap, the top of
// the radius distribution (the vertex may be smaller than the ball, never below r_lo). A floater therefore fills its
// cage without pushing the cage apart, and the stress stays near sigma0.
// The floaters are filled one after the other, each seeing the ones filled
// before it, in up to 5 passes, and the assembly is not cycled afterwards:
// cycling would knock the filled floaters off their cage centres, where the
// u0 overlaps hold them, and they would float again. The bonds of step 4 then
// hold them where they are. Returns 1 (no radius factor of all balls).
double reduce_floaters(Vessel& v, int min_contacts, double r_lo, double r_cap, double sigma0, double tol,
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
  std::vector<std::uint32_t> nb;  // balls within 4 radii, ascending
  for (int round = 0; round < 5 && !list.empty() && min_contacts > 0; ++round) {
    std::size_t grown = 0;
    BoxCells cells(v, 4.0 * r_cap);
    for (auto i : list) {
      cells.near(v, i, nb);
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
      // the vertex touching three balls, if the cage has one in range:
      // radius rho + u0, so that the three contacts carry about sigma0
      const auto t = touching_three(v, nb, px, py, r_lo, r_cap - u0);
      if (t[2] > 0.0) {
        v.x[i] = t[0]; v.y[i] = t[1]; v.r[i] = t[2] + u0;
        v.vx[i] = v.vy[i] = 0.0;
        cells.moved(v, i);
        ++grown;
        continue;
      }
      if (r_new <= v.r[i]) continue;
      v.x[i] = px; v.y[i] = py; v.r[i] = r_new;
      v.vx[i] = v.vy[i] = 0.0;
      cells.moved(v, i);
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
