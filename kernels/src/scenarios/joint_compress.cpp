#include "bpm/scenarios/joint_compress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bpm/core/boundary.hpp"
#include "bpm/core/io.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_intact.hpp"
#include "bpm/scenarios/load_predictor.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

// The name of a state saved at `stress` (Pa): MPa to 0.01, as the pipeline's stress_label.
static std::string state_name(double stress) {
  char name[64];
  std::snprintf(name, sizeof name, "%gMPa.bin", std::round(stress / 1e4) / 100.0);
  return name;
}

JointCompressParams JointCompressParams::from_json(const json& j) {
  reject_unknown_keys(j, {"stress_min_Pa", "stress_max_Pa", "n_increments", "required_Pa",
                          "equilibrium_ratio", "required_equilibrium_ratio",
                          "max_steps_per_increment", "static_solver", "load_predictor", "damping",
                          "gauge_half_length_m", "gauge_band_half_width_m", "probe_stress_Pa",
                          "probe_equilibrium_ratio", "probe_depth_m", "shear_probe",
                          "required_balance_Pa"},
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
  // each point's state is saved under its name: two alike would overwrite each other
  for (std::size_t k = 1; k < p.stresses.size(); ++k)
    if (state_name(p.stresses[k]) == state_name(p.stresses[k - 1]))
      throw ParamError("the schedule's stresses " + number_text(p.stresses[k - 1]) + " and " +
                       number_text(p.stresses[k]) + " Pa (stress_min_Pa, stress_max_Pa, "
                       "n_increments, required_Pa) would both be saved as " +
                       state_name(p.stresses[k]) + "; allowed: points whose states' names differ");
  p.relax.ratio = require_positive(j, "equilibrium_ratio", 0.1);
  p.required_ratio = j.contains("required_equilibrium_ratio")
                         ? require_number(j, "required_equilibrium_ratio", 1e-9, p.relax.ratio)
                         : p.relax.ratio;
  if (j.contains("required_balance_Pa"))
    p.required_balance = require_positive(j, "required_balance_Pa", hi);
  p.relax.max_steps = require_integer(j, "max_steps_per_increment", 100, 100000000);
  p.relax.damping = require_number(j, "damping", 0.0, 0.99);
  p.relax.solver = static_solver_from_json(j, p.relax.solver);
  p.relax.predict_load = load_predictor_from_json(j);
  p.gauge_half_length = require_positive(j, "gauge_half_length_m", 1.0);
  p.gauge_band = require_positive(j, "gauge_band_half_width_m", p.gauge_half_length);
  // the probe must stay on the unloading side of the smallest required stress
  p.probe_stress = require_positive(j, "probe_stress_Pa", 0.5 * lo);
  p.probe_ratio = require_number(j, "probe_equilibrium_ratio", 1e-10, p.required_ratio);
  p.shear_probe = optional_bool(j, "shear_probe", true);
  // the cut must lie below the gauge's lower band, with room to spare
  if (j.contains("probe_depth_m") && j.at("probe_depth_m") != 0) {
    const double lo = 2.0 * p.gauge_half_length;
    const double d = require_number(j, "probe_depth_m", -kInf, kInf);
    if (!(d >= lo && d <= 100.0))
      throw ParamError("parameter 'probe_depth_m' = " + number_text(d) + " is outside the allowed " +
                       "values: 0 (the whole specimen) or [" + number_text(lo) + ", 100]");
    p.probe_depth = d;
  }
  return p;
}

bool JointCompressParams::is_required(double stress) const {
  for (double s : required)
    if (std::abs(stress - s) <= 1e-3 * s) return true;
  return false;
}

double mean_y(const Model& m, const std::vector<std::uint32_t>& balls) {
  return mean_over(m.particles.y, balls);
}

double gauge_length(const Model& m) {
  if (!m.groups.has("gauge_upper") || !m.groups.has("gauge_lower")) return 0.0;
  return mean_y(m, m.members("gauge_upper")) - mean_y(m, m.members("gauge_lower"));
}

double gauge_shear(const Model& m) {
  if (!m.groups.has("gauge_upper") || !m.groups.has("gauge_lower")) return 0.0;
  return mean_over(m.particles.x, m.members("gauge_upper")) -
         mean_over(m.particles.x, m.members("gauge_lower"));
}

// the scale of the equilibrium measure under load (RelaxSettings::reference_force)
double load_per_ball(const Model& m, double stress) {
  return stress * 2.0 * m.mean_radius() * kThickness;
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

namespace {
// The column balance of a required state (column_balance.hpp), along the
// increment's displacement; fails like a relaxation that does not converge.
void balance(Stepper& stepper, double stress, double increment, const RelaxSettings& settings,
             const JointCompressParams& jp, const Displacement& path, CompressionPoint& pt) {
  const std::string mpa = number_text(stress / 1e6) + " MPa";
  pt.balance = balance_column(stepper, compression_boundaries(stepper.model(), stress), path,
                              increment, settings, jp.required_balance, 6, "balance " + mpa);
  pt.relax.steps += pt.balance.steps;
  const std::string corrections = std::to_string(pt.balance.corrections);
  if (!pt.balance.relaxed)
    throw SimulationError("joint compression at " + mpa + ": the relaxation after column "
                          "correction " + corrections + " did not reach equilibrium");
  if (!pt.balance.converged)
    throw SimulationError("joint compression at " + mpa + ": a section carries " +
                          number_text(pt.balance.worst) + " Pa more or less than the load after " +
                          corrections + " corrections, not within required_balance_Pa = " +
                          number_text(jp.required_balance));
}
}  // namespace

std::vector<CompressionPoint> compress_normal(Model& m, const JointCompressParams& jp,
                                              const IncrementHook& hook) {
  const auto top = m.members("top");
  const double y0 = mean_y(m, top);
  std::vector<CompressionPoint> out;
  double previous = 0.0;  // Pa, the stress the model is in equilibrium with
  // from the third increment on (the first two close the cut's gaps, far from linear)
  LoadPredictor predictor;
  Displacement last = displacement_since(m, {});  // the last equilibrium's positions
  for (double stress : jp.stresses) {
    auto boundaries = build_boundaries(m, compression_boundaries(m, stress));
    Stepper stepper(m, static_step_settings(jp.relax.damping), std::move(boundaries));
    CompressionPoint pt;
    pt.stress = stress;
    RelaxSettings settings = jp.relax;
    // every closure is measured from the first state, so its equilibrium
    // error is in each of them: it is relaxed as tightly as the required ones
    // (docs/joint_static.md#the-closures-zero)
    if (jp.is_required(stress) || stress == jp.stresses.front())
      settings.ratio = std::min(settings.ratio, jp.required_ratio);
    // the scale is the increment's own load: a small step after a tightly
    // relaxed state leaves a mean unbalanced force, averaged over every ball,
    // below a ratio of the whole stress before anything has moved
    const double increment = stress - previous;
    settings.reference_force = load_per_ball(m, increment);
    previous = stress;
    if (jp.relax.predict_load) settings.predicted = predictor.predict(stress);
    pt.relax = relax(stepper, settings, "compress " + number_text(stress / 1e6) + " MPa");
    if (!pt.relax.converged)
      throw SimulationError("joint compression at " + number_text(stress / 1e6) +
                            " MPa did not reach equilibrium in " +
                            std::to_string(pt.relax.steps) + " steps (force ratio " +
                            number_text(pt.relax.ratio) + ")");
    if (jp.is_required(stress) && jp.required_balance > 0.0)
      balance(stepper, stress, increment, settings, jp, displacement_since(m, last), pt);
    pt.top_displacement = y0 - mean_y(m, top);
    pt.gauge_length = gauge_length(m);
    const json map = joint_contact_map(m);
    pt.joint_contacts = map["contact_balls"].size() / 2 + map["second_branch_balls"].size() / 2;
    pt.second_branch = map["second_branch_balls"].size() / 2;
    m.particles.restore_physical_inertia();  // density scaling is for relaxing only
    for (auto& v : {&m.particles.vx, &m.particles.vy, &m.particles.omega})
      std::fill(v->begin(), v->end(), 0.0);
    predictor.record(m, stress);
    last = displacement_since(m, {});
    out.push_back(pt);
    if (hook) hook(m, pt, predictor);
  }
  return out;
}

void add_gauge_bands(Model& m, double joint_y, const JointCompressParams& p) {
  const GroupMask up = m.groups.add("gauge_upper"), low = m.groups.add("gauge_lower");
  std::size_t n_up = 0, n_low = 0;
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    const double y = m.particles.y[i];
    if (std::abs(y - (joint_y + p.gauge_half_length)) < p.gauge_band) {
      m.particles.groups[i] |= up;
      ++n_up;
    }
    if (std::abs(y - (joint_y - p.gauge_half_length)) < p.gauge_band) {
      m.particles.groups[i] |= low;
      ++n_low;
    }
  }
  if (n_up == 0 || n_low == 0)
    throw ParamError("the gauge bands at +-" + std::to_string(p.gauge_half_length) +
                     " m from the joint hold no ball: 'gauge_band_half_width_m' = " +
                     std::to_string(p.gauge_band) + " is too thin or the specimen too short");
}

json joint_law_curve(const JointBilinearLaw& law, double r_min) {
  const double u_star = law.p.d_radius * r_min;
  json normal = {{"overlap_m", json::array()}, {"force_N", json::array()}};
  for (int k = 0; k <= 60; ++k) {  // both branches: to three times the knee
    const double u = 3.0 * u_star * k / 60.0;
    normal["overlap_m"].push_back(u);
    normal["force_N"].push_back(law.force({u, r_min, 0.0, 1.0}, {0.0, false}).normal_force);
  }
  // shear under a constant overlap on each branch, stepped through the law's
  // own history: elastic at d_ki ks or d_kf ks, then the Coulomb limit
  json shear = json::array();
  for (const double u : {0.5 * u_star, 2.0 * u_star}) {
    const double fn = law.force({u, r_min, 0.0, 1.0}, {0.0, false}).normal_force;
    const double ks = law.p.ks * (law.second_branch({u, r_min, 0.0, 1.0}) ? law.p.d_kf : law.p.d_ki);
    const double step = 2.0 * law.p.friction * fn / ks / 60.0;  // to twice the slip point
    ContactHistory h{0.0, false};
    json d = json::array(), f = json::array();
    for (int k = 0; k <= 60; ++k) {
      d.push_back(step * k);
      f.push_back(h.shear_force);
      h = law.force({u, r_min, step, 1.0}, h).next;
    }
    shear.push_back({{"overlap_m", u}, {"normal_force_N", fn}, {"displacement_m", d}, {"force_N", f}});
  }
  return {{"u_star_m", u_star}, {"r_min_m", r_min}, {"params", law_to_json(JointBilinearLaw{law})},
          {"normal", normal}, {"shear", shear},
          {"source", "JointBilinearLaw::force evaluated by compress (kernels/include/bpm/laws/joint_bilinear.hpp)"}};
}

json run_joint_compression(Model& m, const json& j, const std::string& out_dir,
                           const std::string& intact_from) {
  reject_unknown_keys(j, {"mode", "joint", "compression"}, "compress (joint mode)");
  for (const char* key : {"joint", "compression"})
    if (!j.contains(key) || !j.at(key).is_object())
      throw ParamError(std::string("missing parameter object '") + key + "'");
  const auto cp = JointCompressParams::from_json(j.at("compression"));
  const auto jp = JointParams::from_json(j.at("joint"), m);
  auto state_path = [&](const char* sub, double stress) {
    return out_dir + sub + "/" + state_name(stress);
  };
  Model intact = m;
  json cut = cut_joint(m, jp);
  // the loading probe starts from the path's last increment, scaled to it
  auto probe_guess = [&](LoadPredictor& path) {
    return cp.relax.predict_load ? path.predict(path.last_load() + cp.probe_stress) : nullptr;
  };
  // the same bands in both: the cut deletes balls only near the joint plane
  const double joint_y = cut.at("joint_y_m").get<double>();
  add_gauge_bands(m, joint_y, cp);
  add_gauge_bands(intact, joint_y, cp);
  // a shared reference is checked before anything is written: a refusal leaves no output
  const json conditions = intact_conditions(intact, joint_y, cp);
  IntactReference reference;
  if (!intact_from.empty())  // another joint's run of the same specimen and schedule
    reference = load_intact_reference(intact_from, conditions);
  std::filesystem::create_directories(out_dir + "/states/intact");
  save_state(out_dir + "/jointed.bin", m);
  if (intact_from.empty()) {
    reference.points =
        compress_normal(intact, cp, [&](const Model& model, const CompressionPoint& pt,
                                        LoadPredictor& path) {
          if (!cp.is_required(pt.stress)) return;
          save_state(state_path("/states/intact", pt.stress), model);
          reference.probes.push_back(probe_increment(model, pt.stress, cp, probe_guess(path)));
        });
    save_intact_reference(out_dir, conditions, reference);
  }
  std::vector<ProbePoint> joint_probes;
  json maps = json::array();
  const auto points = compress_normal(m, cp, [&](const Model& model, const CompressionPoint& pt,
                                                 LoadPredictor& path) {
    save_state(state_path("/states", pt.stress), model);
    maps.push_back({{"stress_Pa", pt.stress}, {"map", joint_contact_map(model)}});
    if (cp.is_required(pt.stress))
      joint_probes.push_back(probe_increment(model, pt.stress, cp, probe_guess(path)));
  });
  json report = closure_report(points, reference.points, joint_probes, reference.probes, cp);
  for (const auto& metric : cut["metrics"]) report["metrics"].push_back(metric);
  report["joint"] = cut;
  double r_min = kInf;
  for (double r : m.particles.radius) r_min = std::min(r_min, r);
  report["law_curve"] = joint_law_curve(std::get<JointBilinearLaw>(m.laws.at(1)), r_min);
  report["contact_maps"] = maps;
  return report;
}

}  // namespace bpm
