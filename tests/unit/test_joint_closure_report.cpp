// The joint report's named metrics (closure_report, joint_closure.cpp) on
// compression points made from an exact Bandis hyperbola, closure
//   delta(s) = V_m s / (K_ni V_m + s),
// on top of a linear intact specimen. A metric named for a stress is written
// only when the schedule reaches that stress: stiffness_rise_1_120MPa is the
// tangent at 120 MPa over the tangent at 1 MPa, and a schedule that stops at
// 25 MPa has no such ratio (the nearest point would pass K(25 MPa) / K(1 MPa)
// off under the name).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bpm/scenarios/joint_compress.hpp"

namespace {

using namespace bpm;

constexpr double kKni = 2e13, kVm = 2e-5;  // Pa/m, m
constexpr double kIntactCompliance = 1e-12;  // m/Pa, the intact specimen's top
constexpr double kGauge = 0.01;               // m, unloaded gauge length

double closure(double s) { return kVm * s / (kKni * kVm + s); }

// Points from stress_min to stress_max, geometric, with the joint's closure
// added to the intact specimen's displacement and taken off its gauge.
std::vector<CompressionPoint> points(double stress_min, double stress_max, int n, bool jointed) {
  std::vector<CompressionPoint> out;
  for (int k = 0; k < n; ++k) {
    CompressionPoint p;
    p.stress = stress_min * std::pow(stress_max / stress_min, static_cast<double>(k) / (n - 1));
    const double joint = jointed ? closure(p.stress) : 0.0;
    p.top_displacement = kIntactCompliance * p.stress + joint;
    p.gauge_length = kGauge - 0.1 * kIntactCompliance * p.stress - joint;
    out.push_back(p);
  }
  return out;
}

json report_of(double stress_min, double stress_max, int n) {
  JointCompressParams params;
  return closure_report(points(stress_min, stress_max, n, true),
                        points(stress_min, stress_max, n, false), {}, {}, params);
}

std::optional<double> metric(const json& report, const std::string& name) {
  for (const auto& m : report.at("metrics"))
    if (m.at("name") == name) return m.at("value").get<double>();
  return std::nullopt;
}

// The report's own tangent at the point nearest to s.
double tangent_at(const json& report, double s) {
  const json* best = nullptr;
  for (const auto& p : report.at("points"))
    if (!best || std::abs(p.at("stress_Pa").get<double>() - s) <
                     std::abs(best->at("stress_Pa").get<double>() - s))
      best = &p;
  return best->at("tangent_stiffness_Pa_per_m").get<double>();
}

TEST(JointClosureReport, TheRiseNeedsBothOfItsStresses) {
  // the paper's schedule: 0.5 to 120 MPa
  const json paper = report_of(0.5e6, 120e6, 31);
  const auto rise = metric(paper, "stiffness_rise_1_120MPa");
  ASSERT_TRUE(rise.has_value());
  EXPECT_DOUBLE_EQ(*rise, tangent_at(paper, 120e6) / tangent_at(paper, 1e6));
  // The report's tangents are differences over neighbouring points (one-sided
  // at the last). Over [a, b] the hyperbola's secant is exactly
  //   (b - a) / (delta(b) - delta(a)) = (K_ni V_m + a)(K_ni V_m + b) / (K_ni V_m^2),
  // so the rise is known in closed form from the schedule: the 120 MPa point
  // is the last (n - 1), and 1 MPa is nearest to point 4 (0.5 MPa * 240^(4/30)).
  const auto& pts = paper.at("points");
  auto s = [&](std::size_t k) { return pts.at(k).at("stress_Pa").get<double>(); };
  const double kv = kKni * kVm;
  const std::size_t last = pts.size() - 1;
  ASSERT_NEAR(s(4), 1.04e6, 0.01e6);
  const double exact = (kv + s(last - 1)) * (kv + s(last)) / ((kv + s(3)) * (kv + s(5)));
  EXPECT_NEAR(*rise / exact, 1.0, 1e-9);  // round-off of closures 1e-4 of the displacements

  // the quick study's schedule: 1 to 25 MPa, no 120 MPa point
  const json quick = report_of(1e6, 25e6, 5);
  EXPECT_FALSE(metric(quick, "stiffness_rise_1_120MPa").has_value());
  EXPECT_TRUE(metric(quick, "static_stiffness_25MPa").has_value());
  EXPECT_FALSE(metric(quick, "static_stiffness_120MPa").has_value());
  // nor one that starts above 1 MPa
  EXPECT_FALSE(metric(report_of(5e6, 120e6, 10), "stiffness_rise_1_120MPa").has_value());
  // nor one whose closure stops growing at the end (a tangent of 0 at 120 MPa: no slope)
  // (both tops where they were at point 29, so the closure is that of point 29 exactly)
  auto flat_joint = points(0.5e6, 120e6, 31, true), flat_intact = points(0.5e6, 120e6, 31, false);
  flat_joint[30].top_displacement = flat_joint[29].top_displacement;
  flat_intact[30].top_displacement = flat_intact[29].top_displacement;
  const json flat = closure_report(flat_joint, flat_intact, {}, {}, JointCompressParams{});
  ASSERT_EQ(flat.at("points").at(30).at("tangent_stiffness_Pa_per_m").get<double>(), 0.0);
  EXPECT_FALSE(metric(flat, "stiffness_rise_1_120MPa").has_value());
  EXPECT_FALSE(metric(flat, "static_stiffness_120MPa").has_value());
}

// A probe of the joint (gauge steps of the jointed and the intact block under
// +-delta). K_inc = 2 delta / (joint's step - intact's); the joint's extra
// step here is `extra` (m) at the probe ratio and `extra_half` at its half.
ProbePoint probe(double stress, double intact_step, double extra, double extra_half) {
  ProbePoint p;
  p.stress = stress;
  p.delta = 2e5;
  p.gauge_plus = -0.5 * (intact_step + extra);
  p.gauge_minus = 0.5 * (intact_step + extra);
  p.gauge_plus_half = -0.5 * (intact_step + extra_half);
  p.gauge_minus_half = 0.5 * (intact_step + extra_half);
  p.sheared = false;
  return p;
}

TEST(JointClosureReport, AProbeThatCannotSeeTheJointHasNoStiffness) {
  JointCompressParams params;
  const auto joint = points(0.5e6, 120e6, 31, true), intact = points(0.5e6, 120e6, 31, false);
  // At 5 MPa the joint adds 1e-7 m, and 1.01e-7 at the half ratio: K_inc = 2 * 2e5 / 1e-7 =
  // 4e12 Pa/m, noise change 1 / 1.01 - 1. At 25 MPa it adds 1e-7 at the probe ratio but
  // nothing at its half: K_inc, and no noise change. At 80 MPa its step is no larger than the
  // intact block's (the equilibrium noise of the probe): unresolved.
  const std::vector<ProbePoint> pj = {probe(5e6, 1e-6, 1e-7, 1.01e-7),
                                      probe(25e6, 1e-6, 1e-7, 0.0),
                                      probe(80e6, 1e-6, -2e-9, -2e-9)};
  const std::vector<ProbePoint> pi = {probe(5e6, 1e-6, 0.0, 0.0), probe(25e6, 1e-6, 0.0, 0.0),
                                      probe(80e6, 1e-6, 0.0, 0.0)};
  const json report = closure_report(joint, intact, pj, pi, params);
  const auto& inc = report.at("incremental");
  ASSERT_EQ(inc.size(), 3u);
  EXPECT_NEAR(inc[0].at("K_inc_Pa_per_m").get<double>(), 4e12, 1e-6 * 4e12);
  EXPECT_NEAR(inc[0].at("noise_change").get<double>(), 1.0 / 1.01 - 1.0, 1e-6);
  EXPECT_NEAR(inc[1].at("K_inc_Pa_per_m").get<double>(), 4e12, 1e-6 * 4e12);
  EXPECT_TRUE(inc[1].at("K_inc_half_ratio_Pa_per_m").is_null());
  EXPECT_TRUE(inc[1].at("noise_change").is_null());
  EXPECT_TRUE(inc[2].at("K_inc_Pa_per_m").is_null());
  EXPECT_TRUE(inc[2].at("noise_change").is_null());
  EXPECT_TRUE(metric(report, "K_inc_5MPa").has_value());
  EXPECT_TRUE(metric(report, "K_inc_noise_change_5MPa").has_value());
  EXPECT_TRUE(metric(report, "K_inc_25MPa").has_value());
  EXPECT_FALSE(metric(report, "K_inc_noise_change_25MPa").has_value());
  EXPECT_FALSE(metric(report, "K_inc_80MPa").has_value());
  EXPECT_FALSE(metric(report, "K_inc_noise_change_80MPa").has_value());
}

}  // namespace
