// The incremental probes of a relaxed state: K_inc at the state
// (docs/joint_static.md#incremental-stiffness-k_inc), and its shear
// counterpart K_s,inc, with the sides released in x
// (docs/joint_shear.md#the-static-shear-probe).
//
// The probe reads only the gauge across the joint, so it runs on the part of
// the specimen above a cut probe_depth below the joint plane: the balls above
// it with their contacts, contact forces and bond states as they are. The
// layer that lost contacts at the cut becomes the new bottom strip and is
// held where it is, so the block is in the state's equilibrium exactly (the
// held balls take whatever reaction they need) and nothing above the cut,
// the loaded top included, is changed. What the cut changes is the support of
// the probe's increment: a held base under probe_depth of rock instead of the
// rest of the column, a difference that decays with the distance from the
// joint over about the specimen's width (Saint-Venant).
// The gain is speed: a static relaxation takes a number of passes of the
// slowest standing wave, whose period grows with the height, and each step
// costs in proportion to the balls: the paper study's 0.8 m specimen, cut
// 0.135 m below its joint at 0.656 m, keeps 0.28 m.
#include <algorithm>
#include <cmath>

#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/shear_sides.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

namespace {

RelaxResult relax_to(Stepper& stepper, RelaxSettings settings, double ratio,
                     const std::string& what) {
  settings.ratio = ratio;
  const auto r = relax(stepper, settings, "probe " + what);
  if (!r.converged)
    throw SimulationError("incremental probe " + what + " did not reach the force ratio " +
                          number_text(ratio) + " in " + std::to_string(r.steps) +
                          " steps (ratio " + number_text(r.ratio) + ")");
  return r;
}

std::string mpa(double stress) { return number_text(stress / 1e6) + " MPa"; }

// The probes are small and the block is in its linear range there, so the
// unloading probe starts from the mirror image of the loading one's
// displacement (docs/static_solver.md#the-load-predictor).
Displacement mirrored(const Model& loaded, const Model& start) {
  const auto &a = loaded.particles, &b = start.particles;
  Displacement d{b.x, b.y, b.theta};
  for (std::size_t i = 0; i < b.size(); ++i) {
    d.x[i] = b.x[i] - a.x[i];
    d.y[i] = b.y[i] - a.y[i];
    d.theta[i] = b.theta[i] - a.theta[i];
  }
  return d;
}

// The whole specimen's predicted displacement restricted to the block's balls
// (probe_block keeps them in order), less the mean of its held base layer:
// the block is supported at the cut, where the specimen moved with the rock below.
Displacement block_part(const Model& m, const Displacement& d, const Model& block, double cut) {
  if (block.particles.size() == m.particles.size()) return d;
  Displacement out;
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    if (m.particles.y[i] < cut) continue;
    out.x.push_back(d.x[i]);
    out.y.push_back(d.y[i]);
    out.theta.push_back(d.theta[i]);
  }
  const auto base = block.members("bottom");
  const double bx = mean_over(out.x, base), by = mean_over(out.y, base);
  for (std::size_t i = 0; i < out.x.size(); ++i) {
    out.x[i] -= bx;
    out.y[i] -= by;
  }
  return out;
}

// The shear probe of probe_increment on the same relaxed block: +dtau, then
// -dtau from the mirror image of +dtau's displacement.
void probe_shear(const Model& block, double stress, const JointCompressParams& p,
                 RelaxSettings settings, ProbePoint& out) {
  Displacement unload;
  for (const double sign : {1.0, -1.0}) {
    Model probe = block;
    settings.predicted = sign > 0 || !p.relax.predict_load ? nullptr : &unload;
    const std::string what = "in shear " + mpa(sign * p.probe_stress) + " at " + mpa(stress);
    Stepper stepper(probe, static_step_settings(p.relax.damping),
                    shear_probe_boundaries(probe, stress, sign * p.probe_stress));
    double* shear[2] = {sign > 0 ? &out.shear_plus : &out.shear_minus,
                        sign > 0 ? &out.shear_plus_half : &out.shear_minus_half};
    for (int half = 0; half < 2; ++half) {
      out.shear_steps +=
          relax_to(stepper, settings, half ? 0.5 * p.probe_ratio : p.probe_ratio, what).steps;
      settings.predicted = nullptr;
      *shear[half] = gauge_shear(probe);
    }
    if (sign > 0) unload = mirrored(probe, block);
  }
}

}  // namespace

Model probe_block(const Model& m, double joint_y, double depth) {
  const auto& p = m.particles;
  if (depth <= 0.0 || joint_y - depth <= bounding_box(p).ymin) return m;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  std::vector<char> keep(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keep[i] = p.y[i] >= joint_y - depth;
  Model block = m;
  remove_particles(block, keep);
  // a ball that lost a contact lies within 2 r_max of the cut: that layer is the strip
  auto& q = block.particles;
  const GroupMask bottom = block.groups.add("bottom");
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.y[i] < joint_y - depth + 2.0 * r_max) q.groups[i] |= bottom;
  return block;
}

ProbePoint probe_increment(const Model& m, double stress, const JointCompressParams& p,
                           const Displacement* loading) {
  ProbePoint out;
  out.stress = stress;
  out.delta = p.probe_stress;
  const double joint_y = 0.5 * (mean_y(m, m.members("gauge_upper")) + mean_y(m, m.members("gauge_lower")));
  const Model block = probe_block(m, joint_y, p.probe_depth);
  RelaxSettings settings = p.relax;
  settings.reference_force = load_per_ball(block, p.probe_stress);  // the step's own load
  Displacement load, unload;
  if (loading) load = block_part(m, *loading, block, joint_y - p.probe_depth);
  for (const double sign : {1.0, -1.0}) {
    Model probe = block;  // the relaxed block stays as it is for the other sign
    settings.predicted = sign > 0 ? (loading ? &load : nullptr)
                                  : (p.relax.predict_load ? &unload : nullptr);
    const double s = stress + sign * p.probe_stress;
    Stepper stepper(probe, static_step_settings(p.relax.damping),
                    build_boundaries(probe, compression_boundaries(probe, s)));
    double* gauge[2] = {sign > 0 ? &out.gauge_plus : &out.gauge_minus,
                        sign > 0 ? &out.gauge_plus_half : &out.gauge_minus_half};
    for (int half = 0; half < 2; ++half) {  // the probe ratio, then half of it
      out.steps += relax_to(stepper, settings, half ? 0.5 * p.probe_ratio : p.probe_ratio,
                            "at " + mpa(s)).steps;
      settings.predicted = nullptr;
      *gauge[half] = gauge_length(probe);
    }
    if (sign > 0) unload = mirrored(probe, block);
  }
  out.sheared = p.shear_probe;
  if (out.sheared) probe_shear(block, stress, p, settings, out);
  out.balls = block.particles.size();
  return out;
}

BoundarySet shear_probe_boundaries(Model& m, double stress, double shear) {
  const auto held = compression_boundaries(m, stress);
  const auto reaction = held_reactions_x(m, held);
  auto released = sides_held_in_y(held);
  for (auto& c : released)
    if (c.group == "top") c.stress_x = shear;
  BoundarySet set = build_boundaries(m, released);
  load_free_balls_x(set, reaction);
  return set;
}

}  // namespace bpm
