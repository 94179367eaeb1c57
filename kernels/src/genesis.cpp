// Genesis of the BPM, steps 1-5 (see genesis.hpp).
#include "bpm/genesis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bpm/neighbours.hpp"
#include "bpm/relax.hpp"
#include "genesis_vessel.hpp"

namespace bpm {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Mean of r^2 for r uniform in [a, b].
double mean_r2(double a, double b) { return (a * a + a * b + b * b) / 3.0; }

}  // namespace

GenesisParams GenesisParams::from_json(const json& j) {
  reject_unknown_keys(j, {"kind", "width_m", "height_m", "radius_min_m", "radius_max_m",
                          "porosity", "rho_ball_kg_m3", "kn_N_per_m", "ks_N_per_m", "friction",
                          "bond_normal_strength_N", "bond_shear_strength_N",
                          "isotropic_stress_Pa", "bond_gap_m", "floater_contacts",
                          "strip_depth_m", "equilibrium_ratio", "seed"},
                      "packing (bpm)");
  GenesisParams p;
  p.r_min = require_positive(j, "radius_min_m", 1.0);
  p.r_max = require_positive(j, "radius_max_m", 1.0);
  if (p.r_min > p.r_max)
    throw InputError("radius range is empty: 'radius_min_m' = " + num(p.r_min) +
                     " exceeds 'radius_max_m' = " + num(p.r_max) +
                     " (allowed: radius_min_m <= radius_max_m)");
  // A vessel must hold at least one of the largest disks across each side.
  p.width = require_number(j, "width_m", 2.0 * p.r_max, 100.0);
  p.height = require_number(j, "height_m", 2.0 * p.r_max, 100.0);
  // Below 1 - pi/(2 sqrt 3) = 9.31 % (equal disks, hexagonal) a random
  // assembly cannot get without large overlaps; above 50 % it does not jam.
  p.porosity = require_number(j, "porosity", 1.0 - kPi / (2.0 * std::sqrt(3.0)), 0.5);
  p.rho_ball = require_positive(j, "rho_ball_kg_m3", 1e5);
  p.kn = require_positive(j, "kn_N_per_m", 1e15);
  p.ks = require_number(j, "ks_N_per_m", 0.0, 1e15);
  p.friction = require_number(j, "friction", 0.0, 10.0);
  p.bond_normal_strength = require_number(j, "bond_normal_strength_N", 0.0);
  p.bond_shear_strength = require_number(j, "bond_shear_strength_N", 0.0);
  p.isotropic_stress = require_positive(j, "isotropic_stress_Pa", 1e9);
  p.bond_gap = require_number(j, "bond_gap_m", 0.0, p.r_min);
  p.floater_contacts = static_cast<int>(require_integer(j, "floater_contacts", 0, 6));
  p.strip_depth = require_positive(j, "strip_depth_m", 0.5 * std::min(p.width, p.height));
  p.equilibrium_ratio = require_positive(j, "equilibrium_ratio", 0.1);
  p.seed = static_cast<std::uint64_t>(require_integer(j, "seed", 0, (1LL << 53)));
  const std::size_t n = p.particle_count();
  if (n < 2 || n > 5'000'000)
    throw InputError("the vessel " + num(p.width) + " m x " + num(p.height) + " m holds " +
                     std::to_string(n) + " disks at porosity " + num(p.porosity) +
                     " (allowed: 2 to 5000000 disks)");
  return p;
}

std::size_t GenesisParams::particle_count() const {
  return static_cast<std::size_t>(
      std::llround((1.0 - porosity) * width * height / (kPi * mean_r2(r_min, r_max))));
}

namespace {

// Step 1a: draw radii, place the disks at half size at random without overlap.
detail::Vessel place(const GenesisParams& p) {
  Rng rng(p.seed);
  const std::size_t n = p.particle_count();
  detail::Vessel v(p.width, p.height, p.kn);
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
                       " without overlap at half size; 'porosity' = " + num(p.porosity) +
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
  for (std::size_t k = 0; k < m.contacts.size(); ++k)
    if (m.contacts.bonded[k]) {
      const auto a = root(m.contacts.i[k]), b = root(m.contacts.j[k]);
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
  log.vessel_area_factor = detail::install_isotropic_stress(v, p.isotropic_stress, kVesselRatio,
                                                            kAlpha, kMaxCycles, log);
  log.vessel_width = v.width;
  log.vessel_height = v.height;
  detail::reduce_floaters(v, p.floater_contacts, p.r_min, p.r_max, p.isotropic_stress, kVesselRatio,
                          kAlpha, kMaxCycles, log);

  // Step 4: the model, every pair with gap below the tolerance bonded.
  Model m;
  m.laws.push_back(LinearBondedLaw{{p.kn, p.ks, p.friction, p.bond_normal_strength,
                                    p.bond_shear_strength}});
  for (std::size_t i = 0; i < v.size(); ++i) m.particles.add(v.x[i], v.y[i], v.r[i], p.rho_ball);
  for (const auto& [i, j] : find_pairs(m.particles, p.bond_gap)) m.contacts.push(i, j, 0.0, 1, 0);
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
    rs.max_steps = kMaxCycles;
    const auto r = relax(s, rs, "genesis: release");
    log.steps.push_back({{"stage", "release"}, {"cycles", r.steps},
                         {"mean_force_ratio", r.ratio}, {"converged", r.converged}});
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
            {"width_m", p.width},
            {"height_m", p.height},
            {"radius_min_m", p.r_min},
            {"radius_max_m", p.r_max},
            {"target_porosity", p.porosity},
            {"rho_ball_kg_m3", p.rho_ball},
            {"kn_N_per_m", p.kn},
            {"ks_N_per_m", p.ks},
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
  m.meta["genesis"] = {{"stages", log.steps}, {"vessel_area_factor", log.vessel_area_factor},
                       {"vessel_width_m", log.vessel_width}, {"vessel_height_m", log.vessel_height},
                       {"floaters_before", log.floaters_before},
                       {"floaters_after", log.floaters_after},
                       {"floaters_grown", log.floaters_grown},
                       {"balls_deleted_unbonded", log.balls_deleted}};
  if (log_out) *log_out = log;
  return m;
}

}  // namespace bpm
