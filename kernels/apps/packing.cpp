// packing: builds a specimen and writes its state file and report.
// kind "rectangular" / "hexagonal": an organised lattice (lattice.hpp);
// kind "bpm": the unorganised bonded-particle model (genesis.hpp).
#include "app_main.hpp"
#include "bpm/genesis.hpp"
#include "bpm/io.hpp"
#include "bpm/lattice.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Build a particle packing (rectangular or hexagonal lattice, or the BPM).",
               "packing"};
  std::string params, out, report;
  app.add_option("--params", params, "parameters (JSON)")->required();
  app.add_option("--out", out, "state file to write (BPMSTATE)")->required();
  app.add_option("--report", report, "packing report to write (JSON)")->required();
  return bpm::app_main(app, argc, argv, [&] {
    const auto j = bpm::read_json_file(params);
    if (bpm::require_string(j, "kind") == "bpm") {
      bpm::GenesisLog log;
      const auto model = bpm::build_bpm(bpm::GenesisParams::from_json(j), &log, true);
      bpm::save_state(out, model);
      bpm::write_json_atomically(report, bpm::bpm_packing_report(model, log));
      return;
    }
    const auto model = bpm::build_lattice(bpm::LatticeParams::from_json(j));
    bpm::save_state(out, model);
    bpm::write_json_atomically(report, bpm::packing_report(model));
  });
}
