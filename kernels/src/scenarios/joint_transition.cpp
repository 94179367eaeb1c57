// The transition's parameters and report as JSON, and the settled states the
// frequency series and the S runs start from (joint_dynamic.hpp, SettledState;
// docs/joint_shear.md#one-transition-per-state).
#include "bpm/scenarios/joint_dynamic.hpp"

namespace bpm {

TransitionSettings TransitionSettings::from_json(const json& j) {
  reject_unknown_keys(j, {"mass_scale_start", "stages", "steps_per_stage", "damping",
                          "decay_steps", "quiet_steps", "quiet_fraction", "max_rounds"},
                      "dynamic-inject (joint mode, transition)");
  TransitionSettings t;
  t.mass_scale_start = require_number(j, "mass_scale_start", 1.0, 1e12);
  t.stages = static_cast<int>(require_integer(j, "stages", 1, 100));
  t.steps_per_stage = require_integer(j, "steps_per_stage", 0, 100000000);
  t.damping = require_number(j, "damping", 0.0, 0.99);
  t.decay_steps = require_integer(j, "decay_steps", 0, 100000000);
  t.quiet_steps = require_integer(j, "quiet_steps", 1, 100000000);
  t.quiet_fraction = require_positive(j, "quiet_fraction", 1.0);
  t.max_rounds = static_cast<int>(require_integer(j, "max_rounds", 1, 1000));
  return t;
}

json TransitionReport::to_json() const {
  json j = {{"steps", steps}, {"rounds", rounds}, {"rms_velocity_m_s", rms_velocity},
            {"limit_m_s", limit}, {"rms_history_m_s", rms_history}};
  if (reused) j["reused"] = true;  // runs that settle keep their bytes
  return j;
}

TransitionReport TransitionReport::from_json(const json& j) {
  TransitionReport r;
  r.steps = j.at("steps").get<long>();
  r.rounds = j.at("rounds").get<int>();
  r.rms_velocity = j.at("rms_velocity_m_s").get<double>();
  r.limit = j.at("limit_m_s").get<double>();
  r.rms_history = j.at("rms_history_m_s").get<std::vector<double>>();
  return r;
}

json TransitionSettings::to_json() const {
  return {{"mass_scale_start", mass_scale_start}, {"stages", stages},
          {"steps_per_stage", steps_per_stage}, {"damping", damping},
          {"decay_steps", decay_steps}, {"quiet_steps", quiet_steps},
          {"quiet_fraction", quiet_fraction}, {"max_rounds", max_rounds}};
}

json settling_conditions(const JointInjectParams& p) {
  return {{"stress_Pa", p.stress}, {"amplitude_m_s", p.amplitude}, {"dt_s", p.dt},
          {"absorb_cp_m_s", p.absorb_cp}, {"absorb_cs_m_s", p.absorb_cs},
          {"transition", p.transition.to_json()}};
}

void save_settled_state(const std::string& path, const Model& m, const JointInjectParams& p,
                        const TransitionReport& r) {
  Model copy = m;
  copy.meta["settled_transition"] = r.to_json();
  copy.meta["settled_by"] = settling_conditions(p);
  save_state(path, copy);
}

TransitionReport settled_transition(const Model& m, const JointInjectParams& p) {
  if (!m.meta.contains("settled_transition") || !m.meta.contains("settled_by"))
    throw InputError("the state is not a settled one (its meta has no 'settled_transition' and "
                     "'settled_by'): give a state a joint run wrote with --settled-state");
  const json& by = m.meta.at("settled_by");
  const json now = settling_conditions(p);
  for (const auto& [key, value] : now.items())
    if (!by.contains(key) || by.at(key) != value)
      throw ParamError("parameter '" + key + "' = " + value.dump() + " differs from the " +
                       (by.contains(key) ? by.at(key).dump() : std::string("(none)")) +
                       " the settled state was settled with: the allowed value is that one");
  TransitionReport r = TransitionReport::from_json(m.meta.at("settled_transition"));
  r.reused = true;
  return r;
}

}  // namespace bpm
