#include "bpm/joint_compress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bpm/boundary.hpp"
#include "bpm/io.hpp"
#include "bpm/joint.hpp"
#include "bpm/stepper.hpp"

namespace bpm {

JointCompressParams JointCompressParams::from_json(const json& j) {
  reject_unknown_keys(j, {"stress_min_Pa", "stress_max_Pa", "n_increments", "required_Pa",
                          "equilibrium_ratio", "required_equilibrium_ratio",
                          "max_steps_per_increment", "damping"},
                      "joint compression");
  JointCompressParams p;
  const double lo = require_positive(j, "stress_min_Pa", 1e10);
  const double hi = require_number(j, "stress_max_Pa", lo, 1e10);
  const auto n = require_integer(j, "n_increments", 2, 10000);
  for (long long k = 0; k < n; ++k)
    p.stresses.push_back(lo * std::pow(hi / lo, static_cast<double>(k) / (n - 1)));
  p.required = require_number_list(j, "required_Pa", lo, hi);
  for (double s : p.required) p.stresses.push_back(s);
  std::sort(p.stresses.begin(), p.stresses.end());
  // merge stresses closer than 0.1 % (a required one lands on the grid)
  std::vector<double> merged;
  for (double s : p.stresses)
    if (merged.empty() || s > merged.back() * 1.001) merged.push_back(s);
  p.stresses = merged;
  p.relax.ratio = require_positive(j, "equilibrium_ratio", 0.1);
  p.required_ratio = j.contains("required_equilibrium_ratio")
                         ? require_number(j, "required_equilibrium_ratio", 1e-9, p.relax.ratio)
                         : p.relax.ratio;
  p.relax.max_steps = require_integer(j, "max_steps_per_increment", 100, 100000000);
  p.relax.damping = require_number(j, "damping", 0.0, 0.99);
  return p;
}

bool JointCompressParams::is_required(double stress) const {
  for (double s : required)
    if (std::abs(stress - s) <= 1e-3 * s) return true;
  return false;
}

namespace {

double mean_y(const Model& m, const std::vector<std::uint32_t>& balls) {
  double s = 0.0;
  for (auto i : balls) s += m.particles.y[i];
  return s / static_cast<double>(balls.size());
}

std::vector<BoundaryCondition> compression_boundaries(const Model& m, double stress) {
  const Box b = bounding_box(m.particles);
  BoundaryCondition bottom, top, left, right;
  bottom.group = "bottom";
  bottom.fixed = kDofX | kDofY | kDofRot;
  top.group = "top";
  top.stress_y = -stress;  // downward
  top.bf_depth = strip_bf_depth(m, "top", b.width());
  left.group = "left";
  right.group = "right";
  left.fixed = right.fixed = kDofX;
  return {bottom, top, left, right};
}

}  // namespace

json joint_contact_map(const Model& m) {
  const auto& p = m.particles;
  const auto& c = m.contacts;
  json active = json::array(), hard = json::array();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto* law = std::get_if<JointBilinearLaw>(&m.laws[c.law[k]]);
    if (!law) continue;
    const auto i = c.i[k], j = c.j[k];
    const double u = p.radius[i] + p.radius[j] - std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    if (u <= 0.0) continue;
    const ContactGeometry g{u, std::min(p.radius[i], p.radius[j]), 0.0, 0.0};
    for (auto b : {i, j}) {
      const json ball = {p.x[b], p.y[b], p.radius[b]};
      (law->second_branch(g) ? hard : active).push_back(ball);
    }
  }
  return {{"contact_balls", active}, {"second_branch_balls", hard}};
}

std::vector<CompressionPoint> compress_normal(Model& m, const JointCompressParams& jp,
                                              const IncrementHook& hook) {
  const auto top = m.members("top");
  const double y0 = mean_y(m, top);
  std::vector<CompressionPoint> out;
  for (double stress : jp.stresses) {
    auto boundaries = build_boundaries(m, compression_boundaries(m, stress));
    Stepper stepper(m, static_step_settings(jp.relax.damping), std::move(boundaries));
    CompressionPoint pt;
    pt.stress = stress;
    RelaxSettings settings = jp.relax;
    if (jp.is_required(stress)) settings.ratio = jp.required_ratio;
    pt.relax = relax(stepper, settings, "compress " + std::to_string(stress / 1e6) + " MPa");
    if (!pt.relax.converged)
      throw SimulationError("joint compression at " + std::to_string(stress / 1e6) +
                            " MPa did not reach equilibrium in " +
                            std::to_string(pt.relax.steps) + " steps (force ratio " +
                            std::to_string(pt.relax.ratio) + ")");
    pt.top_displacement = y0 - mean_y(m, top);
    const json map = joint_contact_map(m);
    pt.joint_contacts = map["contact_balls"].size() / 2 + map["second_branch_balls"].size() / 2;
    pt.second_branch = map["second_branch_balls"].size() / 2;
    m.particles.restore_physical_inertia();  // density scaling is for relaxing only
    for (auto& v : {&m.particles.vx, &m.particles.vy, &m.particles.omega})
      std::fill(v->begin(), v->end(), 0.0);
    out.push_back(pt);
    if (hook) hook(m, pt);
  }
  return out;
}

json closure_report(const std::vector<CompressionPoint>& joint,
                    const std::vector<CompressionPoint>& intact) {
  if (joint.size() != intact.size() || joint.empty())
    throw InputError("closure needs the jointed and the intact run at the same stresses");
  const std::size_t n = joint.size();
  std::vector<double> stress(n), closure(n), stiffness(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    stress[k] = joint[k].stress;
    closure[k] = (joint[k].top_displacement - joint[0].top_displacement) -
                 (intact[k].top_displacement - intact[0].top_displacement);
  }
  for (std::size_t k = 0; k < n; ++k) {  // central differences, one-sided at the ends
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    if (b > a && closure[b] != closure[a])
      stiffness[k] = (stress[b] - stress[a]) / (closure[b] - closure[a]);
  }
  json points = json::array(), metrics = json::array();
  for (std::size_t k = 0; k < n; ++k)
    points.push_back({{"stress_Pa", stress[k]},
                      {"closure_m", closure[k]},
                      {"tangent_stiffness_Pa_per_m", stiffness[k]},
                      {"joint_contacts", joint[k].joint_contacts},
                      {"second_branch_contacts", joint[k].second_branch},
                      {"relax_steps", joint[k].relax.steps}});
  auto at = [&](double s) {  // the schedule point nearest to s
    std::size_t best = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (std::abs(stress[k] - s) < std::abs(stress[best] - s)) best = k;
    return best;
  };
  std::vector<std::size_t> reported;  // one metric per schedule point, and only in range
  for (double s : {1e6, 5e6, 17.5e6, 25e6, 80e6, 120e6}) {
    if (s < stress.front() * 0.999 || s > stress.back() * 1.001) continue;
    const auto k = at(s);
    if (std::find(reported.begin(), reported.end(), k) != reported.end()) continue;
    reported.push_back(k);
    char tag[32];
    std::snprintf(tag, sizeof tag, "%gMPa", std::round(stress[k] / 1e5) / 10.0);
    metrics.push_back({{"name", std::string("static_stiffness_") + tag},
                       {"value", stiffness[k]}, {"unit", "Pa/m"}});
    metrics.push_back({{"name", std::string("joint_contacts_") + tag},
                       {"value", joint[k].joint_contacts}, {"unit", "1"}});
  }
  const double rise = stiffness[at(1e6)] > 0.0 ? stiffness[at(120e6)] / stiffness[at(1e6)] : 0.0;
  metrics.push_back({{"name", "stiffness_rise_1_120MPa"}, {"value", rise}, {"unit", "1"}});
  metrics.push_back({{"name", "closure_max"}, {"value", closure.back()}, {"unit", "m"}});
  return {{"points", points}, {"metrics", metrics}};
}

json run_joint_compression(Model& m, const json& j, const std::string& out_dir) {
  reject_unknown_keys(j, {"mode", "joint", "compression"}, "compress (joint mode)");
  for (const char* key : {"joint", "compression"})
    if (!j.contains(key) || !j.at(key).is_object())
      throw InputError(std::string("missing parameter object '") + key + "'");
  const auto cp = JointCompressParams::from_json(j.at("compression"));
  const auto jp = JointParams::from_json(j.at("joint"), m);
  std::filesystem::create_directories(out_dir + "/states/intact");
  auto state_path = [&](const char* sub, double stress) {
    char name[64];
    std::snprintf(name, sizeof name, "/%gMPa.bin", std::round(stress / 1e4) / 100.0);
    return out_dir + sub + name;
  };
  Model intact = m;
  json cut = cut_joint(m, jp);
  save_state(out_dir + "/jointed.bin", m);
  const auto reference =
      compress_normal(intact, cp, [&](const Model& model, const CompressionPoint& pt) {
        if (cp.is_required(pt.stress)) save_state(state_path("/states/intact", pt.stress), model);
      });
  json maps = json::array();
  const auto points = compress_normal(m, cp, [&](const Model& model, const CompressionPoint& pt) {
    save_state(state_path("/states", pt.stress), model);
    maps.push_back({{"stress_Pa", pt.stress}, {"map", joint_contact_map(model)}});
  });
  json report = closure_report(points, reference);
  for (const auto& metric : cut["metrics"]) report["metrics"].push_back(metric);
  report["joint"] = cut;
  report["contact_maps"] = maps;
  return report;
}

}  // namespace bpm
