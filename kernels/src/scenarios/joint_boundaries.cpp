// The boundaries of the joint wave runs (joint_dynamic.hpp), P and S.
#include <memory>

#include "bpm/scenarios/joint_dynamic.hpp"
#include "bpm/scenarios/shear_sides.hpp"
#include "bpm/scenarios/wave.hpp"

namespace bpm {

std::vector<BoundaryCondition> joint_wave_boundaries(const Model& m, const JointInjectParams& p,
                                                     std::shared_ptr<double> gate) {
  const bool shear = p.polarization == Polarization::S;
  if (shear) check_shear_wave(m, p.absorb_cs);
  const Box b = bounding_box(m.particles);
  const double rho = m.meta.at("rho_continuum_kg_m3").get<double>();
  const Ricker pulse{p.frequency, p.amplitude, p.shift_periods / p.frequency};
  BoundaryCondition bottom, top, left, right;
  // the source row is a rigid platen moved along the wave's motion and held
  // across it, as in the resolution study's wave runs (wave.hpp)
  bottom.group = "bottom";
  bottom.fixed = (shear ? kDofY : kDofX) | kDofRot;
  (shear ? bottom.velocity_x : bottom.velocity_y) = [pulse, gate](double t) {
    return t >= *gate ? pulse(t - *gate) : 0.0;
  };
  top.group = "top";
  top.stress_y = -p.stress;  // the static load stays
  top.bf_depth = strip_bf_depth(m, "top", b.width());
  top.absorbing = Absorbing{1, rho, p.absorb_cp, p.absorb_cs};
  left.group = "left";
  right.group = "right";
  left.fixed = right.fixed = kDofX;
  std::vector<BoundaryCondition> held = {bottom, top, left, right};
  return shear ? sides_held_in_y(held) : held;
}

BoundarySet build_joint_wave_boundaries(Model& m, const JointInjectParams& p,
                                        std::shared_ptr<double> gate) {
  if (p.polarization == Polarization::P) return build_boundaries(m, joint_wave_boundaries(m, p, gate));
  // S: the sides keep the x reactions they had while held in x
  JointInjectParams held = p;
  held.polarization = Polarization::P;
  const auto reaction = held_reactions_x(m, joint_wave_boundaries(m, held, gate));
  BoundarySet set = build_boundaries(m, joint_wave_boundaries(m, p, gate));
  load_free_balls_x(set, reaction);
  return set;
}

}  // namespace bpm
