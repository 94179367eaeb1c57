// dynamic-inject: runs a Ricker wave test on a state and writes the traces.
#include <chrono>

#include "app_main.hpp"
#include "bpm/io.hpp"
#include "bpm/wave.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Inject a Ricker P-wave at the bottom strip and record probe sections.",
               "dynamic-inject"};
  std::string params, state, traces, summary;
  app.add_option("--params", params, "wave-test parameters (JSON)")->required();
  app.add_option("--state", state, "input state file (BPMSTATE)")->required();
  app.add_option("--traces", traces, "trace file to write (BPMTRACE)")->required();
  app.add_option("--summary", summary, "run summary to write (JSON)")->required();
  return bpm::app_main(app, argc, argv, [&] {
    const auto w = bpm::WaveTestParams::from_json(bpm::read_json_file(params));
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
                     {{"name", "ns_per_particle_step"}, {"value", ns}, {"unit", "ns"}}}}});
  });
}
