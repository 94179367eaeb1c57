// packing: builds a specimen and writes its state file and report.
// kind "rectangular" / "hexagonal": an organised lattice (lattice.hpp);
// kind "bpm": the unorganised bonded-particle model (genesis.hpp).
// A rectangular lattice with "linear_interface": {K_Pa_per_m, height_m} gets
// the springs across the row nearest to height_m replaced by springs of
// specific stiffness K (joint_waves.hpp): the DDT verification's specimen.
// Optional "wave_dt_s": the timestep the wave stages will use, refused if it
// exceeds the packing's critical wave timestep (reported in every case).
#include "app_main.hpp"
#include "bpm/build/genesis.hpp"
#include "bpm/core/io.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/build/lattice.hpp"
#include "bpm/scenarios/wave.hpp"

#include <optional>

namespace {

struct Built {
  bpm::Model model;
  bpm::json report;
};

Built interface_lattice(const bpm::LatticeParams& lp, const bpm::json& j) {
  bpm::reject_unknown_keys(j, {"K_Pa_per_m", "height_m"}, "packing (linear_interface)");
  const double K = bpm::require_positive(j, "K_Pa_per_m", 1e18);
  const double h = bpm::require_number(j, "height_m", 2.0 * lp.radius, lp.height - 2.0 * lp.radius);
  bpm::LinearInterface li;
  const double k_joint = bpm::joint_spring_for_stiffness(K, lp.rock.kn, 2.0 * lp.radius);
  auto model = bpm::build_linear_interface_lattice(lp, k_joint, h, &li);
  auto report = bpm::packing_report(model);
  report["linear_interface"] = {{"K_Pa_per_m", li.K}, {"K_issue_Pa_per_m", li.K_issue},
                                {"k_joint_N_per_m", li.k_joint}, {"height_m", li.joint_height},
                                {"springs", li.contacts}};
  report["metrics"].push_back({{"name", "interface_K"}, {"value", li.K}, {"unit", "Pa/m"}});
  return {std::move(model), std::move(report)};
}

Built build(const bpm::json& j) {
  const std::string kind = bpm::require_string(j, "kind");
  if (kind != "bpm" && kind != "rectangular" && kind != "hexagonal")
    throw bpm::ParamError("parameter 'kind' = \"" + kind +
                          "\" is not one of bpm, rectangular, hexagonal");
  if (kind == "bpm") {
    bpm::GenesisLog log;
    auto model = bpm::build_bpm(bpm::GenesisParams::from_json(j), &log, true);
    auto report = bpm::bpm_packing_report(model, log);
    return {std::move(model), std::move(report)};
  }
  auto lattice = j;
  lattice.erase("linear_interface");
  const auto lp = bpm::LatticeParams::from_json(lattice);
  if (j.contains("linear_interface")) return interface_lattice(lp, j.at("linear_interface"));
  auto model = bpm::build_lattice(lp);
  auto report = bpm::packing_report(model);
  return {std::move(model), std::move(report)};
}

// The waves' timestep, refused as soon as the packing exists, before any
// wave job: a BPM's balls and contacts exist only after its genesis, so the
// config stage cannot know its critical step (docs/timestep.md).
void check_wave_timestep(Built& b, const std::optional<double>& dt, const std::string& path) {
  const double dt_crit = bpm::wave_critical_timestep(b.model);
  b.report["wave_critical_timestep_s"] = dt_crit;
  b.report["metrics"].push_back(
      {{"name", "wave_critical_timestep"}, {"value", dt_crit}, {"unit", "s"}});
  if (dt && *dt > dt_crit)
    throw bpm::InputError(path + ": parameter 'wave_dt_s' = " + bpm::number_text(*dt) +
                          " s exceeds this packing's critical wave timestep (allowed range (0, " +
                          bpm::number_text(dt_crit) + "] s): lower waves.dt_s");
}

}  // namespace

int main(int argc, char** argv) {
  bpm::CommandLine app{"Build a particle packing (rectangular or hexagonal lattice, or the BPM).",
               "packing"};
  std::string params, out, report;
  app.add_params_option(params, "parameters (JSON)");
  app.add_option("--out", out, "state file to write (BPMSTATE)")->required();
  app.add_option("--report", report, "packing report to write (JSON)")->required();
  return bpm::app_main(app, argc, argv, [&] {
    auto j = bpm::read_json_file(params);
    std::optional<double> wave_dt;
    if (j.is_object() && j.contains("wave_dt_s")) {
      wave_dt = bpm::require_positive(j, "wave_dt_s", 1e-5);
      j.erase("wave_dt_s");
    }
    auto built = build(j);
    check_wave_timestep(built, wave_dt, params);
    bpm::all_or_none({&out, &report}, [&] {
      bpm::save_state(out, built.model);
      bpm::write_json_atomically(report, built.report);
    });
  });
}
