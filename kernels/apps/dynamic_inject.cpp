// dynamic-inject: runs a Ricker wave test on a state and writes the traces.
//
// Without a "mode" key in the parameters: the wave test of bpm/wave.hpp on
// --state. With "mode": "joint": waves across the compressed joint
// (bpm/joint_dynamic.hpp). --state is the compressed jointed state; the
// reference is --reference-state, the intact specimen compressed to the same
// stress_Pa (`compress` mode joint writes it as states/intact/<stress>MPa.bin,
// bpm/joint_compress.hpp). Both runs get the same transition and pulse and
// record at the same positions; --traces and --reference-traces are the
// inputs of `extract-waves` joint mode, --snapshots the velocity snapshots of
// the joint run around the joint while the wave crosses it. --probes-from
// and --reference-traces-from share one intact record between the joints of
// one specimen (bpm/joint_shared_reference.hpp).
#include <filesystem>

#include "app_main.hpp"
#include "bpm/io.hpp"
#include "bpm/joint_dynamic.hpp"
#include "bpm/joint_shared_reference.hpp"
#include "bpm/wave.hpp"

namespace {

// Where the joint mode's settled states come from and go (SettledState).
struct SettledFiles {
  bool from_settled = false;        // --from-settled: the input states are settled ones
  bool reference_settled = false;   // --reference-settled: the reference state alone is
  std::string joint, reference;     // --settled-state, --settled-reference-state: write them
  std::string probes_from;          // --probes-from: another joint run's traces
  std::string reference_from;       // --reference-traces-from: its intact record
};

// The intact run, or (--reference-traces-from) the shared record checked against this run.
bpm::JointInjectResult reference_run(bpm::Model& intact, const bpm::JointInjectParams& p,
                                     const bpm::ProbePositions& probes,
                                     const bpm::JointInjectResult& joint_run, double hj,
                                     const SettledFiles& settled) {
  const bool start_settled = settled.from_settled || settled.reference_settled;
  if (settled.reference_from.empty()) {
    std::vector<double> heights;
    for (const auto& s : joint_run.traces.meta["sections"]) heights.push_back(s["probe_height_m"]);
    return bpm::run_joint_inject(intact, p, probes, heights, {}, true,
                                 {start_settled, settled.reference});
  }
  bpm::JointInjectResult out;
  out.traces = bpm::shared_reference(bpm::load_traces(settled.reference_from), intact, p, probes,
                                     joint_run.traces, hj, settled.reference_from);
  out.transition = bpm::settled_transition(intact, p);
  return out;
}

bpm::json run_joint_mode(const bpm::json& j, const std::string& state,
                         const std::string& reference_state, const std::string& traces,
                         const std::string& reference_traces, const std::string& snapshots,
                         const SettledFiles& settled) {
  if (reference_state.empty() || reference_traces.empty() || snapshots.empty())
    throw bpm::InputError(
        "mode \"joint\" needs --reference-state, --reference-traces and --snapshots");
  // refused before any run: the shared record stands for a run from a settled state
  if (!settled.reference_from.empty() &&
      (!(settled.from_settled || settled.reference_settled) || !settled.reference.empty()))
    throw bpm::InputError("--reference-traces-from needs a settled --reference-state "
                          "(--reference-settled or --from-settled) and no --settled-reference-state");
  const auto p = bpm::JointInjectParams::from_json(j);
  auto jointed = bpm::load_state(state);
  auto intact = bpm::load_state(reference_state);
  if (intact.particles.size() < jointed.particles.size())
    throw bpm::InputError("--reference-state has fewer balls than --state: it is not the intact "
                          "specimen of the jointed one");

  const auto probes =
      settled.probes_from.empty()
          ? bpm::joint_probe_positions(jointed, p)
          : bpm::probes_from_record(jointed, bpm::load_traces(settled.probes_from), settled.probes_from);
  const double hj = bpm::joint_line_height(jointed);
  // when the pulse's peak reaches the joint, at the speed of the wave injected
  const double c = p.polarization == bpm::Polarization::S ? p.absorb_cs : p.absorb_cp;
  const double t_joint = p.shift_periods / p.frequency + (hj - p.input_height) / c;
  const std::vector<double> snap_times = {t_joint - 0.5 / p.frequency, t_joint,
                                          t_joint + 0.5 / p.frequency};
  auto joint_run = bpm::run_joint_inject(jointed, p, probes, {}, snap_times, true,
                                         {settled.from_settled, settled.joint});
  // the joint run wrote its settled state: a refusal or a stop from here on takes it back
  auto ref_run = [&] {
    try {
      return reference_run(intact, p, probes, joint_run, hj, settled);
    } catch (...) {
      std::error_code ec;
      for (const auto* path : {&settled.joint, &settled.reference})
        if (!path->empty()) std::filesystem::remove(*path, ec);
      throw;
    }
  }();
  ref_run.traces.meta["joint_height_m"] = hj;  // the joint run's, for the record

  bpm::save_traces(traces, joint_run.traces);
  bpm::save_traces(reference_traces, ref_run.traces);
  bpm::write_json_atomically(snapshots, {{"joint_height_m", hj}, {"stress_Pa", p.stress},
                                         {"frequency_Hz", p.frequency},
                                         {"amplitude_m_s", p.amplitude},
                                         {"snapshots", joint_run.snapshots}});
  const auto& tj = joint_run.transition;
  const auto& tr = ref_run.transition;
  // the steps this run took: a reused transition's were taken by another run
  const double n_steps = static_cast<double>(joint_run.steps + (tj.reused ? 0 : tj.steps));
  const double ns = 1e9 * joint_run.wall_time_s /
                    (n_steps * static_cast<double>(jointed.particles.size()));
  auto metric = [](const char* name, double v, const char* unit) {
    return bpm::json{{"name", name}, {"value", v}, {"unit", unit}};
  };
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
       {metric("wall_time", joint_run.wall_time_s + ref_run.wall_time_s, "s"),
        metric("wall_time_joint", joint_run.wall_time_s, "s"),
        metric("wall_time_reference", ref_run.wall_time_s, "s"),
        metric("ns_per_particle_step", ns, "ns"),
        metric("quiet_rms_velocity", tj.rms_velocity, "m/s"),
        metric("quiet_rms_over_amplitude", tj.rms_velocity / p.amplitude, "1"),
        metric("quiet_rms_velocity_reference", tr.rms_velocity, "m/s"),
        metric("transition_rounds", tj.rounds, "1"),
        metric("transition_steps", static_cast<double>(tj.steps), "1"),
        metric("probe_match_max", ref_run.traces.meta["probe_match_max_m"].get<double>(), "m")}}};
}

}  // namespace

int main(int argc, char** argv) {
  bpm::CommandLine app{"Inject a Ricker P or S wave at the bottom strip and record probe sections "
               "(mode \"joint\": across the compressed joint, with an intact reference).",
               "dynamic-inject"};
  std::string params, state, traces, summary, reference_state, reference_traces, snapshots;
  app.add_option("--params", params, "wave-test parameters (JSON)")->required();
  app.add_option("--state", state, "input state file (BPMSTATE)")->required();
  app.add_option("--traces", traces, "trace file to write (BPMTRACE)")->required();
  app.add_option("--summary", summary, "run summary to write (JSON)")->required();
  app.add_option("--reference-state", reference_state,
                 "joint mode: the intact specimen at the same stress (BPMSTATE)");
  app.add_option("--reference-traces", reference_traces,
                 "joint mode: trace file of the intact reference run to write (BPMTRACE)");
  app.add_option("--snapshots", snapshots,
                 "joint mode: ball velocity snapshots near the joint to write (JSON)");
  SettledFiles settled;
  app.add_option("--settled-state", settled.joint,
                 "joint mode: write the jointed state as settled by the transition (BPMSTATE)");
  app.add_option("--settled-reference-state", settled.reference,
                 "joint mode: write the intact state as settled by the transition (BPMSTATE)");
  app.add_flag("--from-settled", settled.from_settled,
               "joint mode: --state and --reference-state are settled states written by a run "
               "of the same stress: start the pulse at once, with no transition");
  app.add_flag("--reference-settled", settled.reference_settled,
               "joint mode: --reference-state alone is a settled state (one intact run shared by "
               "several joints); --state still goes through the transition");
  app.add_option("--probes-from", settled.probes_from,
                 "joint mode: record at the balls of this joint run's traces (BPMTRACE of a "
                 "joint cut into the same specimen) instead of choosing them");
  app.add_option("--reference-traces-from", settled.reference_from,
                 "joint mode: the intact record of that run (BPMTRACE), checked and written as "
                 "--reference-traces instead of running the intact reference");
  return bpm::app_main(app, argc, argv, [&] {
    const auto j = bpm::read_json_file(params);
    if (j.contains("mode")) {
      const std::string mode = bpm::require_string(j, "mode");
      if (mode != "joint")
        throw bpm::ParamError("parameter 'mode' = \"" + mode +
                              "\" is not joint (leave 'mode' out for the wave test)");
      bpm::write_json_atomically(
          summary, run_joint_mode(j, state, reference_state, traces, reference_traces, snapshots,
                                  settled));
      return;
    }
    const auto w = bpm::WaveTestParams::from_json(j);
    auto model = bpm::load_state(state);
    const auto start = std::chrono::steady_clock::now();
    const auto t = bpm::run_wave_test(model, w, true);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double steps = std::ceil(w.duration / w.dt);
    const double ns = 1e9 * wall / (steps * static_cast<double>(model.particles.size()));
    bpm::save_traces(traces, t);
    bpm::write_json_atomically(summary, {
        {"n_particles", model.particles.size()}, {"steps", steps}, {"wall_time_s", wall},
        {"metrics", {{{"name", "wall_time"}, {"value", wall}, {"unit", "s"}},
                     {{"name", "ns_per_particle_step"}, {"value", ns}, {"unit", "ns"}},
                     {{"name", "pre_arrival_motion"}, {"value", t.meta["pre_arrival_motion"]},
                      {"unit", "1"}}}}});
  });
}
