// compress: static compression tests of a specimen, one mode per table entry.
//   compress --params p.json --state in.bin --out-dir DIR
// writes DIR/result.json (curve and "metrics") and DIR/state.bin (the loaded state).
#include <array>
#include <filesystem>
#include <functional>

#include "app_main.hpp"
#include "bpm/core/io.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/core/staged_directory.hpp"
#include "bpm/scenarios/uniaxial.hpp"

namespace {

struct Mode {
  const char* name;
  std::function<bpm::json(bpm::Model&, const bpm::json&, const std::string& out_dir,
                          const std::string& intact_from)>
      run;
};

// The table of modes; a new test adds a row here.
const std::array<Mode, 2> kModes = {{
    {"uniaxial", [](bpm::Model& m, const bpm::json& j, const std::string&, const std::string& intact) {
       if (!intact.empty()) throw bpm::InputError("--intact-from is for mode \"joint\" only");
       return bpm::run_uniaxial(m, bpm::UniaxialParams::from_json(j));
     }},
    {"joint", [](bpm::Model& m, const bpm::json& j, const std::string& out_dir,
                 const std::string& intact) { return bpm::run_joint_compression(m, j, out_dir, intact); }},
}};

const Mode& find_mode(const std::string& name) {
  std::string known;
  for (const auto& m : kModes) {
    if (name == m.name) return m;
    known += (known.empty() ? "" : ", ") + std::string(m.name);
  }
  throw bpm::ParamError("parameter 'mode' = \"" + name + "\" is not one of " + known);
}

}  // namespace

int main(int argc, char** argv) {
  bpm::CommandLine app{"Static compression test of a specimen (modes: uniaxial, joint).", "compress"};
  std::string params, state, out_dir, intact_from;
  app.add_params_option(params, "parameters (JSON), with 'mode'");
  app.add_option("--state", state, "specimen state file (BPMSTATE)")->required();
  app.add_option("--out-dir", out_dir, "directory for result.json and state.bin")->required();
  app.add_option("--intact-from", intact_from,
                 "joint mode: directory of an earlier joint run whose intact.json (same specimen and "
                 "schedule) replaces the intact run");
  return bpm::app_main(app, argc, argv, [&] {
    const auto j = bpm::read_json_file(params);
    const Mode& mode = find_mode(bpm::require_string(j, "mode"));
    auto model = bpm::load_state(state);
    // the modes read their parameters in run(), after the directory exists:
    // a refusal removes it again if it made it and it stayed empty; what the
    // run writes is staged, so a run that fails part way leaves none of it
    const bool made = std::filesystem::create_directories(out_dir);
    try {
      bpm::StagedDirectory staged(out_dir);
      const auto result = [&] {
        try {
          return mode.run(model, j, staged.path(), intact_from);
        } catch (const bpm::StateError& e) {  // the model does not suit the mode: name its file
          throw bpm::StateError("'" + state + "': " + e.what());
        }
      }();
      bpm::save_state(staged.path() + "/state.bin", model);
      bpm::write_json_atomically(staged.path() + "/result.json", result);
      staged.publish();
    } catch (...) {
      std::error_code ec;  // remove() leaves a directory that is not empty
      if (made) std::filesystem::remove(out_dir, ec);
      throw;
    }
  });
}
