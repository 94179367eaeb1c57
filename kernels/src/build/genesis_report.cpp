// Boundary strips, stress measure and packing report of the BPM.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bpm/core/boundary.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/build/genesis.hpp"
#include "bpm/build/lattice.hpp"

namespace bpm {

namespace {

// Largest edge gap of the balls exposed to one side. `along` is the
// coordinate along the side, `out` the outward coordinate (sign folded in),
// `edge` the side's position in `out`. The side is cut into bins a quarter
// of the smallest radius wide; in each bin the ball reaching furthest out is
// the exposed one. Bins closer than the largest radius to the ends are
// left out: there only a ball of the neighbouring side reaches, tangentially.
double exposed_gap(const std::vector<double>& along, const std::vector<double>& out,
                   const std::vector<double>& r, double lo, double hi, double edge) {
  double r_min = kInf;
  for (double ri : r) r_min = std::min(r_min, ri);
  const double bin = 0.25 * r_min;
  const auto nb = static_cast<std::size_t>(std::ceil((hi - lo) / bin)) + 1;
  std::vector<double> reach(nb, -kInf);
  std::vector<std::size_t> who(nb, 0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto b0 = static_cast<std::size_t>(std::max(0.0, std::ceil((along[i] - r[i] - lo) / bin)));
    for (std::size_t b = b0; b < nb; ++b) {
      const double c = lo + b * bin - along[i];
      if (c > r[i]) break;
      const double h = out[i] + std::sqrt(std::max(0.0, r[i] * r[i] - c * c));
      if (h > reach[b]) { reach[b] = h; who[b] = i; }
    }
  }
  // a ball of the neighbouring side may stick out of that side by up to half
  // its radius (genesis step 3), so the ends left out are one largest radius
  double r_max = 0.0;
  for (double ri : r) r_max = std::max(r_max, ri);
  const double end = std::max(0.5 * r_min, r_max);
  double gap = 0.0;
  for (std::size_t b = 0; b < nb; ++b)
    if (reach[b] > -kInf && lo + b * bin > lo + end && lo + b * bin < hi - end) gap = std::max(gap, edge - (out[who[b]] + r[who[b]]));
  return gap;
}

std::vector<double> negated(const std::vector<double>& v) {
  std::vector<double> o(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) o[i] = -v[i];
  return o;
}

}  // namespace

std::vector<double> assign_bpm_strips(Model& m, double min_depth) {
  auto& p = m.particles;
  const Box b = bounding_box(p);
  // a hair beyond the deepest exposed ball, so that it is inside its strip
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double cap = std::max(min_depth, 4.0 * r_max);
  auto depth = [&](double g) {
    const double want = std::max(min_depth, g * (1.0 + 1e-9) + 1e-12);
    if (want > cap)
      std::fprintf(stderr, "strips: a side wants a %.3g mm deep strip (an exposed ball that far in); capped at %.3g mm\n",
                   want * 1e3, cap * 1e3);
    return std::min(cap, want);
  };
  const std::vector<double> d = {
      depth(exposed_gap(p.x, negated(p.y), p.radius, b.xmin, b.xmax, -b.ymin)),
      depth(exposed_gap(p.x, p.y, p.radius, b.xmin, b.xmax, b.ymax)),
      depth(exposed_gap(p.y, negated(p.x), p.radius, b.ymin, b.ymax, -b.xmin)),
      depth(exposed_gap(p.y, p.x, p.radius, b.ymin, b.ymax, b.xmax))};
  const GroupMask g[4] = {m.groups.add("bottom"), m.groups.add("top"), m.groups.add("left"),
                          m.groups.add("right")};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    if (p.y[i] - r - b.ymin < d[0]) p.groups[i] |= g[0];
    if (b.ymax - (p.y[i] + r) < d[1]) p.groups[i] |= g[1];
    if (p.x[i] - r - b.xmin < d[2]) p.groups[i] |= g[2];
    if (b.xmax - (p.x[i] + r) < d[3]) p.groups[i] |= g[3];
  }
  return d;
}

// Sum of f (x) d over the rock contacts whose branch midpoint lies in `w`.
static std::vector<double> stress_in(const Model& m, const Box& w) {
  const auto& p = m.particles;
  const auto& c = m.contacts();
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const auto k : step_contact_order(m)) {  // the step's order of the sums
    const auto* law = std::get_if<LinearBondedLaw>(&m.laws[c.law[k]]);
    if (!law) continue;
    const auto i = c.i[k], j = c.j[k];
    const double mx = 0.5 * (p.x[i] + p.x[j]), my = 0.5 * (p.y[i] + p.y[j]);
    if (mx < w.xmin || mx > w.xmax || my < w.ymin || my > w.ymax) continue;
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dist = std::hypot(dx, dy);
    const double u = p.radius[i] + p.radius[j] - dist;
    if (u <= 0.0 && !c.bonded[k]) continue;
    const double nx = dx / dist, ny = dy / dist, fn = law->p.kn * u, fs = c.shear_force[k];
    // force on j: fn along n, and the opposite of i's shear force along t = (-ny, nx)
    const double fx = fn * nx + fs * ny, fy = fn * ny - fs * nx;
    sxx += fx * dx;
    syy += fy * dy;
    sxy += 0.5 * (fx * dy + fy * dx);
  }
  const double a = w.width() * w.height() * kThickness;
  return {sxx / a, syy / a, sxy / a};
}

std::vector<double> average_stress(const Model& m) {
  return stress_in(m, bounding_box(m.particles));
}

json bpm_packing_report(const Model& m, const GenesisLog& log) {
  json r = packing_report(m);
  const auto& p = m.particles;
  const std::size_t n = p.size();
  // radius_scaling multiplied every nominal radius by one factor (step 2):
  // the range the radii should now fill is the nominal one times it
  const double scale = m.meta.value("radius_scale_factor", 1.0);
  const double r_lo = scale * m.meta.at("radius_min_m").get<double>();
  const double r_hi = scale * m.meta.at("radius_max_m").get<double>();
  r["genesis_method"] = m.meta.value("genesis_method", "vessel_servo");
  r["radius_scale_factor"] = scale;
  r["radius_range_scaled_m"] = {r_lo, r_hi};
  // radius histogram: 10 bins over the scaled range, and what falls outside
  constexpr int kBins = 10;
  std::vector<std::size_t> counts(kBins, 0);
  std::size_t below = 0, above = 0;
  double rmin = kInf, rmax = 0.0;
  for (double ri : p.radius) {
    rmin = std::min(rmin, ri);
    rmax = std::max(rmax, ri);
    if (ri < r_lo) { ++below; continue; }
    if (ri > r_hi) { ++above; continue; }
    counts[std::min(kBins - 1, static_cast<int>((ri - r_lo) / (r_hi - r_lo) * kBins))]++;
  }
  std::vector<double> edges;
  for (int k = 0; k <= kBins; ++k) edges.push_back(r_lo + (r_hi - r_lo) * k / kBins);
  r["radius_histogram"] = {{"edges_m", edges}, {"counts", counts}, {"below_range", below},
                           {"above_range", above}, {"min_m", rmin}, {"max_m", rmax}};
  // floaters: balls with fewer than 3 bonds
  std::vector<int> bonds(n, 0);
  const auto& c = m.contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bonded[k]) { ++bonds[c.i[k]]; ++bonds[c.j[k]]; }
  const auto floaters = static_cast<std::size_t>(
      std::count_if(bonds.begin(), bonds.end(), [](int b) { return b < 3; }));
  const double floater_fraction = n ? static_cast<double>(floaters) / n : 0.0;
  r["floaters"] = floaters;
  r["floater_fraction"] = floater_fraction;
  r["floater_definition"] = "balls with fewer than 3 bonds";
  // residual stress: whole specimen (zero for a free body in equilibrium)
  // and the central window of half the width and half the height
  const Box b = bounding_box(p);
  const Box centre{b.xmin + 0.25 * b.width(), b.xmax - 0.25 * b.width(),
                   b.ymin + 0.25 * b.height(), b.ymax - 0.25 * b.height()};
  const auto s_all = average_stress(m), s_mid = stress_in(m, centre);
  r["residual_stress_Pa"] = {{"whole", {{"xx", s_all[0]}, {"yy", s_all[1]}, {"xy", s_all[2]}}},
                             {"centre", {{"xx", s_mid[0]}, {"yy", s_mid[1]}, {"xy", s_mid[2]}}},
                             {"definition", "(1/A) sum_c f_c (x) d_c over contacts, compression positive"}};
  // the vessel after the wall servo of step 2 (the nominal W H before it)
  const double vessel = m.meta.contains("vessel_final_width_m")
                            ? m.meta.at("vessel_final_width_m").get<double>() *
                                  m.meta.at("vessel_final_height_m").get<double>()
                            : m.meta.at("width_m").get<double>() * m.meta.at("height_m").get<double>();
  double disk_area = 0.0;
  for (double ri : p.radius) disk_area += kPi * ri * ri;
  r["vessel_width_m"] = m.meta.value("vessel_final_width_m", m.meta.at("width_m").get<double>());
  r["vessel_height_m"] = m.meta.value("vessel_final_height_m", m.meta.at("height_m").get<double>());
  r["porosity_vessel"] = 1.0 - disk_area / vessel;
  r["porosity_vessel_definition"] =
      "1 - (sum of disk areas) / (vessel area at the end of step 2: W H unless a wall servo moved it)";
  // away from the walls' looser first layers: the window 5 mm in from every side
  const double inset = 5e-3;
  const Box inner{b.xmin + inset, b.xmax - inset, b.ymin + inset, b.ymax - inset};
  double inner_disks = 0.0;
  for (std::size_t i = 0; i < n; ++i) inner_disks += disk_area_in(inner, p.x[i], p.y[i], p.radius[i]);
  r["porosity_interior"] = 1.0 - inner_disks / (inner.width() * inner.height());
  r["porosity_interior_definition"] =
      "1 - (disk area inside the bounding box inset by 5 mm on every side) / (its area)";
  r["balls_deleted_unbonded"] = m.meta.contains("genesis")
                                    ? m.meta["genesis"].value("balls_deleted_unbonded", 0)
                                    : 0;
  json bf = json::object();
  for (const char* g : {"bottom", "top", "left", "right"}) {
    const bool horizontal = std::string(g) == "bottom" || std::string(g) == "top";
    bf[g] = strip_bf_depth(m, g, horizontal ? b.width() : b.height());
  }
  r["bf_depth"] = bf;
  r["genesis_seconds"] = log.seconds;
  auto& mt = r["metrics"];
  auto add = [&](const char* name, double v, const char* unit) {
    mt.push_back({{"name", name}, {"value", v}, {"unit", unit}});
  };
  add("floater_fraction", floater_fraction, "1");
  add("floaters", static_cast<double>(floaters), "1");
  add("radius_scale_factor", scale, "1");
  add("vessel_width", r["vessel_width_m"], "m");
  add("vessel_height", r["vessel_height_m"], "m");
  add("radius_min", rmin, "m");
  add("radius_below_range", static_cast<double>(below), "1");
  add("radius_max", rmax, "m");
  add("porosity_vessel", r["porosity_vessel"], "1");
  add("porosity_interior", r["porosity_interior"], "1");
  add("residual_stress_centre_xx", s_mid[0], "Pa");
  add("residual_stress_centre_yy", s_mid[1], "Pa");
  add("bf_depth_top", bf["top"], "1");
  add("n_top_strip", static_cast<double>(m.members("top").size()), "1");
  add("genesis_time", log.seconds, "s");
  return r;
}

}  // namespace bpm
