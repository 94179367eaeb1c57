// The static joint measures (see joint_compress.hpp and docs/joint_static.md):
// closure over the specimen and over the gauge, the two tangents, the
// Bandis fit and the incremental stiffness at the probed stresses.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <eigen3/Eigen/Dense>
#include <eigen3/unsupported/Eigen/LevenbergMarquardt>

#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/analysis/fit_status.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

namespace {

// Residuals of the Bandis closure, delta(s) - delta(s0) - data, in the
// parameters (ln K_ni, ln V_m), for Eigen's LevenbergMarquardt.
struct BandisResiduals {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  using QRSolver = Eigen::ColPivHouseholderQR<JacobianType>;
  const std::vector<double>& s;
  const std::vector<double>& d;
  int inputs() const { return 2; }
  int values() const { return static_cast<int>(s.size()); }
  static double delta(double sigma, double k, double v) { return v * sigma / (k * v + sigma); }
  int operator()(const InputType& p, ValueType& r) const {
    const double k = std::exp(p(0)), v = std::exp(p(1));
    for (std::size_t i = 0; i < s.size(); ++i)
      r(static_cast<Eigen::Index>(i)) = delta(s[i], k, v) - delta(s[0], k, v) - d[i];
    return 0;
  }
  int df(const InputType& p, JacobianType& jac) const {
    const double k = std::exp(p(0)), v = std::exp(p(1));
    auto dk = [&](double sg) { return -v * v * sg * k / std::pow(k * v + sg, 2); };  // d/d ln k
    auto dv = [&](double sg) { return v * sg * sg / std::pow(k * v + sg, 2); };      // d/d ln v
    for (std::size_t i = 0; i < s.size(); ++i) {
      jac(static_cast<Eigen::Index>(i), 0) = dk(s[i]) - dk(s[0]);
      jac(static_cast<Eigen::Index>(i), 1) = dv(s[i]) - dv(s[0]);
    }
    return 0;
  }
};

// Slope b of the least-squares cubic a + b x + c x^2 + e x^3 through (x_i, y_i).
double cubic_slope_at_zero(const std::vector<double>& x, const std::vector<double>& y) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(x.size()), 4);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    for (int c = 0; c < 4; ++c) A(r, c) = std::pow(x[i], c);
    rhs(r) = y[i];
  }
  return A.colPivHouseholderQr().solve(rhs)(1);
}

std::string stress_tag(double stress) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%gMPa", std::round(stress / 1e5) / 10.0);
  return tag;
}

}  // namespace

BandisFit fit_bandis(const std::vector<double>& stress, const std::vector<double>& closure) {
  if (stress.size() != closure.size() || stress.size() < 3)
    throw InputError("Bandis fit: need three or more (stress, closure) points");
  // start: V_m a little above the largest closure, K_ni from the first chord
  const double span = closure.back() - closure.front();
  const double chord = (stress[1] - stress[0]) / std::max(closure[1] - closure[0], 1e-3 * span);
  BandisResiduals fun{stress, closure};
  Eigen::LevenbergMarquardt<BandisResiduals> lm(fun);
  lm.setXtol(1e-12);
  lm.setFtol(1e-14);
  Eigen::VectorXd p(2);
  p << std::log(std::max(chord, 1.0)), std::log(1.2 * std::max(span, 1e-12));
  require_fit_converged(lm.minimize(p), static_cast<long>(lm.nfev()),
                        "Bandis fit of the closure");
  BandisFit f;
  f.iterations = static_cast<int>(lm.iterations());
  f.K_ni = std::exp(p(0));
  f.V_m = std::exp(p(1));
  Eigen::VectorXd r(static_cast<Eigen::Index>(stress.size()));
  fun(p, r);
  const double n = static_cast<double>(stress.size());
  double ms = 0.0;
  for (double c : closure) ms += c * c / n;
  f.rms_residual = std::sqrt(r.squaredNorm() / n);
  f.rms_relative = ms > 0.0 ? f.rms_residual / std::sqrt(ms) : 0.0;
  return f;
}

std::vector<double> local_fit_tangent(const std::vector<double>& stress,
                                      const std::vector<double>& closure) {
  const std::size_t n = stress.size(), w = std::min<std::size_t>(7, n);
  std::vector<double> k(n, 0.0);
  if (w < 5) return k;  // a cubic needs one spare point at least
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = std::min(i >= w / 2 ? i - w / 2 : 0, n - w);
    std::vector<double> x, y;
    for (std::size_t j = first; j < first + w; ++j) {
      x.push_back(std::log(stress[j] / stress[i]));
      y.push_back(closure[j]);
    }
    const double slope = cubic_slope_at_zero(x, y) / stress[i];  // d closure / d sigma
    k[i] = slope > 0.0 ? 1.0 / slope : 0.0;
  }
  return k;
}

namespace {

// A probe whose joint step is not above the intact one's (the joint too stiff
// for the probe's equilibrium noise to show) has no incremental stiffness:
// null in the report and no metric, never a stiffness of 0.
json resolved(double k) { return k > 0.0 ? json(k) : json(nullptr); }
// The relative change of K between the probe ratio and its half, null unless both resolved.
json noise_change(double k, double k_half) {
  return k > 0.0 && k_half > 0.0 ? json(k_half / k - 1.0) : json(nullptr);
}

// The shear probe's K_s_inc into `entry` and `metrics` (before K_inc: the files' order).
void add_shear(const ProbePoint& pj, const ProbePoint& pi, json& entry, json& metrics,
               const std::string& tag) {
  // the shear offset grows with +dtau: the joint's extra offset
  const double slip = (pj.shear_plus - pj.shear_minus) - (pi.shear_plus - pi.shear_minus);
  const double slip_half = (pj.shear_plus_half - pj.shear_minus_half) -
                           (pi.shear_plus_half - pi.shear_minus_half);
  const double ks = slip > 0.0 ? 2.0 * pj.delta / slip : 0.0;
  const double ks_half = slip_half > 0.0 ? 2.0 * pj.delta / slip_half : 0.0;
  entry["shear"] = {{"slip_step_m", slip}, {"slip_step_half_ratio_m", slip_half},
                    {"K_s_inc_Pa_per_m", resolved(ks)},
                    {"K_s_inc_half_ratio_Pa_per_m", resolved(ks_half)},
                    {"noise_change", noise_change(ks, ks_half)},
                    {"intact_step_m", pi.shear_plus - pi.shear_minus},
                    {"steps", pj.shear_steps + pi.shear_steps}};
  if (!(ks > 0.0)) return;  // unresolved: no metric (resolved())
  metrics.push_back({{"name", "K_s_inc_" + tag}, {"value", ks}, {"unit", "Pa/m"}});
  if (!entry["shear"]["noise_change"].is_null())
    metrics.push_back({{"name", "K_s_inc_noise_change_" + tag},
                       {"value", entry["shear"]["noise_change"]}, {"unit", "1"}});
}

// K_inc of the probes at the same stress, jointed and intact (K_s_inc too when both sheared).
json incremental_json(const std::vector<ProbePoint>& joint, const std::vector<ProbePoint>& intact,
                      json& metrics) {
  json out = json::array();
  for (const auto& pj : joint)
    for (const auto& pi : intact) {
      if (std::abs(pj.stress - pi.stress) > 1e-6 * pj.stress) continue;
      // the gauge shortens under load: the joint's extra shortening
      const double step = (pi.gauge_plus - pi.gauge_minus) - (pj.gauge_plus - pj.gauge_minus);
      const double step_half = (pi.gauge_plus_half - pi.gauge_minus_half) -
                               (pj.gauge_plus_half - pj.gauge_minus_half);
      const double k = step > 0.0 ? 2.0 * pj.delta / step : 0.0;
      const double k_half = step_half > 0.0 ? 2.0 * pj.delta / step_half : 0.0;
      out.push_back({{"stress_Pa", pj.stress}, {"delta_Pa", pj.delta},
                     {"closure_step_m", step}, {"closure_step_half_ratio_m", step_half},
                     {"K_inc_Pa_per_m", resolved(k)}, {"K_inc_half_ratio_Pa_per_m", resolved(k_half)},
                     {"noise_change", noise_change(k, k_half)},
                     {"intact_step_m", pi.gauge_minus - pi.gauge_plus},
                     {"steps", pj.steps + pi.steps}, {"block_balls", pj.balls}});
      const std::string tag = stress_tag(pj.stress);
      if (pj.sheared && pi.sheared) add_shear(pj, pi, out.back(), metrics, tag);
      if (!(k > 0.0)) continue;  // unresolved: no metric (resolved())
      metrics.push_back({{"name", "K_inc_" + tag}, {"value", k}, {"unit", "Pa/m"}});
      if (!out.back()["noise_change"].is_null())
        metrics.push_back({{"name", "K_inc_noise_change_" + tag},
                           {"value", out.back()["noise_change"]}, {"unit", "1"}});
    }
  return out;
}

}  // namespace

json closure_report(const std::vector<CompressionPoint>& joint,
                    const std::vector<CompressionPoint>& intact,
                    const std::vector<ProbePoint>& joint_probes,
                    const std::vector<ProbePoint>& intact_probes, const JointCompressParams& p) {
  if (joint.size() != intact.size() || joint.empty())
    throw InputError("closure needs the jointed and the intact run at the same stresses");
  const std::size_t n = joint.size();
  std::vector<double> stress(n), closure(n), gauge(n), stiffness(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    stress[k] = joint[k].stress;
    closure[k] = (joint[k].top_displacement - joint[0].top_displacement) -
                 (intact[k].top_displacement - intact[0].top_displacement);
    gauge[k] = (intact[k].gauge_length - intact[0].gauge_length) -
               (joint[k].gauge_length - joint[0].gauge_length);
  }
  for (std::size_t k = 0; k < n; ++k) {  // central differences, one-sided at the ends
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    if (b > a && closure[b] != closure[a])
      stiffness[k] = (stress[b] - stress[a]) / (closure[b] - closure[a]);
  }
  const auto fitted = local_fit_tangent(stress, gauge);
  json points = json::array(), metrics = json::array();
  for (std::size_t k = 0; k < n; ++k) {
    points.push_back({{"stress_Pa", stress[k]},
                      {"closure_m", closure[k]},
                      {"closure_gauge_m", gauge[k]},
                      {"tangent_stiffness_Pa_per_m", stiffness[k]},
                      {"tangent_stiffness_fit_Pa_per_m", fitted[k]},
                      {"joint_contacts", joint[k].joint_contacts},
                      {"second_branch_contacts", joint[k].second_branch},
                      {"relax_steps", joint[k].relax.steps}});
    if (p.required_balance > 0.0 && p.is_required(stress[k]))  // others keep their bytes
      points.back().update({{"balance_corrections", joint[k].balance.corrections},
                            {"balance_steps", joint[k].balance.steps},
                            {"balance_worst_Pa", joint[k].balance.worst}});
  }
  auto at = [&](double s) {  // the schedule point nearest to s
    std::size_t best = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (std::abs(stress[k] - s) < std::abs(stress[best] - s)) best = k;
    return best;
  };
  auto in_range = [&](double s) { return s >= stress.front() * 0.999 && s <= stress.back() * 1.001; };
  std::vector<std::size_t> reported;  // one metric per schedule point, and only in range
  for (double s : {1e6, 5e6, 17.5e6, 25e6, 80e6, 120e6}) {
    if (!in_range(s)) continue;
    const auto k = at(s);
    if (std::find(reported.begin(), reported.end(), k) != reported.end()) continue;
    reported.push_back(k);
    const std::string tag = stress_tag(stress[k]);
    // a tangent of 0 is "no slope found" (too few points, closure not growing), not a stiffness
    if (stiffness[k] > 0.0)
      metrics.push_back({{"name", "static_stiffness_" + tag}, {"value", stiffness[k]}, {"unit", "Pa/m"}});
    if (fitted[k] > 0.0)
      metrics.push_back({{"name", "static_stiffness_fit_" + tag}, {"value", fitted[k]}, {"unit", "Pa/m"}});
    metrics.push_back({{"name", "joint_contacts_" + tag},
                       {"value", joint[k].joint_contacts}, {"unit", "1"}});
  }
  // Named for its two stresses: a schedule that does not reach both has no such rise (a
  // nearest point would pass another ratio off under this name), nor does a zero stiffness.
  if (in_range(1e6) && in_range(120e6) && stiffness[at(1e6)] > 0.0 && stiffness[at(120e6)] > 0.0)
    metrics.push_back({{"name", "stiffness_rise_1_120MPa"},
                       {"value", stiffness[at(120e6)] / stiffness[at(1e6)]}, {"unit", "1"}});
  metrics.push_back({{"name", "closure_max"}, {"value", closure.back()}, {"unit", "m"}});
  metrics.push_back({{"name", "closure_gauge_max"}, {"value", gauge.back()}, {"unit", "m"}});
  metrics.push_back({{"name", "compression_points"}, {"value", n}, {"unit", "1"}});
  json report = {{"points", points},
                 {"gauge", {{"half_length_m", p.gauge_half_length}, {"band_half_width_m", p.gauge_band}}},
                 {"probe_depth_m", p.probe_depth}};
  if (n >= 3) {
    const auto b = fit_bandis(stress, gauge);
    report["bandis"] = {{"K_ni_Pa_per_m", b.K_ni}, {"V_m_m", b.V_m},
                        {"rms_residual_m", b.rms_residual}, {"rms_relative", b.rms_relative},
                        {"iterations", b.iterations}, {"basis", "gauge closure from the first stress"}};
    metrics.push_back({{"name", "bandis_K_ni"}, {"value", b.K_ni}, {"unit", "Pa/m"}});
    metrics.push_back({{"name", "bandis_V_m"}, {"value", b.V_m}, {"unit", "m"}});
    metrics.push_back({{"name", "bandis_rms_relative"}, {"value", b.rms_relative}, {"unit", "1"}});
  }
  report["incremental"] = incremental_json(joint_probes, intact_probes, metrics);
  report["metrics"] = metrics;
  return report;
}

json joint_contact_map(const Model& m) {
  const auto& p = m.particles;
  const auto& c = m.contacts();
  json active = json::array(), hard = json::array();
  for (const auto k : step_contact_order(m)) {  // the order its files have always had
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

}  // namespace bpm
