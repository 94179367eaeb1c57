#include "bpm/build/lattice.hpp"

#include <cmath>

#include "bpm/core/neighbours.hpp"

namespace bpm {

namespace {

// A periodic lattice repeats every W, so W must hold a whole number n of
// diameters; four at least, so that the neighbour search sees three
// distinct cells across it (neighbours.hpp).
void check_periodic_width(const LatticeParams& p) {
  const double d = 2.0 * p.radius, n = std::round(p.width / d);
  if (n >= 4.0 && std::abs(p.width - n * d) <= 1e-9 * p.width) return;
  const double lo = std::max(4.0, std::floor(p.width / d)), hi = std::max(lo + 1.0, std::ceil(p.width / d));
  throw ParamError("parameter 'width_m' = " + number_text(p.width) +
                   " is not a whole number of disk diameters, which 'periodic_x' needs: "
                   "width_m = n * 2 radius_m with n >= 4, e.g. " + number_text(lo * d) + " or " +
                   number_text(hi * d));
}

// The centres of row k: n disks per row when periodic (the odd rows of the
// hexagonal lattice start at x = 0, their first disk across the seam), else
// as many as fit inside the width.
void add_row(Particles& p, const LatticeParams& lp, int k, double row) {
  const double r = lp.radius;
  const bool odd_hex = lp.kind == "hexagonal" && k % 2 == 1;
  double x0 = odd_hex ? 2.0 * r : r;
  int cols = static_cast<int>(std::floor((lp.width - x0 - r) / (2.0 * r) + 1e-9)) + 1;
  if (lp.periodic_x) {
    x0 = odd_hex ? 0.0 : r;
    cols = static_cast<int>(std::round(lp.width / (2.0 * r)));
  }
  for (int i = 0; i < cols; ++i) p.add(x0 + 2.0 * r * i, r + row * k, r, lp.rho_ball);
}

}  // namespace

LatticeParams LatticeParams::from_json(const json& j) {
  reject_unknown_keys(j,
                      keys_and({"kind", "width_m", "height_m", "radius_m", "rho_ball_kg_m3",
                                "strip_depth_m", "periodic_x"},
                               LinearBondedLaw::Params::kKeys),
                      "packing");
  LatticeParams p;
  p.kind = require_string(j, "kind");
  if (p.kind != "rectangular" && p.kind != "hexagonal")
    throw ParamError("parameter 'kind' = \"" + p.kind +
                     "\" is not one of rectangular, hexagonal");
  p.radius = require_positive(j, "radius_m", 1.0);
  p.width = require_number(j, "width_m", 2.0 * p.radius, 100.0);
  p.height = require_number(j, "height_m", 2.0 * p.radius, 100.0);
  p.rock = LinearBondedLaw::Params::from_json(j);
  p.rho_ball = require_positive(j, "rho_ball_kg_m3", 1e5);
  // deeper than half the specimen, the top and bottom strips would share balls
  p.strip_depth = require_positive(j, "strip_depth_m", 0.5 * std::min(p.width, p.height));
  // the disks a row times the rows (rows 2r or sqrt(3) r apart), as genesis caps its vessel
  const double rows = p.height / ((p.kind == "hexagonal" ? std::sqrt(3.0) : 2.0) * p.radius) + 1;
  const double disks = (p.width / (2.0 * p.radius) + 1) * rows;
  if (disks > 5e6)
    throw ParamError("the lattice " + number_text(p.width) + " m x " + number_text(p.height) +
                     " m of radius " + number_text(p.radius) + " m holds about " +
                     number_text(std::round(disks)) + " disks (allowed: at most 5000000)");
  p.periodic_x = optional_bool(j, "periodic_x", false);
  if (p.periodic_x) check_periodic_width(p);
  return p;
}

Model build_lattice(const LatticeParams& lp) {
  if (lp.periodic_x) check_periodic_width(lp);
  Model m;
  m.laws.push_back(LinearBondedLaw{lp.rock});
  if (lp.periodic_x) m.periodic_x = {0.0, lp.width};
  auto& p = m.particles;
  const double r = lp.radius;
  const bool hex = lp.kind == "hexagonal";
  const double row = hex ? std::sqrt(3.0) * r : 2.0 * r;  // m between row centres
  const int rows = static_cast<int>(std::floor((lp.height - 2.0 * r) / row + 1e-9)) + 1;
  for (int k = 0; k < rows; ++k) add_row(p, lp, k, row);
  // Every pair touching (to round-off) is bonded, across the seam too.
  for (const auto& [i, j, image] : find_pairs(p, 1e-6 * r, m.periodic_x))
    m.edit_contacts().push(i, j, 0.0, 1, 0, image);
  assign_strips(m, lp.strip_depth);
  // Row by row of the lattice: the step loop then finds the same contacts
  // in the same slots for nearly every octet of balls (band_layout.hpp).
  // Cells a row high hold one row each (the first centre sits r above the
  // edge, 0.58 or 0.5 of a row) and at most one ball of it (row <= 2r).
  spatial_sort(m, row);
  m.meta = {{"kind", lp.kind},
            {"width_m", lp.width},
            {"height_m", lp.height},
            {"radius_m", r},
            {"rho_ball_kg_m3", lp.rho_ball},
            {"strip_depth_m", lp.strip_depth},
            // disk area fraction of the infinite lattice: pi/4 or pi/(2 sqrt 3)
            {"rho_continuum_kg_m3",
             lp.rho_ball * (hex ? kPi / (2.0 * std::sqrt(3.0)) : kPi / 4.0)},
            {"c_p_analytic_m_s", lattice_cp(lp.kind, lp.rock.kn, lp.rock.ks, lp.rho_ball)},
            {"c_s_analytic_m_s", lattice_cs(lp.kind, lp.rock.kn, lp.rock.ks, lp.rho_ball)}};
  if (lp.periodic_x) m.meta["periodic_x"] = true;  // other models keep their bytes
  return m;
}

void assign_strips(Model& m, double depth) {
  auto& p = m.particles;
  const Box b = bounding_box(p);
  const GroupMask bottom = m.groups.add("bottom"), top = m.groups.add("top");
  const GroupMask left = m.groups.add("left"), right = m.groups.add("right");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    if (p.y[i] - r - b.ymin < depth) p.groups[i] |= bottom;
    if (b.ymax - (p.y[i] + r) < depth) p.groups[i] |= top;
    if (m.periodic_x.on()) continue;  // no sides
    if (p.x[i] - r - b.xmin < depth) p.groups[i] |= left;
    if (b.xmax - (p.x[i] + r) < depth) p.groups[i] |= right;
  }
}

double lattice_cp(const std::string& kind, double kn, double ks, double rho) {
  return kind == "rectangular" ? std::sqrt(4.0 * kn / (kPi * rho))
                               : std::sqrt((9.0 * kn + 3.0 * ks) / (2.0 * kPi * rho));
}

double lattice_cs(const std::string& kind, double kn, double ks, double rho) {
  return kind == "rectangular" ? std::sqrt(4.0 * ks / (kPi * rho))
                               : std::sqrt(3.0 * (kn + ks) / (2.0 * kPi * rho));
}

json packing_report(const Model& m) {
  const auto& p = m.particles;
  const Box b = bounding_box(p);
  double disk_area = 0.0;
  for (double r : p.radius) disk_area += kPi * r * r;
  const double box_area = b.width() * b.height();
  const double porosity = 1.0 - disk_area / box_area;
  // lattices carry the continuum density of the infinite packing in meta
  const double rho_c = m.meta.contains("rho_continuum_kg_m3")
                           ? m.meta["rho_continuum_kg_m3"].get<double>()
                           : m.total_mass() / (box_area * kThickness);
  std::size_t bonds = 0;
  for (auto bd : m.contacts().bonded) bonds += bd;
  json strips = json::object();
  for (const auto& g : m.groups.names) strips[g] = m.members(g).size();
  json r = m.meta;
  r["n_particles"] = p.size();
  r["n_contacts"] = m.contacts().size();
  r["n_bonds"] = bonds;
  r["porosity"] = porosity;
  r["porosity_definition"] = "1 - (sum of disk areas) / (bounding-box area)";
  r["rho_continuum_kg_m3"] = rho_c;
  r["mean_radius_m"] = m.mean_radius();
  r["coordination_number"] = p.size() ? 2.0 * bonds / static_cast<double>(p.size()) : 0.0;
  r["strip_sizes"] = strips;
  r["bounding_box_m"] = {b.xmin, b.xmax, b.ymin, b.ymax};
  r["metrics"] = json::array({
      {{"name", "n_particles"}, {"value", p.size()}, {"unit", "1"}},
      {{"name", "porosity"}, {"value", porosity}, {"unit", "1"}},
      {{"name", "rho_continuum"}, {"value", rho_c}, {"unit", "kg/m^3"}},
      {{"name", "coordination_number"}, {"value", r["coordination_number"]}, {"unit", "1"}},
  });
  if (m.meta.contains("c_p_analytic_m_s"))
    r["metrics"].push_back(
        {{"name", "c_p_analytic"}, {"value", m.meta["c_p_analytic_m_s"]}, {"unit", "m/s"}});
  return r;
}

}  // namespace bpm
