#include "bpm/scenarios/joint_intact.hpp"

#include <cstring>

#include "bpm/core/io.hpp"

namespace bpm {

namespace {

// FNV-1a over the bytes of x, y and radius: equal specimens, equal prints.
std::uint64_t fingerprint(const Particles& p) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* v : {&p.x, &p.y, &p.radius})
    for (double d : *v) {
      unsigned char b[sizeof d];
      std::memcpy(b, &d, sizeof d);
      for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    }
  return h;
}

json point_json(const CompressionPoint& c) {
  return {{"stress_Pa", c.stress}, {"top_displacement_m", c.top_displacement},
          {"gauge_length_m", c.gauge_length}};
}

json probe_json(const ProbePoint& q) {
  json j = {{"stress_Pa", q.stress}, {"delta_Pa", q.delta},
            {"gauge_m", {q.gauge_plus, q.gauge_minus, q.gauge_plus_half, q.gauge_minus_half}},
            {"shear_m", {q.shear_plus, q.shear_minus, q.shear_plus_half, q.shear_minus_half}},
            {"steps", q.steps}, {"shear_steps", q.shear_steps}, {"balls", q.balls}};
  if (!q.sheared) j["sheared"] = false;  // files with the shear probe keep their bytes
  return j;
}

ProbePoint probe_from(const json& j) {
  ProbePoint q;
  q.stress = j.at("stress_Pa");
  q.delta = j.at("delta_Pa");
  const auto& g = j.at("gauge_m");
  const auto& s = j.at("shear_m");
  q.gauge_plus = g.at(0), q.gauge_minus = g.at(1), q.gauge_plus_half = g.at(2),
  q.gauge_minus_half = g.at(3);
  q.shear_plus = s.at(0), q.shear_minus = s.at(1), q.shear_plus_half = s.at(2),
  q.shear_minus_half = s.at(3);
  q.steps = j.at("steps"), q.shear_steps = j.at("shear_steps"), q.balls = j.at("balls");
  q.sheared = j.value("sheared", true);
  return q;
}

}  // namespace

json intact_conditions(const Model& intact, double joint_y, const JointCompressParams& p) {
  json c = {{"n_particles", intact.particles.size()},
          {"specimen_fingerprint", fingerprint(intact.particles)},
          {"joint_y_m", joint_y},
          {"stresses_Pa", p.stresses},
          {"required_Pa", p.required},
          {"equilibrium_ratio", p.relax.ratio},
          {"static_solver", p.relax.solver == StaticSolver::kFire ? "fire" : "local_damping"},
          {"damping", p.relax.damping},
          {"load_predictor", p.relax.predict_load},
          {"max_steps_per_increment", p.relax.max_steps},
          {"required_equilibrium_ratio", p.required_ratio},
          {"gauge_half_length_m", p.gauge_half_length},
          {"gauge_band_half_width_m", p.gauge_band},
          {"probe_stress_Pa", p.probe_stress},
          {"probe_equilibrium_ratio", p.probe_ratio},
          {"probe_depth_m", p.probe_depth}};
  if (!p.shear_probe) c["shear_probe"] = false;  // as in probe_json
  if (p.required_balance > 0.0) c["required_balance_Pa"] = p.required_balance;  // likewise
  return c;
}

void save_intact_reference(const std::string& dir, const json& conditions,
                           const IntactReference& r) {
  json points = json::array(), probes = json::array();
  for (const auto& c : r.points) points.push_back(point_json(c));
  for (const auto& q : r.probes) probes.push_back(probe_json(q));
  write_json_atomically(dir + "/intact.json",
                        {{"conditions", conditions}, {"points", points}, {"probes", probes}});
}

IntactReference load_intact_reference(const std::string& dir, const json& conditions) {
  const std::string path = dir + "/intact.json";
  const json j = read_json_file(path);
  if (!j.contains("conditions") || !j.contains("points") || !j.contains("probes"))
    throw InputError(path + ": not an intact reference (needs conditions, points, probes)");
  for (const auto& [key, value] : conditions.items())
    if (!j["conditions"].contains(key) || j["conditions"][key] != value)
      throw InputError(path + ": intact reference made with " + key + " = " +
                       (j["conditions"].contains(key) ? j["conditions"][key].dump() : "nothing") +
                       ", this compression has " + value.dump() + "; allowed: the same value");
  IntactReference r;
  try {
    for (const auto& c : j["points"]) {
      CompressionPoint pt;
      pt.stress = c.at("stress_Pa");
      pt.top_displacement = c.at("top_displacement_m");
      pt.gauge_length = c.at("gauge_length_m");
      r.points.push_back(pt);
    }
    for (const auto& q : j["probes"]) r.probes.push_back(probe_from(q));
  } catch (const json::exception& e) {
    throw InputError(path + ": not an intact reference compress wrote (" + e.what() + ")");
  }
  if (r.points.size() != j["conditions"]["stresses_Pa"].size())
    throw InputError(path + ": " + std::to_string(r.points.size()) + " points for " +
                     std::to_string(j["conditions"]["stresses_Pa"].size()) +
                     " stresses; allowed: one point per stress of the schedule");
  return r;
}

}  // namespace bpm
