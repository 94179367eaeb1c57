// packing: builds a specimen and writes its state file and report.
// kind "rectangular" / "hexagonal": an organised lattice (lattice.hpp);
// kind "bpm": the unorganised bonded-particle model (genesis.hpp).
// A rectangular lattice with "linear_interface": {K_Pa_per_m, height_m} gets
// the springs across the row nearest to height_m replaced by springs of
// specific stiffness K (joint_waves.hpp): the DDT verification's specimen.
#include "app_main.hpp"
#include "bpm/genesis.hpp"
#include "bpm/io.hpp"
#include "bpm/joint_waves.hpp"
#include "bpm/lattice.hpp"

namespace {

bpm::json interface_lattice(const bpm::LatticeParams& lp, const bpm::json& j,
                            const std::string& out) {
  bpm::reject_unknown_keys(j, {"K_Pa_per_m", "height_m"}, "packing (linear_interface)");
  const double K = bpm::require_positive(j, "K_Pa_per_m", 1e18);
  const double h = bpm::require_number(j, "height_m", 2.0 * lp.radius, lp.height - 2.0 * lp.radius);
  bpm::LinearInterface li;
  const double k_joint = bpm::joint_spring_for_stiffness(K, lp.rock.kn, 2.0 * lp.radius);
  const auto model = bpm::build_linear_interface_lattice(lp, k_joint, h, &li);
  bpm::save_state(out, model);
  auto report = bpm::packing_report(model);
  report["linear_interface"] = {{"K_Pa_per_m", li.K}, {"K_issue_Pa_per_m", li.K_issue},
                                {"k_joint_N_per_m", li.k_joint}, {"height_m", li.joint_height},
                                {"springs", li.contacts}};
  report["metrics"].push_back({{"name", "interface_K"}, {"value", li.K}, {"unit", "Pa/m"}});
  return report;
}

}  // namespace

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
    auto lattice = j;
    lattice.erase("linear_interface");
    const auto lp = bpm::LatticeParams::from_json(lattice);
    if (j.contains("linear_interface")) {
      bpm::write_json_atomically(report, interface_lattice(lp, j.at("linear_interface"), out));
      return;
    }
    const auto model = bpm::build_lattice(lp);
    bpm::save_state(out, model);
    bpm::write_json_atomically(report, bpm::packing_report(model));
  });
}
