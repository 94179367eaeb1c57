#include "bpm/scenarios/uniaxial.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "bpm/core/boundary.hpp"

namespace bpm {

UniaxialParams UniaxialParams::from_json(const json& j) {
  reject_unknown_keys(j, {"mode", "stresses_Pa", "equilibrium_ratio", "damping",
                          "max_steps_per_increment", "static_solver", "load_predictor",
                          "allow_unconverged"},
                      "compress (uniaxial)");
  UniaxialParams p;
  p.stresses = require_number_list(j, "stresses_Pa", 0.0, 1e10);
  for (std::size_t k = 1; k < p.stresses.size(); ++k)
    if (!(p.stresses[k] > p.stresses[k - 1]))
      throw ParamError("parameter 'stresses_Pa' must increase: entry " + std::to_string(k) +
                       " = " + exact_number_text(p.stresses[k]) + " Pa is not above the one before");
  // E and nu are ratios to the strain of a load: a schedule without one measures neither
  if (p.stresses.empty() || !(p.stresses.back() > 0.0))
    throw ParamError("parameter 'stresses_Pa' has no stress above 0 Pa (allowed: increasing "
                     "values in [0, 1e10] Pa, the last above 0)");
  p.relax.ratio = require_positive(j, "equilibrium_ratio", 0.1);
  p.relax.damping = require_number(j, "damping", 0.0, 0.99);
  p.relax.solver = static_solver_from_json(j, p.relax.solver);
  p.relax.predict_load = load_predictor_from_json(j);
  p.allow_unconverged = optional_bool(j, "allow_unconverged", false);
  p.relax.max_steps = require_integer(j, "max_steps_per_increment", 100, 100000000);
  return p;
}

namespace {

struct StripMeans {
  double top_y, bottom_y, left_x, right_x;
};

// lateral strip balls that are not also in the top or bottom strip
std::vector<std::uint32_t> lateral_only(const Model& m, const std::string& side) {
  const GroupMask tb = m.groups.bit("top") | m.groups.bit("bottom");
  std::vector<std::uint32_t> out;
  for (auto i : m.members(side))
    if (!(m.particles.groups[i] & tb)) out.push_back(i);
  return out;
}

}  // namespace

json run_uniaxial(Model& m, const UniaxialParams& p) {
  const auto& pt = m.particles;
  const Box b0 = bounding_box(pt);
  const auto top = m.members("top"), bottom = m.members("bottom");
  const auto left = lateral_only(m, "left"), right = lateral_only(m, "right");
  if (left.empty() || right.empty())
    throw StateError("uniaxial test: the lateral strips hold no ball outside the top and bottom "
                     "strips");
  auto means = [&] {
    return StripMeans{mean_over(pt.y, top), mean_over(pt.y, bottom), mean_over(pt.x, left),
                      mean_over(pt.x, right)};
  };
  const StripMeans m0 = means();
  const double bf_top = strip_bf_depth(m, "top", b0.width());
  double two_r_top = 0.0;
  for (auto i : top) two_r_top += 2.0 * pt.radius[i] * kThickness;

  json curve = json::array();
  double prev_sigma = 0.0, prev_eps = 0.0;
  std::vector<double> tangent, secant, nu;
  long total_steps = 0;
  int unconverged = 0;  // increments (allowed only with allow_unconverged)
  LoadPredictor predictor;  // the bonded rock is linear: exact from the second increment
  predictor.record(m, 0.0);
  for (std::size_t k = 0; k < p.stresses.size(); ++k) {
    const double sigma = p.stresses[k];
    BoundaryCondition bot, tp;
    bot.group = "bottom";
    bot.fixed = kDofX | kDofY | kDofRot;
    tp.group = "top";
    tp.fixed = kDofX | kDofRot;
    tp.stress_y = -sigma;  // downward
    tp.bf_depth = bf_top;
    Stepper s(m, static_step_settings(p.relax.damping), build_boundaries(m, {bot, tp}));
    RelaxSettings settings = p.relax;
    if (p.relax.predict_load) settings.predicted = predictor.predict(sigma);
    const RelaxResult r = relax(s, settings, "uniaxial " + number_text(sigma / 1e6) + " MPa");
    total_steps += r.steps;
    if (!r.converged) {
      if (!p.allow_unconverged)
        throw SimulationError("uniaxial test at " + number_text(sigma / 1e6) +
                              " MPa did not reach the force ratio " + number_text(p.relax.ratio) +
                              " in " + std::to_string(r.steps) + " steps (ratio " +
                              number_text(r.ratio) + "): its E and nu would be wrong; raise " +
                              "max_steps_per_increment, or set allow_unconverged to keep the run");
      ++unconverged;
    }
    predictor.record(m, sigma);
    const StripMeans now = means();
    const double eps_y = -((now.top_y - m0.top_y) - (now.bottom_y - m0.bottom_y)) / b0.height();
    const double eps_x = ((now.right_x - m0.right_x) - (now.left_x - m0.left_x)) / b0.width();
    // the stress the ball forces actually apply over the width
    const double applied = bf_top * sigma * two_r_top / (b0.width() * kThickness);
    json row = {{"stress_Pa", sigma}, {"applied_stress_Pa", applied}, {"strain_y", eps_y},
                {"strain_x", eps_x}, {"steps", r.steps}, {"mean_force_ratio", r.ratio},
                {"converged", r.converged}};
    if (eps_y != 0.0 && sigma > 0.0) {
      row["secant_E_Pa"] = sigma / eps_y;
      row["nu"] = eps_x / eps_y;
      secant.push_back(sigma / eps_y);
      nu.push_back(eps_x / eps_y);
    }
    if (k > 0 || sigma > 0.0) {
      if (eps_y != prev_eps) {
        row["tangent_E_Pa"] = (sigma - prev_sigma) / (eps_y - prev_eps);
        tangent.push_back((sigma - prev_sigma) / (eps_y - prev_eps));
      }
    }
    curve.push_back(row);
    prev_sigma = sigma;
    prev_eps = eps_y;
  }
  auto stats = [](const std::vector<double>& v) {
    double s = 0.0, q = 0.0;
    for (double x : v) s += x;
    const double mean = v.empty() ? 0.0 : s / v.size();
    for (double x : v) q += (x - mean) * (x - mean);
    // one value has no spread: NaN, written as null and left out of the metrics
    const double none = std::numeric_limits<double>::quiet_NaN();
    return std::pair{mean, v.size() > 1 ? std::sqrt(q / (v.size() - 1)) : none};
  };
  if (secant.empty() || tangent.empty())  // a load that moved nothing: no modulus to report
    throw SimulationError("uniaxial test: no vertical strain under any stress (strain_y of the "
                          "last increment " + std::to_string(prev_eps) + "); no modulus to report");
  const auto [e_t, e_t_sd] = stats(tangent);
  const auto [e_s, e_s_sd] = stats(secant);
  const auto [nu_m, nu_sd] = stats(nu);
  json out = {{"mode", "uniaxial"},
              {"curve", curve},
              {"height_m", b0.height()},
              {"width_m", b0.width()},
              {"bf_depth_top", bf_top},
              {"n_top", top.size()},
              {"total_steps", total_steps},
              {"E_tangent_mean_Pa", e_t},
              {"E_tangent_sd_Pa", e_t_sd},
              {"E_secant_mean_Pa", e_s},
              {"nu_mean", nu_m},
              {"nu_sd", nu_sd}};
  json metrics = json::array();
  auto add = [&](const char* name, double value, const char* unit) {
    if (std::isnan(value)) return;  // a spread of one value is no metric
    metrics.push_back({{"name", name}, {"value", value}, {"unit", unit}});
  };
  add("E_tangent_mean", e_t, "Pa");
  add("E_tangent_sd", e_t_sd, "Pa");
  add("E_secant_mean", e_s, "Pa");
  add("E_secant_sd", e_s_sd, "Pa");
  add("poisson_ratio", nu_m, "1");
  metrics.push_back({{"name", "uniaxial_steps"}, {"value", total_steps}, {"unit", "1"}});
  out["metrics"] = metrics;
  if (unconverged > 0) {  // every metric carries the mark, in the results database too
    out["unconverged_increments"] = unconverged;
    for (auto& metric : out["metrics"]) {
      metric["unconverged"] = true;
      metric["unit"] = metric["unit"].get<std::string>() + " (unconverged)";
    }
  }
  return out;
}

}  // namespace bpm
