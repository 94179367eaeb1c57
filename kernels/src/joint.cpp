#include "bpm/joint.hpp"

#include <algorithm>
#include <cmath>

#include "bpm/neighbours.hpp"

namespace bpm {

JointParams JointParams::from_json(const json& j, const Model& rock) {
  reject_unknown_keys(j, {"height_fraction", "band_half_width_m", "wall_gap_m", "deletion", "d_ki",
                          "d_kf", "d_radius", "friction"},
                      "joint");
  const auto* rock_law = std::get_if<LinearBondedLaw>(&rock.laws.at(0));
  if (!rock_law) throw InputError("the rock (law 0) must be a linear_bonded law");
  const Box b = bounding_box(rock.particles);
  JointParams p;
  p.height_fraction = require_number(j, "height_fraction", 0.05, 0.95);
  p.band_half_width = require_number(j, "band_half_width_m", 0.0, 0.5 * b.height());
  p.wall_gap = require_positive(j, "wall_gap_m", 0.5 * b.height());
  const std::string d = require_string(j, "deletion");
  if (d != "nearer" && d != "fewest")
    throw InputError("parameter 'deletion' = \"" + d + "\" is not one of nearer, fewest");
  p.deletion = d == "fewest" ? JointParams::Deletion::kFewest : JointParams::Deletion::kNearer;
  p.law = {rock_law->p.kn,
           rock_law->p.ks,
           require_positive(j, "d_ki", 1.0),
           require_positive(j, "d_kf", 1.0),
           require_number(j, "d_radius", 0.0, 1.0),
           require_number(j, "friction", 0.0, 10.0)};
  return p;
}

namespace {

// Pairs that join the halves: touching now, or bonded.
std::vector<std::pair<std::uint32_t, std::uint32_t>> crossing_pairs(const Model& m, double y_cut) {
  const auto& p = m.particles;
  auto crosses = [&](std::uint32_t i, std::uint32_t j) { return (p.y[i] < y_cut) != (p.y[j] < y_cut); };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [i, j] : find_pairs(p, 0.0))
    if (crosses(i, j)) out.emplace_back(i, j);
  const auto& c = m.contacts;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bonded[k] && crosses(c.i[k], c.j[k])) out.emplace_back(c.i[k], c.j[k]);
  return out;
}

// The balls to keep, so that no pair joins the halves (JointParams::Deletion);
// all of them once none does.
std::vector<char> balls_to_keep(const Model& m, double y_cut, JointParams::Deletion how) {
  const auto& p = m.particles;
  std::vector<char> keep(p.size(), 1);
  auto pairs = crossing_pairs(m, y_cut);
  for (auto& [i, j] : pairs)
    if (i > j) std::swap(i, j);
  std::sort(pairs.begin(), pairs.end());  // a bonded pair in contact is listed twice
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  if (how == JointParams::Deletion::kNearer) {
    for (const auto& [i, j] : pairs)
      keep[std::abs(p.y[i] - y_cut) <= std::abs(p.y[j] - y_cut) ? i : j] = 0;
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

// RMS about the mean line, and Z2 = sqrt(mean((dz/dx)^2)) of a profile.
std::pair<double, double> roughness(const std::vector<double>& x, const std::vector<double>& z) {
  if (z.size() < 2) return {0.0, 0.0};
  double mean = 0.0;
  for (double v : z) mean += v / z.size();
  double rms = 0.0, z2 = 0.0;
  for (double v : z) rms += (v - mean) * (v - mean) / z.size();
  for (std::size_t k = 1; k < z.size(); ++k) {
    const double s = (z[k] - z[k - 1]) / (x[k] - x[k - 1]);
    z2 += s * s / (z.size() - 1);
  }
  return {std::sqrt(rms), std::sqrt(z2)};
}

}  // namespace

json cut_joint(Model& m, const JointParams& jp) {
  auto& p = m.particles;
  const Box b = bounding_box(p);
  const double y_cut = b.ymin + jp.height_fraction * b.height();
  const std::size_t n0 = p.size();
  // 1. the band
  std::vector<char> keep(p.size(), 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.y[i] - y_cut) < jp.band_half_width) keep[i] = 0;
  remove_particles(m, keep);
  // 2. until the halves are apart (one round for kFewest, which cuts every pair)
  for (keep = balls_to_keep(m, y_cut, jp.deletion);
       std::find(keep.begin(), keep.end(), 0) != keep.end();
       keep = balls_to_keep(m, y_cut, jp.deletion))
    remove_particles(m, keep);
  // 3. halves and walls
  const GroupMask lower = m.groups.add("lower"), upper = m.groups.add("upper");
  const GroupMask lower_wall = m.groups.add("joint_lower"), upper_wall = m.groups.add("joint_upper");
  for (std::size_t i = 0; i < p.size(); ++i) p.groups[i] |= p.y[i] < y_cut ? lower : upper;
  for (const auto& [i, j] : find_pairs(p, jp.wall_gap)) {
    const bool i_low = p.y[i] < y_cut, j_low = p.y[j] < y_cut;
    if (i_low == j_low) continue;
    p.groups[i] |= i_low ? lower_wall : upper_wall;
    p.groups[j] |= j_low ? lower_wall : upper_wall;
  }
  m.laws.resize(1);
  m.laws.push_back(JointBilinearLaw{jp.law});
  // open (unbonded) pairs already in the list across the joint switch law too
  for (std::size_t k = 0; k < m.contacts.size(); ++k)
    if ((p.y[m.contacts.i[k]] < y_cut) != (p.y[m.contacts.j[k]] < y_cut)) m.contacts.law[k] = 1;
  // every contact that forms across the joint is a joint contact, wall or not
  m.pair_rules.push_back({lower, upper, 1});
  spatial_sort(m);
  // 4. report
  const Profile pr = wall_profiles(m, lower_wall, upper_wall);
  double mean_ap = 0.0, min_ap = kInf;
  for (std::size_t k = 0; k < pr.x.size(); ++k) {
    const double a = pr.upper[k] - pr.lower[k];
    mean_ap += a / pr.x.size();
    min_ap = std::min(min_ap, a);
  }
  const auto [rms_low, z2_low] = roughness(pr.x, pr.lower);
  const auto [rms_up, z2_up] = roughness(pr.x, pr.upper);
  const std::size_t deleted = n0 - p.size();
  m.meta["joint"] = {{"y_m", y_cut}, {"d_ki", jp.law.d_ki}, {"d_kf", jp.law.d_kf},
                     {"d_radius", jp.law.d_radius}, {"friction", jp.law.friction}};
  auto metric = [](const char* name, double v, const char* unit) {
    return json{{"name", name}, {"value", v}, {"unit", unit}};
  };
  return {{"joint_y_m", y_cut},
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
}

}  // namespace bpm
