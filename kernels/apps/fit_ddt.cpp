// fit-ddt: DDT dynamic stiffness of a joint from extract-waves' joint-mode
// result (K_T from transmission, K_R from reflection, energy balance, group
// delay); see bpm/analysis/ddt.hpp.
#include "app_main.hpp"
#include "bpm/analysis/ddt.hpp"
#include "bpm/analysis/joint_waves.hpp"

namespace {

// The reader's message names the field; this puts the file in front of it.
bpm::JointWaves read_waves(const std::string& path) {
  const auto j = bpm::read_json_file(path);
  try {
    return bpm::joint_waves_from_json(j);
  } catch (const bpm::InputError& e) {
    throw bpm::InputError("'" + path + "': " + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  bpm::CommandLine app{"Fit the DDT joint stiffness to transmitted and reflected spectra.", "fit-ddt"};
  std::string params, waves, out;
  app.add_params_option(params, "fit parameters (JSON: rho_kg_m3, c_p_m_s or c_s_m_s, band_fraction)");
  app.add_option("--waves", waves, "extract-waves result of mode \"joint\" (JSON)")->required();
  app.add_option("--out", out, "result to write (JSON)")->required();
  return bpm::app_main(app, argc, argv, [&] {
    const auto p = bpm::ddt::AnalysisParams::from_json(bpm::read_json_file(params));
    const auto w = read_waves(waves);
    bpm::write_json_atomically(out, bpm::ddt::analyse(w, p));
  });
}
