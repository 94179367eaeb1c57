// Parameters of the BPM genesis (see genesis.hpp and docs/genesis.md).
#include <cmath>

#include "bpm/build/genesis.hpp"
#include "bpm/scenarios/relax.hpp"

namespace bpm {

namespace {

// Mean of r^2 for r uniform in [a, b].
double mean_r2(double a, double b) { return (a * a + a * b + b * b) / 3.0; }

GenesisMethod method_of(const json& j) {
  const auto name = require_string(j, "genesis");
  if (name == "radius_scaling") return GenesisMethod::radius_scaling;
  if (name == "vessel_servo") return GenesisMethod::vessel_servo;
  throw ParamError("'genesis' = \"" + name + "\" (allowed: \"radius_scaling\", \"vessel_servo\")");
}

// Each method sets N from its own porosity key; the other one is refused,
// so that a key the run would not use is never silently ignored.
double porosity_of(const json& j, GenesisMethod method) {
  const bool scaling = method == GenesisMethod::radius_scaling;
  const char* used = scaling ? "initial_porosity" : "porosity";
  const char* other = scaling ? "porosity" : "initial_porosity";
  if (j.contains(other))
    throw ParamError(std::string("'") + other + "' is not a key of genesis \"" +
                     (scaling ? "radius_scaling" : "vessel_servo") + "\" (it uses '" + used + "')");
  // radius_scaling: n0 counts overlaps, so it may lie below the densest
  // packing; at 0.02 the grown disks overlap by about 8 % of a radius, the
  // most the vessel stage's contact search is sized for. vessel_servo:
  // below 1 - pi/(2 sqrt 3) = 9.31 % (equal disks, hexagonal) a random
  // assembly cannot get without large overlaps. Above 50 % neither jams.
  const double lo = scaling ? 0.02 : 1.0 - kPi / (2.0 * std::sqrt(3.0));
  return require_number(j, used, lo, 0.5);
}

}  // namespace

GenesisParams GenesisParams::from_json(const json& j) {
  reject_unknown_keys(j,
                      keys_and({"kind", "genesis", "width_m", "height_m", "radius_min_m",
                                "radius_max_m", "porosity", "initial_porosity", "rho_ball_kg_m3",
                                "isotropic_stress_Pa", "bond_gap_m", "floater_contacts",
                                "strip_depth_m", "equilibrium_ratio", "static_solver", "seed"},
                               LinearBondedLaw::Params::kKeys),
                      "packing (bpm)");
  GenesisParams p;
  p.method = method_of(j);
  p.r_min = require_positive(j, "radius_min_m", 1.0);
  p.r_max = require_positive(j, "radius_max_m", 1.0);
  if (p.r_min > p.r_max)
    throw ParamError("radius range is empty: 'radius_min_m' = " + number_text(p.r_min) +
                     " exceeds 'radius_max_m' = " + number_text(p.r_max) +
                     " (allowed: radius_min_m <= radius_max_m)");
  // A vessel must hold at least one of the largest disks across each side.
  p.width = require_number(j, "width_m", 2.0 * p.r_max, 100.0);
  p.height = require_number(j, "height_m", 2.0 * p.r_max, 100.0);
  p.porosity = porosity_of(j, p.method);
  p.rho_ball = require_positive(j, "rho_ball_kg_m3", 1e5);
  p.rock = LinearBondedLaw::Params::from_json(j);
  p.isotropic_stress = require_positive(j, "isotropic_stress_Pa", 1e9);
  p.bond_gap = require_number(j, "bond_gap_m", 0.0, p.r_min);
  p.floater_contacts = static_cast<int>(require_integer(j, "floater_contacts", 0, 6));
  p.strip_depth = require_positive(j, "strip_depth_m", 0.5 * std::min(p.width, p.height));
  p.equilibrium_ratio = require_positive(j, "equilibrium_ratio", 0.1);
  p.static_solver = static_solver_from_json(j, p.static_solver);
  p.seed = static_cast<std::uint64_t>(require_integer(j, "seed", 0, (1LL << 53)));
  const std::size_t n = p.particle_count();
  if (n < 2 || n > 5'000'000)
    throw ParamError("the vessel " + number_text(p.width) + " m x " + number_text(p.height) + " m holds " +
                     std::to_string(n) + " disks at porosity " + number_text(p.porosity) +
                     " (allowed: 2 to 5000000 disks)");
  return p;
}

std::size_t GenesisParams::particle_count() const {
  return static_cast<std::size_t>(
      std::llround((1.0 - porosity) * width * height / (kPi * mean_r2(r_min, r_max))));
}

const char* genesis_method_name(GenesisMethod m) {
  return m == GenesisMethod::radius_scaling ? "radius_scaling" : "vessel_servo";
}

}  // namespace bpm
