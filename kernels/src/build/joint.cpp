#include "bpm/build/joint.hpp"

#include <algorithm>
#include <cmath>

#include "bpm/core/neighbours.hpp"
#include "bpm/build/roughness.hpp"
#include "joint_surface.hpp"

namespace bpm {

JointParams JointParams::from_json(const json& j, const Model& rock) {
  reject_unknown_keys(j, {"height_fraction", "band_half_width_m", "wall_gap_m", "deletion", "d_ki",
                          "d_kf", "d_radius", "friction", "profile", "upper_offset_m"},
                      "joint");
  const auto* rock_law = std::get_if<LinearBondedLaw>(&rock.laws.at(0));
  if (!rock_law) throw StateError("the rock (law 0) must be a linear_bonded law");
  const Box b = bounding_box(rock.particles);
  JointParams p;
  p.height_fraction = require_number(j, "height_fraction", 0.05, 0.95);
  p.band_half_width = require_number(j, "band_half_width_m", 0.0, 0.5 * b.height());
  p.wall_gap = require_positive(j, "wall_gap_m", 0.5 * b.height());
  const std::string d = require_string(j, "deletion");
  if (d != "nearer" && d != "fewest")
    throw ParamError("parameter 'deletion' = \"" + d + "\" is not one of nearer, fewest");
  p.deletion = d == "fewest" ? JointParams::Deletion::kFewest : JointParams::Deletion::kNearer;
  p.law = {rock_law->p.kn,
           rock_law->p.ks,
           require_positive(j, "d_ki", 1.0),
           require_positive(j, "d_kf", 1.0),
           require_number(j, "d_radius", 0.0, 1.0),
           require_number(j, "friction", 0.0, 10.0)};
  if (j.contains("profile")) p.profile = JointProfile::from_json(j.at("profile"), b.width());
  if (j.contains("upper_offset_m")) {
    if (!p.profile) throw ParamError("parameter 'upper_offset_m' shifts a 'profile', and none is given");
    p.upper_offset = require_number(j, "upper_offset_m", -b.width(), b.width());
  }
  return p;
}

namespace {

// 1 for the balls of the lower half: centre below the dividing line.
std::vector<char> lower_side(const Particles& p, const CutLines& lines) {
  std::vector<char> below(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) below[i] = p.y[i] < lines.divide(p.x[i]);
  return below;
}

// Pairs that join the halves: touching now, or bonded.
std::vector<std::pair<std::uint32_t, std::uint32_t>> crossing_pairs(const Model& m,
                                                                    const std::vector<char>& below) {
  auto crosses = [&](std::uint32_t i, std::uint32_t j) { return below[i] != below[j]; };
  const auto& p = m.particles;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [i, j] : find_pairs(p, 0.0))
    if (crosses(i, j)) out.emplace_back(i, j);
  const auto& c = m.contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bonded[k] && crosses(c.i[k], c.j[k])) out.emplace_back(c.i[k], c.j[k]);
  return out;
}

// The balls to keep, so that no pair joins the halves (JointParams::Deletion);
// all of them once none does.
std::vector<char> balls_to_keep(const Model& m, const CutLines& lines, JointParams::Deletion how) {
  const auto& p = m.particles;
  std::vector<char> keep(p.size(), 1);
  auto pairs = crossing_pairs(m, lower_side(p, lines));
  for (auto& [i, j] : pairs)
    if (i > j) std::swap(i, j);
  std::sort(pairs.begin(), pairs.end());  // a bonded pair in contact is listed twice
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  if (how == JointParams::Deletion::kNearer) {
    auto distance = [&](std::uint32_t k) { return std::abs(p.y[k] - lines.divide(p.x[k])); };
    for (const auto& [i, j] : pairs) keep[distance(i) <= distance(j) ? i : j] = 0;
    return keep;
  }
  std::vector<int> degree(p.size(), 0);
  for (const auto& [i, j] : pairs) ++degree[i], ++degree[j];
  for (;;) {
    std::uint32_t best = 0;
    int best_degree = 0;
    for (const auto& [i, j] : pairs)
      for (const auto k : {i, j}) {
        if (!keep[i] || !keep[j]) break;  // the pair is already cut
        const bool more = degree[k] > best_degree;
        const bool tie_smaller = degree[k] == best_degree && (p.radius[k] < p.radius[best] ||
                                 (p.radius[k] == p.radius[best] && k < best));
        if (more || tie_smaller) best = k, best_degree = degree[k];
      }
    if (best_degree == 0) return keep;
    keep[best] = 0;
    for (const auto& [i, j] : pairs)  // the pairs it joined no longer count for the others
      if (i == best || j == best) --degree[i == best ? j : i];
  }
}

struct Profile {
  std::vector<double> x, lower, upper;  // m; lower: top of the lower wall, upper: bottom of the upper wall
};

Profile wall_profiles(const Model& m, GroupMask lower_wall, GroupMask upper_wall) {
  const auto& p = m.particles;
  const Box b = bounding_box(p);
  const double bin = 2.0 * m.mean_radius();
  const int n = std::max(1, static_cast<int>(b.width() / bin));
  Profile pr;
  std::vector<double> lo(n, -kInf), up(n, kInf);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int k = std::clamp(static_cast<int>((p.x[i] - b.xmin) / bin), 0, n - 1);
    if (p.groups[i] & lower_wall) lo[k] = std::max(lo[k], p.y[i] + p.radius[i]);
    if (p.groups[i] & upper_wall) up[k] = std::min(up[k], p.y[i] - p.radius[i]);
  }
  for (int k = 0; k < n; ++k)
    if (std::isfinite(lo[k]) && std::isfinite(up[k])) {
      pr.x.push_back(b.xmin + bin * (k + 0.5));
      pr.lower.push_back(lo[k]);
      pr.upper.push_back(up[k]);
    }
  return pr;
}

// Balls between the lines (the gap of a shifted upper wall) or within the
// band half-width of them. Written as two one-sided tests so that with one
// straight line it is |y - y_cut| < half-width, the paper's band, to the bit.
std::vector<char> outside_band(const Particles& p, const CutLines& lines, double half_width) {
  std::vector<char> keep(p.size(), 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.y[i] - lines.lower(p.x[i]) > -half_width && p.y[i] - lines.upper(p.x[i]) < half_width)
      keep[i] = 0;
  return keep;
}

// Groups of the halves and of their walls; the joint law across them.
void assign_halves(Model& m, const CutLines& lines, const JointParams& jp) {
  auto& p = m.particles;
  const GroupMask lower = m.groups.add("lower"), upper = m.groups.add("upper");
  const GroupMask lower_wall = m.groups.add("joint_lower"), upper_wall = m.groups.add("joint_upper");
  const auto below = lower_side(p, lines);
  for (std::size_t i = 0; i < p.size(); ++i) p.groups[i] |= below[i] ? lower : upper;
  for (const auto& [i, j] : find_pairs(p, jp.wall_gap)) {
    if (below[i] == below[j]) continue;
    p.groups[i] |= below[i] ? lower_wall : upper_wall;
    p.groups[j] |= below[j] ? lower_wall : upper_wall;
  }
  m.laws.resize(1);
  m.laws.push_back(JointBilinearLaw{jp.law});
  // open (unbonded) pairs already in the list across the joint switch law too
  auto& c = m.edit_contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (below[c.i[k]] != below[c.j[k]]) c.law[k] = 1;
  // every contact that forms across the joint is a joint contact, wall or not
  m.pair_rules.push_back({lower, upper, 1});
}

json metric(const char* name, double v, const char* unit) {
  return json{{"name", name}, {"value", v}, {"unit", unit}};
}

// The ball surfaces' Z2 beside the input profile's, in the report and, at
// one and four ball diameters, in its metrics.
void add_surface_report(json& report, json surface) {
  for (const auto& at : surface["by_spacing"]) {
    const int diameters = at["diameters"];
    if (diameters != 1 && diameters != 4) continue;
    for (const char* half : {"lower", "upper"})
      for (const char* source : {"balls", "input"}) {
        const std::string name = std::string("z2_") + source + "_" + half + "_" +
                                 std::to_string(diameters) + "d";
        report["metrics"].push_back(metric(name.c_str(), at[half][source]["z2"], "1"));
      }
  }
  report["surface"] = std::move(surface);
}

}  // namespace

json cut_joint(Model& m, const JointParams& jp) {
  auto& p = m.particles;
  const CutLines lines = cut_lines(bounding_box(p), jp);
  const double y_cut = lines.y_cut;
  const std::size_t n0 = p.size();
  // 1. the band
  remove_particles(m, outside_band(p, lines, jp.band_half_width));
  // 2. until the halves are apart (one round for kFewest, which cuts every pair)
  for (auto keep = balls_to_keep(m, lines, jp.deletion);
       std::find(keep.begin(), keep.end(), 0) != keep.end();
       keep = balls_to_keep(m, lines, jp.deletion))
    remove_particles(m, keep);
  // 3. halves and walls
  assign_halves(m, lines, jp);
  spatial_sort(m);
  // 4. report
  const GroupMask lower_wall = m.groups.bit("joint_lower"), upper_wall = m.groups.bit("joint_upper");
  const Profile pr = wall_profiles(m, lower_wall, upper_wall);
  double mean_ap = 0.0, min_ap = kInf;
  for (std::size_t k = 0; k < pr.x.size(); ++k) {
    const double a = pr.upper[k] - pr.lower[k];
    mean_ap += a / pr.x.size();
    min_ap = std::min(min_ap, a);
  }
  const double rms_low = rms_height(pr.lower), z2_low = z2_slope({pr.x, pr.lower});
  const double rms_up = rms_height(pr.upper), z2_up = z2_slope({pr.x, pr.upper});
  const std::size_t deleted = n0 - p.size();
  m.meta["joint"] = {{"y_m", y_cut}, {"d_ki", jp.law.d_ki}, {"d_kf", jp.law.d_kf},
                     {"d_radius", jp.law.d_radius}, {"friction", jp.law.friction}};
  json report = {{"joint_y_m", y_cut},
                 {"balls_deleted", deleted},
                 {"n_particles", p.size()},
                 {"wall_balls_lower", m.members("joint_lower").size()},
                 {"wall_balls_upper", m.members("joint_upper").size()},
                 {"aperture_mean_m", mean_ap},
                 {"aperture_min_m", min_ap},
                 {"roughness_rms_lower_m", rms_low},
                 {"roughness_rms_upper_m", rms_up},
                 {"z2_lower", z2_low},
                 {"z2_upper", z2_up},
                 {"profile", {{"x_m", pr.x}, {"lower_m", pr.lower}, {"upper_m", pr.upper}}},
                 {"metrics",
                  {metric("balls_deleted", static_cast<double>(deleted), "1"),
                   metric("aperture_mean", mean_ap, "m"), metric("aperture_min", min_ap, "m"),
                   metric("roughness_rms_lower", rms_low, "m"), metric("z2_lower", z2_low, "1")}}};
  if (jp.profile) add_surface_report(report, surface_report(m, lines, jp));
  return report;
}

}  // namespace bpm
