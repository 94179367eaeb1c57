// The shared intact reference record (joint_shared_reference.hpp,
// docs/roughness_study.md#one-intact-run).
#include "bpm/scenarios/joint_shared_reference.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace bpm {

namespace {

[[noreturn]] void refuse(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}

// The transition report without "reused": runs that settled and runs that
// started from the settled state describe the same transition.
json transition_of(json report) {
  report.erase("reused");
  return report;
}

void require_same(const std::string& source, const std::string& key, const json& recorded,
                  const json& here) {
  if (recorded != here)
    refuse(source, "'" + key + "' = " + recorded.dump() + " differs from this run's " +
                       here.dump() + ": the record was made by another kind of run");
}

// m: the largest distance from a probe's position to its ball in `intact`.
double probe_match(const Model& intact, const ProbePositions& probes) {
  std::unordered_map<std::uint32_t, std::uint32_t> by_id;
  const auto& q = intact.particles;
  for (std::uint32_t i = 0; i < q.size(); ++i) by_id[q.id[i]] = i;
  double worst = 0.0;
  for (std::size_t k = 0; k < probes.ids.size(); ++k)
    for (std::size_t c = 0; c < probes.ids[k].size(); ++c) {
      const auto i = by_id.at(probes.ids[k][c]);
      worst = std::max(worst, std::hypot(q.x[i] - probes.x[k][c], q.y[i] - probes.y[k][c]));
    }
  return worst;
}

}  // namespace

ProbePositions probes_from_record(const Model& jointed, const Traces& record,
                                  const std::string& source) {
  if (!record.meta.contains("sections")) refuse(source, "no 'sections' in its meta");
  std::unordered_map<std::uint32_t, std::uint32_t> by_id;
  const auto& q = jointed.particles;
  for (std::uint32_t i = 0; i < q.size(); ++i) by_id[q.id[i]] = i;
  ProbePositions out;
  for (const auto& s : record.meta.at("sections")) {
    out.heights.push_back(s.at("height_m").get<double>());
    std::vector<double> xs, ys;
    std::vector<std::uint32_t> ids;
    for (const auto& id : s.at("ball_ids")) {
      const auto it = by_id.find(id.get<std::uint32_t>());
      if (it == by_id.end())
        refuse(source, "probe ball " + id.dump() + " is not in --state: it is not a joint cut "
                       "into the same specimen, or the cut removed a probe ball");
      ids.push_back(q.id[it->second]);
      xs.push_back(q.x[it->second]);
      ys.push_back(q.y[it->second]);
    }
    out.ids.push_back(ids);
    out.x.push_back(xs);
    out.y.push_back(ys);
  }
  return out;
}

Traces shared_reference(Traces record, const Model& intact, const JointInjectParams& p,
                        const ProbePositions& probes, const Traces& joint_traces,
                        double joint_height, const std::string& source) {
  json& meta = record.meta;
  for (const char* key : {"frequency_Hz", "amplitude_m_s", "shift_s", "stress_Pa", "sections"})
    if (!meta.contains(key)) refuse(source, std::string("no '") + key + "' in its meta");
  const json& here = joint_traces.meta;
  require_same(source, "frequency_Hz", meta.at("frequency_Hz"), p.frequency);
  require_same(source, "amplitude_m_s", meta.at("amplitude_m_s"), p.amplitude);
  require_same(source, "shift_s", meta.at("shift_s"), p.shift_periods / p.frequency);
  require_same(source, "stress_Pa", meta.at("stress_Pa"), p.stress);
  require_same(source, "polarization", meta.value("polarization", "P"),
               p.polarization == Polarization::S ? "S" : "P");
  require_same(source, "dt_s", record.dt, joint_traces.dt);
  require_same(source, "samples", record.samples(), joint_traces.samples());
  require_same(source, "channels", record.names, joint_traces.names);
  auto& sections = meta.at("sections");
  const auto& ours = here.at("sections");
  if (sections.size() != ours.size()) refuse(source, "its sections are not this run's");
  for (std::size_t k = 0; k < sections.size(); ++k)
    require_same(source, "sections[" + std::to_string(k) + "].ball_ids",
                 sections[k].at("ball_ids"), ours[k].at("ball_ids"));
  // the record continued from the very state this run's reference starts from
  const TransitionReport settled = settled_transition(intact, p);
  if (!meta.contains("transition")) refuse(source, "no 'transition' in its meta");
  require_same(source, "transition", transition_of(meta.at("transition")),
               transition_of(settled.to_json()));
  // what this run's own reference run would have written (joint_dynamic.cpp)
  for (std::size_t k = 0; k < sections.size(); ++k)
    sections[k]["probe_height_m"] = ours[k].at("probe_height_m");
  meta["transition"] = settled.to_json();
  meta["probe_match_max_m"] = probe_match(intact, probes);
  meta["joint_height_m"] = joint_height;
  return record;
}

}  // namespace bpm
