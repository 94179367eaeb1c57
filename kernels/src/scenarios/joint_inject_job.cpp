// The joint mode of dynamic-inject (bpm/scenarios/joint_inject_job.hpp).
#include "bpm/scenarios/joint_inject_job.hpp"

#include <filesystem>

#include "bpm/core/io.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"
#include "bpm/scenarios/joint_shared_reference.hpp"

namespace bpm {
namespace {

// Refused before any run: what the files given cannot stand for.
void check_files(const JointInjectFiles& f) {
  if (f.reference_state.empty() || f.reference_traces.empty() || f.snapshots.empty())
    throw InputError("mode \"joint\" needs --reference-state, --reference-traces and --snapshots");
  // the shared record stands for a run from a settled state
  if (!f.reference_from.empty() &&
      (!(f.from_settled || f.reference_settled) || !f.settled_reference.empty()))
    throw InputError("--reference-traces-from needs a settled --reference-state "
                     "(--reference-settled or --from-settled) and no --settled-reference-state");
}

// The intact run, or (reference_from) the shared record checked against this run.
JointInjectResult reference_run(Model& intact, const JointInjectParams& p,
                                const ProbePositions& probes, const JointInjectResult& joint_run,
                                double hj, const JointInjectFiles& f) {
  const bool start_settled = f.from_settled || f.reference_settled;
  if (f.reference_from.empty()) {
    std::vector<double> heights;
    for (const auto& s : joint_run.traces.meta["sections"]) heights.push_back(s["probe_height_m"]);
    return run_joint_inject(intact, p, probes, heights, {}, true,
                            {start_settled, f.settled_reference});
  }
  JointInjectResult out;
  out.traces = shared_reference(load_traces(f.reference_from), intact, p, probes,
                                joint_run.traces, hj, f.reference_from);
  out.transition = settled_transition(intact, p);
  return out;
}

json summary_metric(const char* name, double v, const char* unit) {
  return {{"name", name}, {"value", v}, {"unit", unit}};
}

json joint_summary(const JointInjectParams& p, const Model& jointed, const Model& intact, double hj,
             const JointInjectResult& joint_run, const JointInjectResult& ref_run) {
  const auto& tj = joint_run.transition;
  const auto& tr = ref_run.transition;
  // the steps this run took: a reused transition's were taken by another run
  const double n_steps = static_cast<double>(joint_run.steps + (tj.reused ? 0 : tj.steps));
  const double ns = 1e9 * joint_run.wall_time_s /
                    (n_steps * static_cast<double>(jointed.particles.size()));
  return {
      {"stress_Pa", p.stress},
      {"joint_height_m", hj},
      {"rho_continuum_kg_m3", jointed.meta.at("rho_continuum_kg_m3")},
      {"n_particles", jointed.particles.size()},
      {"n_particles_reference", intact.particles.size()},
      {"transition", tj.to_json()},
      {"reference_transition", tr.to_json()},
      {"probe_match_max_m", ref_run.traces.meta["probe_match_max_m"]},
      {"metrics",
       {summary_metric("wall_time", joint_run.wall_time_s + ref_run.wall_time_s, "s"),
        summary_metric("wall_time_joint", joint_run.wall_time_s, "s"),
        summary_metric("wall_time_reference", ref_run.wall_time_s, "s"),
        summary_metric("ns_per_particle_step", ns, "ns"),
        summary_metric("quiet_rms_velocity", tj.rms_velocity, "m/s"),
        summary_metric("quiet_rms_over_amplitude", tj.rms_velocity / p.amplitude, "1"),
        summary_metric("quiet_rms_velocity_reference", tr.rms_velocity, "m/s"),
        summary_metric("transition_rounds", tj.rounds, "1"),
        summary_metric("transition_steps", static_cast<double>(tj.steps), "1"),
        summary_metric("probe_match_max", ref_run.traces.meta["probe_match_max_m"].get<double>(), "m")}}};
}

}  // namespace

json run_joint_inject_job(const json& params, const JointInjectFiles& f) {
  check_files(f);
  const auto p = JointInjectParams::from_json(params);
  auto jointed = load_state(f.state);
  auto intact = load_state(f.reference_state);
  if (intact.particles.size() < jointed.particles.size())
    throw InputError("--reference-state has fewer balls than --state: it is not the intact "
                     "specimen of the jointed one");

  const auto probes = f.probes_from.empty()
                          ? joint_probe_positions(jointed, p)
                          : probes_from_record(jointed, load_traces(f.probes_from), f.probes_from);
  const double hj = joint_line_height(jointed);
  // when the pulse's peak reaches the joint, at the speed of the wave injected
  const double c = p.polarization == Polarization::S ? p.absorb_cs : p.absorb_cp;
  const double t_joint = p.shift_periods / p.frequency + (hj - p.input_height) / c;
  const std::vector<double> snap_times = {t_joint - 0.5 / p.frequency, t_joint,
                                          t_joint + 0.5 / p.frequency};
  // From the joint run's settled state on, the run writes its files one by
  // one: a stop, a refusal of the shared record or a failed write takes back
  // every file of the run, so that none is left from a run that did not finish.
  json summary;
  all_or_none({&f.settled_joint, &f.settled_reference, &f.traces, &f.reference_traces,
               &f.snapshots, &f.summary}, [&] {
    auto joint_run = run_joint_inject(jointed, p, probes, {}, snap_times, true,
                                      {f.from_settled, f.settled_joint});
    auto ref_run = reference_run(intact, p, probes, joint_run, hj, f);
    ref_run.traces.meta["joint_height_m"] = hj;  // the joint run's, for the record
    save_traces(f.traces, joint_run.traces);
    save_traces(f.reference_traces, ref_run.traces);
    write_json_atomically(f.snapshots, {{"joint_height_m", hj}, {"stress_Pa", p.stress},
                                        {"frequency_Hz", p.frequency},
                                        {"amplitude_m_s", p.amplitude},
                                        {"snapshots", joint_run.snapshots}});
    summary = joint_summary(p, jointed, intact, hj, joint_run, ref_run);
    if (!f.summary.empty()) write_json_atomically(f.summary, summary);
  });
  return summary;
}

}  // namespace bpm
