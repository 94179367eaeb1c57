// dynamic-inject: runs a Ricker wave test on a state and writes the traces.
//
// Without a "mode" key in the parameters: the wave test of bpm/scenarios/wave.hpp on
// --state. With "mode": "joint": waves across the compressed joint, beside
// its intact reference (bpm/scenarios/joint_inject_job.hpp, which says what each file
// is).
#include <chrono>
#include <cmath>

#include "app_main.hpp"
#include "bpm/core/io.hpp"
#include "bpm/scenarios/joint_inject_job.hpp"
#include "bpm/scenarios/wave.hpp"

int main(int argc, char** argv) {
  bpm::CommandLine app{"Inject a Ricker P or S wave at the bottom strip and record probe sections "
               "(mode \"joint\": across the compressed joint, with an intact reference).",
               "dynamic-inject"};
  std::string params, summary;
  bpm::JointInjectFiles files;  // the wave test reads --state and writes --traces too
  app.add_params_option(params, "wave-test parameters (JSON)");
  app.add_option("--state", files.state, "input state file (BPMSTATE)")->required();
  app.add_option("--traces", files.traces, "trace file to write (BPMTRACE)")->required();
  app.add_option("--summary", summary, "run summary to write (JSON)")->required();
  app.add_option("--reference-state", files.reference_state,
                 "joint mode: the intact specimen at the same stress (BPMSTATE)");
  app.add_option("--reference-traces", files.reference_traces,
                 "joint mode: trace file of the intact reference run to write (BPMTRACE)");
  app.add_option("--snapshots", files.snapshots,
                 "joint mode: ball velocity snapshots near the joint to write (JSON)");
  app.add_option("--settled-state", files.settled_joint,
                 "joint mode: write the jointed state as settled by the transition (BPMSTATE)");
  app.add_option("--settled-reference-state", files.settled_reference,
                 "joint mode: write the intact state as settled by the transition (BPMSTATE)");
  app.add_flag("--from-settled", files.from_settled,
               "joint mode: --state and --reference-state are settled states written by a run "
               "of the same stress: start the pulse at once, with no transition");
  app.add_flag("--reference-settled", files.reference_settled,
               "joint mode: --reference-state alone is a settled state (one intact run shared by "
               "several joints); --state still goes through the transition");
  app.add_option("--probes-from", files.probes_from,
                 "joint mode: record at the balls of this joint run's traces (BPMTRACE of a "
                 "joint cut into the same specimen) instead of choosing them");
  app.add_option("--reference-traces-from", files.reference_from,
                 "joint mode: the intact record of that run (BPMTRACE), checked and written as "
                 "--reference-traces instead of running the intact reference");
  return bpm::app_main(app, argc, argv, [&] {
    const auto j = bpm::read_json_file(params);
    if (j.contains("mode")) {
      const std::string mode = bpm::require_string(j, "mode");
      if (mode != "joint")
        throw bpm::ParamError("parameter 'mode' = \"" + mode +
                              "\" is not joint (leave 'mode' out for the wave test)");
      files.summary = summary;
      bpm::run_joint_inject_job(j, files);
      return;
    }
    const auto w = bpm::WaveTestParams::from_json(j);
    auto model = bpm::load_state(files.state);
    const auto start = std::chrono::steady_clock::now();
    const auto t = bpm::run_wave_test(model, w, true);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double steps = std::ceil(w.duration / w.dt);
    const double ns = 1e9 * wall / (steps * static_cast<double>(model.particles.size()));
    bpm::all_or_none({&files.traces, &summary}, [&] {
      bpm::save_traces(files.traces, t);
      bpm::write_json_atomically(summary, {
          {"n_particles", model.particles.size()}, {"steps", steps}, {"wall_time_s", wall},
          {"metrics", {{{"name", "wall_time"}, {"value", wall}, {"unit", "s"}},
                       {{"name", "ns_per_particle_step"}, {"value", ns}, {"unit", "ns"}},
                       {{"name", "pre_arrival_motion"}, {"value", t.meta["pre_arrival_motion"]},
                        {"unit", "1"}}}}});
    });
  });
}
