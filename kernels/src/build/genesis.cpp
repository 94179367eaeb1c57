// Genesis of the BPM, steps 1-5 (see genesis.hpp and docs/genesis.md).
#include "bpm/build/genesis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bpm/core/neighbours.hpp"
#include "bpm/scenarios/relax.hpp"
#include "genesis_vessel.hpp"

namespace bpm {

namespace {

// Step 1a: draw radii, place the disks at half size at random without overlap.
detail::Vessel place(const GenesisParams& p) {
  Rng rng(p.seed);
  const std::size_t n = p.particle_count();
  detail::Vessel v(p.width, p.height, p.rock.kn);
  std::vector<double> radius(n);
  for (auto& r : radius) r = rng.uniform(p.r_min, p.r_max);
  // a grid of cells one half-size diameter wide holds the placed disks
  const double cell = p.r_max;
  const int nx = std::max(1, static_cast<int>(p.width / cell));
  const int ny = std::max(1, static_cast<int>(p.height / cell));
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx) * ny);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = 0.5 * radius[k];
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      const double x = rng.uniform(r, p.width - r), y = rng.uniform(r, p.height - r);
      const int cx = std::min(nx - 1, static_cast<int>(x / cell));
      const int cy = std::min(ny - 1, static_cast<int>(y / cell));
      bool free = true;
      for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1) && free; ++gy)
        for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1) && free; ++gx)
          for (auto q : grid[static_cast<std::size_t>(gy) * nx + gx])
            if (std::hypot(v.x[q] - x, v.y[q] - y) < v.r[q] + r) { free = false; break; }
      if (!free) continue;
      grid[static_cast<std::size_t>(cy) * nx + cx].push_back(static_cast<std::uint32_t>(v.size()));
      v.x.push_back(x); v.y.push_back(y); v.r.push_back(r);
      placed = true;
    }
    if (!placed)
      throw InputError("could not place disk " + std::to_string(k) + " of " + std::to_string(n) +
                       " without overlap at half size; '" +
                       (p.method == GenesisMethod::radius_scaling ? "initial_porosity" : "porosity") +
                       "' = " + number_text(p.porosity) +
                       " is too low for this vessel");
  }
  v.vx.assign(n, 0.0); v.vy.assign(n, 0.0); v.fx.assign(n, 0.0); v.fy.assign(n, 0.0);
  // final radii are restored by the growth of step 1b
  for (std::size_t k = 0; k < n; ++k) v.r[k] = radius[k];
  return v;
}

void log_stage(GenesisLog& log, const char* name, long cycles, const detail::Vessel& v) {
  log.steps.push_back({{"stage", name}, {"cycles", cycles},
                       {"mean_force_ratio", v.mean_force_ratio()},
                       {"stress_xx_Pa", v.stress_xx()}, {"stress_yy_Pa", v.stress_yy()}});
}

constexpr double kAlpha = 0.7;       // local damping of the vessel stages
constexpr long kGrowSteps = 4000;    // steps over which radii grow from half to full size
constexpr long kMaxCycles = 200000;  // cap of any one equilibrium stage
// Equilibrium of the vessel stages. A frictionless assembly at a low stress
// sits just above jamming, where it keeps creeping and a strict ratio takes
// 1e5+ cycles; the bonded release of step 5 then meets the strict ratio.
constexpr double kVesselRatio = 1e-2;

// Keeps the largest cluster of balls connected by bonds; returns how many
// balls were deleted.
std::size_t delete_unbonded(Model& m) {
  const std::size_t n = m.particles.size();
  std::vector<std::uint32_t> parent(n);
  for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
  auto root = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const auto& c = m.contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bonded[k]) {
      const auto a = root(c.i[k]), b = root(c.j[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::size_t> size(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) ++size[root(i)];
  const auto big = static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<char> keep(n);
  std::size_t gone = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    keep[i] = root(i) == big;
    gone += keep[i] ? 0 : 1;
  }
  if (gone) remove_particles(m, keep);
  return gone;
}

}  // namespace

// Steps 1b-4 on the vessel; defined in genesis_stages.cpp.
namespace detail {
void grow_to_full_size(Vessel& v, const std::vector<double>& full, long steps, double alpha);
double install_isotropic_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                                GenesisLog& log);
double scale_radii_to_stress(Vessel& v, double sigma0, double tol, double alpha, long max_cycles,
                             GenesisLog& log);
double reduce_floaters(Vessel& v, int min_contacts, double r_lo, double r_cap, double sigma0, double tol,
                       double alpha, long max_cycles, GenesisLog& log);
}  // namespace detail

Model build_bpm(const GenesisParams& p, GenesisLog* log_out, bool progress) {
  (void)progress;
  const auto t0 = std::chrono::steady_clock::now();
  GenesisLog log;
  detail::Vessel v = place(p);
  const std::vector<double> full = v.r;
  for (auto& r : v.r) r *= 0.5;
  detail::grow_to_full_size(v, full, kGrowSteps, kAlpha);
  const long c1 = v.cycle(kMaxCycles, kVesselRatio, kAlpha, "genesis: compact");
  log_stage(log, "compact", kGrowSteps + c1, v);
  // Step 2: sigma0 by one common radius factor inside the fixed vessel, or
  // (vessel_servo) by moving the walls with the radii as drawn.
  if (p.method == GenesisMethod::radius_scaling)
    log.radius_scale_factor = detail::scale_radii_to_stress(v, p.isotropic_stress, kVesselRatio,
                                                            kAlpha, kMaxCycles, log);
  else
    log.vessel_area_factor = detail::install_isotropic_stress(v, p.isotropic_stress, kVesselRatio,
                                                              kAlpha, kMaxCycles, log);
  log.vessel_width = v.width;
  log.vessel_height = v.height;
  // a filled floater takes a radius of the distribution as it now is
  const double r_lo = log.radius_scale_factor * p.r_min, r_hi = log.radius_scale_factor * p.r_max;
  detail::reduce_floaters(v, p.floater_contacts, r_lo, r_hi, p.isotropic_stress, kVesselRatio,
                          kAlpha, kMaxCycles, log);

  // Step 4: the model, every pair with gap below the tolerance bonded.
  Model m;
  m.laws.push_back(LinearBondedLaw{p.rock});
  for (std::size_t i = 0; i < v.size(); ++i) m.particles.add(v.x[i], v.y[i], v.r[i], p.rho_ball);
  for (const auto& [i, j] : find_pairs(m.particles, p.bond_gap)) m.edit_contacts().push(i, j, 0.0, 1, 0);
  // Step 4b: only the largest bonded cluster is rock. A ball with no bond (a
  // floater the growth could not fill) or a small cluster bonded only to
  // itself would be pushed out by the release and ruin the bounding box and
  // the strips: it is deleted, and the count reported.
  log.balls_deleted = delete_unbonded(m);
  spatial_sort(m);

  // Step 5: remove the vessel and relax.
  {
    Stepper s(m, static_step_settings(kAlpha), BoundarySet{});
    RelaxSettings rs;
    rs.ratio = p.equilibrium_ratio;
    rs.solver = p.static_solver;
    rs.max_steps = kMaxCycles;
    const auto r = relax(s, rs, "genesis: release");
    log.steps.push_back({{"stage", "release"}, {"cycles", r.steps},
                         {"mean_force_ratio", r.ratio}, {"converged", r.converged}});
    if (!r.converged)  // the wave tests need the rock at rest
      throw SimulationError("genesis: the release did not reach the force ratio " +
                            number_text(rs.ratio) + " in " + std::to_string(r.steps) +
                            " steps (ratio " + number_text(r.ratio) + ")");
  }
  m.particles.restore_physical_inertia();
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    m.particles.vx[i] = m.particles.vy[i] = m.particles.omega[i] = 0.0;
  }
  const auto depths = assign_bpm_strips(m, p.strip_depth);
  const double disk_area = [&] {
    double a = 0.0;
    for (double r : m.particles.radius) a += kPi * r * r;
    return a;
  }();
  m.meta = {{"kind", "bpm"},
            {"genesis_method", genesis_method_name(p.method)},
            {"width_m", p.width},
            {"height_m", p.height},
            {"radius_min_m", p.r_min},
            {"radius_max_m", p.r_max},
            {"radius_scale_factor", log.radius_scale_factor},
            {p.method == GenesisMethod::radius_scaling ? "initial_porosity" : "target_porosity",
             p.porosity},
            {"rho_ball_kg_m3", p.rho_ball},
            {"kn_N_per_m", p.rock.kn},
            {"ks_N_per_m", p.rock.ks},
            {"isotropic_stress_Pa", p.isotropic_stress},
            {"bond_gap_m", p.bond_gap},
            {"seed", p.seed},
            {"vessel_final_width_m", v.width},
            {"vessel_final_height_m", v.height},
            {"strip_depth_m", {{"bottom", depths[0]}, {"top", depths[1]},
                               {"left", depths[2]}, {"right", depths[3]}}},
            // continuum density over the vessel: what a continuum would weigh
            {"rho_continuum_kg_m3", p.rho_ball * disk_area / (p.width * p.height)}};
  log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.meta["genesis"] = {{"stages", log.steps}, {"radius_scale_factor", log.radius_scale_factor},
                       {"vessel_area_factor", log.vessel_area_factor},
                       {"vessel_width_m", log.vessel_width}, {"vessel_height_m", log.vessel_height},
                       {"floaters_before", log.floaters_before},
                       {"floaters_after", log.floaters_after},
                       {"floaters_grown", log.floaters_grown},
                       {"balls_deleted_unbonded", log.balls_deleted}};
  if (log_out) *log_out = log;
  return m;
}

}  // namespace bpm
