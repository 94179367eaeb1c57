// The incremental probe of a relaxed state: K_inc at the state
// (docs/joint_static.md#incremental-stiffness-k_inc).
//
// The probe reads only the gauge across the joint, so it may run on a block
// of the specimen around the joint instead of the whole of it: the balls
// within probe_half_height of the joint plane, the contacts among them, and
// their contact forces and bond states as they are. The layers that lost
// contacts at the block's edges become its strips: the bottom one is held,
// the top one carries the stress as ball forces, as the whole specimen's do.
// That replaces the force chains which crossed the cut by a uniform load of
// the same mean, a disturbance of a few ball diameters (the chains' length
// scale) that the block first relaxes away at the state's own stress; the
// gauge, 10 mm from the joint, sits 40 mm inside the edges of a 50 mm block.
// The gain is speed: a static relaxation takes a number of passes of the
// slowest standing wave, whose period grows with the height, and each step
// costs in proportion to the balls, so the 0.1 m block of the 0.8 m
// specimen relaxes about 60 times faster.
#include <algorithm>
#include <cmath>

#include "bpm/joint_compress.hpp"
#include "bpm/progress.hpp"
#include "bpm/stepper.hpp"

namespace bpm {

namespace {

double mean_height(const Model& m, const char* group) {
  double s = 0.0;
  const auto balls = m.members(group);
  for (auto i : balls) s += m.particles.y[i];
  return s / static_cast<double>(balls.size());
}

RelaxResult relax_to(Stepper& stepper, RelaxSettings settings, double ratio, double stress) {
  settings.ratio = ratio;
  const auto r = relax(stepper, settings, "probe " + std::to_string(stress / 1e6) + " MPa");
  if (!r.converged)
    throw SimulationError("incremental probe at " + std::to_string(stress / 1e6) +
                          " MPa did not reach the force ratio " + std::to_string(ratio) + " in " +
                          std::to_string(r.steps) + " steps (" + std::to_string(r.ratio) + ")");
  return r;
}

}  // namespace

Model probe_block(const Model& m, double joint_y, double half_height) {
  const auto& p = m.particles;
  const Box box = bounding_box(p);
  if (half_height <= 0.0 || (joint_y - half_height <= box.ymin && joint_y + half_height >= box.ymax))
    return m;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  std::vector<char> keep(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keep[i] = std::abs(p.y[i] - joint_y) <= half_height;
  Model block = m;
  remove_particles(block, keep);
  // a ball that lost a contact lies within 2 r_max of the cut: the strips are those layers
  auto& q = block.particles;
  const GroupMask top = block.groups.add("top"), bottom = block.groups.add("bottom");
  for (std::size_t i = 0; i < q.size(); ++i) {
    q.groups[i] &= ~(top | bottom);
    if (q.y[i] > joint_y + half_height - 2.0 * r_max) q.groups[i] |= top;
    if (q.y[i] < joint_y - half_height + 2.0 * r_max) q.groups[i] |= bottom;
  }
  return block;
}

ProbePoint probe_increment(const Model& m, double stress, const JointCompressParams& p) {
  ProbePoint out;
  out.stress = stress;
  out.delta = p.probe_stress;
  const double joint_y = 0.5 * (mean_height(m, "gauge_upper") + mean_height(m, "gauge_lower"));
  Model block = probe_block(m, joint_y, p.probe_half_height);
  RelaxSettings settings = p.relax;
  settings.reference_force = load_per_ball(block, p.probe_stress);  // the step's own load
  if (block.particles.size() != m.particles.size()) {  // the block's edges, relaxed at the state
    Stepper settle(block, static_step_settings(p.relax.damping),
                   build_boundaries(block, compression_boundaries(block, stress)));
    out.steps += relax_to(settle, settings, p.probe_ratio, stress).steps;
    block.particles.restore_physical_inertia();
  }
  for (const double sign : {1.0, -1.0}) {
    Model probe = block;  // the relaxed block stays as it is for the other sign
    const double s = stress + sign * p.probe_stress;
    Stepper stepper(probe, static_step_settings(p.relax.damping),
                    build_boundaries(probe, compression_boundaries(probe, s)));
    double* gauge[2] = {sign > 0 ? &out.gauge_plus : &out.gauge_minus,
                        sign > 0 ? &out.gauge_plus_half : &out.gauge_minus_half};
    for (int half = 0; half < 2; ++half) {  // the probe ratio, then half of it
      out.steps += relax_to(stepper, settings, half ? 0.5 * p.probe_ratio : p.probe_ratio, s).steps;
      *gauge[half] = gauge_length(probe);
    }
  }
  out.balls = block.particles.size();
  return out;
}

}  // namespace bpm
