// The cut's lines and the roughness of the walls it leaves
// (docs/joint_profiles.md#the-cut, docs/joint_profiles.md#ball-surface).
#include "joint_surface.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "bpm/build/roughness.hpp"

namespace bpm {

namespace {

// Points at which the lift of a shifted upper line is searched for. The
// largest of z(s) - z(s - offset) falls between two of them and is missed by
// at most |z''| (W / 8192)^2 / 8, far below a ball radius for any profile a
// packing can carry.
constexpr int kLiftSamples = 8192;

double upper_lift(const JointProfile& z, double offset) {
  double lift = -kInf;
  for (int k = 0; k <= kLiftSamples; ++k) {
    const double s = z.width() * k / kLiftSamples;
    lift = std::max(lift, z.z(s) - z.z(s - offset));
  }
  return lift;
}

// m, the outer envelope of a half's disks at the points x_first + k spacing:
// the highest point of any of its disks over each point (top, the lower
// half) or the lowest (the upper half); NaN where no disk reaches over it.
// The whole half, not only its wall group: where a shifted upper wall leaves
// a gap wider than wall_gap_m there are no wall balls, but still a surface.
std::vector<double> half_envelope(const Particles& p, GroupMask half, double x_first,
                                  double spacing, std::size_t n, bool top) {
  std::vector<double> env(n, std::nan(""));
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.groups[i] & half)) continue;
    const double r = p.radius[i];
    const double k_lo = std::max(0.0, std::ceil((p.x[i] - r - x_first) / spacing));
    const double k_hi = std::min(static_cast<double>(n) - 1.0, std::floor((p.x[i] + r - x_first) / spacing));
    for (double k = k_lo; k <= k_hi; ++k) {
      const double dx = x_first + k * spacing - p.x[i];
      const double h = std::sqrt(std::max(0.0, r * r - dx * dx));
      double& e = env[static_cast<std::size_t>(k)];
      const double y = top ? p.y[i] + h : p.y[i] - h;
      if (std::isnan(e) || (top ? y > e : y < e)) e = y;
    }
  }
  return env;
}

json measures(const SampledProfile& s) {
  const double z2 = z2_slope(s);
  return {{"rms_height_m", rms_height(s.z_m)},
          {"z2", z2},
          {"jrc", z2 > 0.0 ? json(jrc_from_z2(z2)) : json(nullptr)},
          {"samples", s.x_m.size()}};
}

// A half's envelope and the line it was cut along, at the points where the envelope exists.
json half_measures(const std::vector<double>& x, const std::vector<double>& env,
                   const std::function<double(double)>& line) {
  SampledProfile balls, input;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::isnan(env[k])) continue;
    balls.x_m.push_back(x[k]);
    balls.z_m.push_back(env[k]);
    input.x_m.push_back(x[k]);
    input.z_m.push_back(line(x[k]));
  }
  return {{"balls", measures(balls)}, {"input", measures(input)}};
}

}  // namespace

CutLines cut_lines(const Box& b, const JointParams& p) {
  CutLines c;
  c.y_cut = b.ymin + p.height_fraction * b.height();
  c.x0 = b.xmin;
  if (!p.profile) return c;
  c.profile = &*p.profile;
  c.offset = p.upper_offset;
  // unshifted, the two lines are the same one: no search, no rounding
  if (c.offset != 0.0) c.lift = upper_lift(*p.profile, c.offset);
  return c;
}

// docs/joint_profiles.md#ball-surface
json surface_report(const Model& m, const CutLines& lines, const JointParams& p) {
  const GroupMask lower = m.groups.bit("lower"), upper = m.groups.bit("upper");
  const double diameter = 2.0 * m.mean_radius();
  json by_spacing = json::array();
  for (int diameters : kSurfaceSpacingsInDiameters) {
    const double spacing = diameters * diameter;
    const auto n = static_cast<std::size_t>(std::max(1.0, std::floor(p.profile->width() / spacing)));
    const double x_first = lines.x0 + 0.5 * spacing;
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = x_first + static_cast<double>(k) * spacing;
    const auto top = half_envelope(m.particles, lower, x_first, spacing, n, true);
    const auto bottom = half_envelope(m.particles, upper, x_first, spacing, n, false);
    by_spacing.push_back(
        {{"diameters", diameters},
         {"sample_spacing_m", spacing},
         {"lower", half_measures(x, top, [&](double s) { return lines.lower(s); })},
         {"upper", half_measures(x, bottom, [&](double s) { return lines.upper(s); })},
         {"envelope", {{"x_m", x}, {"lower_m", top}, {"upper_m", bottom}}}});
  }
  return {{"profile_kind", profile_kind_name(p.profile->kind())},
          {"upper_offset_m", lines.offset},
          {"upper_lift_m", lines.lift},
          {"ball_diameter_m", diameter},
          {"by_spacing", by_spacing}};
}

}  // namespace bpm
