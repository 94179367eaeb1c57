// Bad-input catalogue, parameter files: for every executable a missing key,
// a wrong type, an out-of-range number, a number no double holds (1e999), a
// non-finite number spelt as a string, an unknown key and a bad enum string.
// Each is refused with exit 2 and one line naming the file, the key, the
// value and the allowed range.
#include <algorithm>

#include "bpm/build/lattice.hpp"
#include "catalogue_helpers.hpp"

using namespace catalogue;
using cli_test::extract_params;
using cli_test::inject_params;
using cli_test::packing_params;

namespace {

// j with `key` set to `value` (or removed, for a null value).
json with(json j, const std::string& key, const json& value) {
  if (value.is_null()) j.erase(key);
  else j[key] = value;
  return j;
}

// A value that appears once in a dump, replaced by raw JSON text.
constexpr double kSentinel = 12345.5;

// A bad value of a readable parameters file is named after that file
// (app_main.hpp); a file that is not JSON names itself in its own words.
std::vector<std::string> naming_file(std::vector<std::string> needles, const std::string& file) {
  const bool unreadable = std::any_of(needles.begin(), needles.end(), [](const std::string& n) {
    return n == "not valid JSON";
  });
  if (!unreadable) needles.push_back(": error: " + file + ": ");
  return needles;
}

Case packing(const std::string& name, const json& j, std::vector<std::string> needles) {
  return {name, "packing", {{"p.json", text(j)}}, "--params p.json --out o.state --report r.json",
          2, naming_file(std::move(needles), "p.json")};
}
Case packing_spelt(const std::string& name, const std::string& key, const std::string& raw,
                   std::vector<std::string> needles) {
  return {name, "packing", {{"p.json", spelt(with(packing_params(), key, kSentinel), "12345.5", raw)}},
          "--params p.json --out o.state --report r.json", 2, naming_file(std::move(needles), "p.json")};
}

json uniaxial() {
  return {{"mode", "uniaxial"}, {"stresses_Pa", {1e6, 2e6}}, {"equilibrium_ratio", 1e-3},
          {"damping", 0.7}, {"max_steps_per_increment", 1000}};
}
// joint mode's compression object (the joint's own keys are read after it)
json joint_compression() {
  return {{"stress_min_Pa", 1e6}, {"stress_max_Pa", 5e6}, {"n_increments", 2},
          {"required_Pa", {5e6}}, {"equilibrium_ratio", 1e-4}, {"max_steps_per_increment", 1000},
          {"damping", 0.7}, {"gauge_half_length_m", 5e-3}, {"gauge_band_half_width_m", 1e-3},
          {"probe_stress_Pa", 2e5}, {"probe_equilibrium_ratio", 1e-6}};
}
Case compress(const std::string& name, const std::function<std::string()>& params,
              std::vector<std::string> needles) {
  return {name, "compress", {{"c.json", params}, {"in.state", Catalogue::state}},
          "--params c.json --state in.state --out-dir out", 2, naming_file(std::move(needles), "c.json")};
}

// A state the uniaxial test cannot use: an x-periodic lattice has no lateral strips.
std::string periodic_state() {
  auto params = cli_test::packing_params();
  params["periodic_x"] = true;
  params["width_m"] = 15 * 2 * params["radius_m"].get<double>();  // whole diameters
  TempDir d("bpm_catalogue_state");
  bpm::save_state(d / "p.state", bpm::build_lattice(bpm::LatticeParams::from_json(params)));
  return cli_test::read_text(d / "p.state");
}

Case inject(const std::string& name, const std::function<std::string()>& params,
            std::vector<std::string> needles) {
  return {name, "dynamic-inject", {{"w.json", params}, {"in.state", Catalogue::state}},
          "--params w.json --state in.state --traces o.trace --summary s.json", 2,
          naming_file(std::move(needles), "w.json")};
}

Case extract(const std::string& name, const std::function<std::string()>& params,
             std::vector<std::string> needles) {
  return {name, "extract-waves", {{"x.json", params}, {"in.trace", Catalogue::trace}},
          "--params x.json --traces in.trace --reference in.trace --out o.json", 2,
          naming_file(std::move(needles), "x.json")};
}
json joint_extract() {
  return {{"mode", "joint"},       {"input_section", 0},    {"reflected_section", 1},
          {"transmitted_section", 2}, {"joint_height_m", 0.03}, {"c_p_m_s", 5000.0},
          {"window_pre_s", 2e-5},  {"window_length_s", 6e-5}, {"taper", 0.05},
          {"pad_factor", 4},       {"f_max_Hz", 2e5}};
}

json ddt() { return {{"rho_kg_m3", 2977.0}, {"c_p_m_s", 5000.0}, {"band_fraction", 0.1}}; }
// fit-ddt reads its parameters first: the waves file is not reached.
Case fit(const std::string& name, const std::function<std::string()>& params,
         std::vector<std::string> needles) {
  return {name, "fit-ddt", {{"f.json", params}}, "--params f.json --waves none.json --out o.json",
          2, naming_file(std::move(needles), "f.json")};
}
// Good parameters, a bad waves file.
Case fit_waves(const std::string& name, const json& waves, std::vector<std::string> needles) {
  return {name, "fit-ddt", {{"f.json", text(ddt())}, {"w.json", text(waves)}},
          "--params f.json --waves w.json --out o.json", 2, std::move(needles)};
}
json joint_waves_stub() {
  return {{"mode", "joint"}, {"sections_m", {{"input", 0.01}, {"reflected", 0.02},
                                             {"transmitted", 0.04}, {"joint", 0.03}}}};
}

// JSON writes a NaN as null.
json null_c_p() {
  auto j = joint_waves_stub();
  j["c_p_m_s"] = nullptr;
  return j;
}

std::vector<Case> cases() {
  const auto p = packing_params();
  std::vector<Case> c = {
      packing("PackingMissingKey", with(p, "kn_N_per_m", nullptr),
              {"missing parameter 'kn_N_per_m'"}),
      packing("PackingWrongType", with(p, "friction", "0.5"),
              {"'friction' = \"0.5\" is not a number"}),
      packing("PackingOutOfRange", with(p, "kn_N_per_m", -1.0),
              {"'kn_N_per_m' = -1", "out of range (0, 1e+15]"}),
      packing("PackingRadiusAboveItsBound", with(p, "radius_m", 2.0), {"'radius_m' = 2", "(0, 1]"}),
      packing("PackingStripDeeperThanHalfTheWidth", with(p, "strip_depth_m", 0.011),
              {"'strip_depth_m' = 0.011", "(0, 0.01]"}),
      packing("PackingTooManyDisks", with(p, "radius_m", 1e-6),
              {"holds about", "disks (allowed: at most 5000000)"}),
      packing_spelt("PackingNumberOverflow", "radius_m", "1e999",
                    {"p.json", "not valid JSON", "number overflow", "1e999"}),
      packing_spelt("PackingLiteralNaN", "radius_m", "NaN", {"p.json", "not valid JSON"}),
      packing("PackingNaNAsString", with(p, "radius_m", "NaN"),
              {"'radius_m' = \"NaN\" is not a number"}),
      packing("PackingInfinityAsString", with(p, "height_m", "Infinity"),
              {"'height_m' = \"Infinity\" is not a number"}),
      packing("PackingUnknownKey", with(p, "kn_N_m", 1.0), {"unknown parameter 'kn_N_m'", "allowed:"}),
      packing("PackingBadKind", with(p, "kind", "square"),
              {"'kind' = \"square\"", "bpm, rectangular, hexagonal"}),
      // the waves' timestep, checked against the packing as soon as it is built
      packing("PackingWaveTimestepAboveCritical", with(p, "wave_dt_s", 1e-6),
              {"p.json", "'wave_dt_s' = 1e-06", "critical wave timestep", "allowed range (0, "}),
      packing("PackingWaveTimestepOutOfRange", with(p, "wave_dt_s", -1.0),
              {"'wave_dt_s' = -1", "(0, 1e-05]"}),

      compress("CompressMissingMode", text(with(uniaxial(), "mode", nullptr)),
               {"missing parameter 'mode'"}),
      compress("CompressBadMode", text(with(uniaxial(), "mode", "triaxial")),
               {"'mode' = \"triaxial\"", "uniaxial, joint"}),
      compress("CompressModeWrongType", text(with(uniaxial(), "mode", 3)),
               {"'mode' = 3 is not a string"}),
      compress("CompressUnknownKey", text(with(uniaxial(), "stress_Pa", 1e6)),
               {"unknown parameter 'stress_Pa'"}),
      compress("CompressOutOfRange", text(with(uniaxial(), "damping", 1.5)),
               {"'damping' = 1.5", "[0, 0.99]"}),
      compress("CompressUnknownStaticSolver", text(with(uniaxial(), "static_solver", "cg")),
               {"'static_solver' = \"cg\"", "fire, local_damping"}),
      compress("CompressLoadPredictorNotBoolean", text(with(uniaxial(), "load_predictor", "yes")),
               {"'load_predictor' = \"yes\"", "true or false"}),
      compress("CompressShearProbeNotBoolean",
               text({{"mode", "joint"}, {"joint", json::object()},
                     {"compression", with(joint_compression(), "shear_probe", "no")}}),
               {"'shear_probe' = \"no\"", "true or false"}),
      compress("CompressBalanceNotPositive",
               text({{"mode", "joint"}, {"joint", json::object()},
                     {"compression", with(joint_compression(), "required_balance_Pa", 0.0)}}),
               {"'required_balance_Pa' = 0", "(0, 5e+06]"}),
      {"CompressStateWithoutLateralStrips", "compress",
       {{"c.json", text(uniaxial())}, {"in.state", periodic_state}},
       "--params c.json --state in.state --out-dir out", 2,
       {"'in.state': uniaxial test: the lateral strips hold no ball"}},
      // 1 MPa and 1.004 MPa: 0.4 % apart (not merged), one state name
      compress("CompressTwoStatesOfOneName",
               text({{"mode", "joint"}, {"joint", json::object()},
                     {"compression", with(joint_compression(), "required_Pa", {1.004e6, 5e6})}}),
               {"stresses 1e+06 and 1.004e+06 Pa", "would both be saved as 1MPa.bin",
                "allowed: points whose states' names differ"}),
      // a value just past its bound is printed in full, not rounded onto the bound
      compress("CompressJustAboveTheBound", text(with(uniaxial(), "damping", 0.9900001)),
               {"'damping' = 0.9900001 is out of range [0, 0.99]"}),
      compress("CompressJustOffAnInteger",
               text(with(uniaxial(), "max_steps_per_increment", 1000.0000001)),
               {"'max_steps_per_increment' = 1000.0000001 must be an integer in [100, 100000000]"}),
      compress("CompressListEntryOutOfRange", text(with(uniaxial(), "stresses_Pa", {-1.0})),
               {"'stresses_Pa[0]' = -1", "[0, 1e+10]"}),
      compress("CompressNoLoad", text(with(uniaxial(), "stresses_Pa", {0.0})),
               {"'stresses_Pa' has no stress above 0 Pa", "the last above 0"}),
      compress("CompressNumberOverflow",
               spelt(with(uniaxial(), "damping", kSentinel), "12345.5", "-1e999"),
               {"c.json", "not valid JSON", "number overflow"}),

      inject("InjectMissingKey", text(with(inject_params(), "duration_s", nullptr)),
             {"missing parameter 'duration_s'"}),
      inject("InjectWrongType", text(with(inject_params(), "record_every", "2")),
             {"'record_every' = \"2\" is not a number"}),
      // steps and samples the run could not hold: refused before any allocation
      inject("InjectTooManySteps", text(with(inject_params(), "dt_s", 1e-300)),
             {"'duration_s' = 2e-06 s and 'dt_s' = 1e-300 s make 2e+294 steps",
              "allowed: at most 1e+08 steps and 1e+07 samples"}),
      inject("InjectTooManySamples",
             text(with(with(inject_params(), "duration_s", 1.0), "record_every", 1)),
             {"make 2e+07 steps and, at 'record_every' = 1, 2e+07 samples a channel"}),
      inject("InjectOutOfRange", text(with(inject_params(), "amplitude_m_s", 1000.0)),
             {"'amplitude_m_s' = 1000", "(0, 100]"}),
      inject("InjectNotAnInteger", text(with(inject_params(), "probes_per_section", 2.5)),
             {"'probes_per_section' = 2.5", "integer in [1, 1000]"}),
      inject("InjectSectionsRepeated", text(with(inject_params(), "sections_m", {0.004, 0.004})),
             {"'sections_m' must increase: entry 1 = 0.004 m"}),
      inject("InjectSectionsWithinABall",
             text(with(inject_params(), "sections_m", {0.004, 0.0041})),
             {"sections at 0.004 and 0.0041 m pick the same probe balls", "ball diameter"}),
      inject("InjectNumberOverflow",
             spelt(with(inject_params(), "dt_s", kSentinel), "12345.5", "1e999"),
             {"w.json", "not valid JSON", "1e999"}),
      inject("InjectInfinityAsString", text(with(inject_params(), "duration_s", "Infinity")),
             {"'duration_s' = \"Infinity\" is not a number"}),
      inject("InjectBadPolarization", text(with(inject_params(), "polarization", "SH")),
             {"'polarization' = \"SH\" is not one of P, S"}),
      inject("InjectUnknownKey", text(with(inject_params(), "absorb_c", 1.0)),
             {"unknown parameter 'absorb_c'"}),
      inject("InjectBadMode", text(with(inject_params(), "mode", "joints")),
             {"'mode' = \"joints\" is not joint"}),
      // the shared intact record stands for a run from a settled state: refused before any run
      {"InjectSharedRecordNeedsSettledReference", "dynamic-inject",
       {{"w.json", text(with(inject_params(), "mode", "joint"))}, {"in.state", Catalogue::state}},
       "--params w.json --state in.state --traces o.trace --summary s.json --reference-state "
       "in.state --reference-traces r.trace --snapshots n.json --reference-traces-from in.state",
       2, {"--reference-traces-from needs a settled --reference-state"}},
      inject("InjectTimestepAboveCritical", text(with(inject_params(), "dt_s", 1e-6)),
             {"dt = 1e-06 s", "critical timestep", "allowed range (0, "}),

      extract("ExtractMissingKey", text(with(extract_params(), "reference_section", nullptr)),
              {"missing parameter 'reference_section'"}),
      extract("ExtractWrongType", text(with(extract_params(), "reference_section", "0")),
              {"'reference_section' = \"0\" is not a number"}),
      extract("ExtractOutOfRange", text(with(extract_params(), "reference_section", 5)),
              {"'reference_section' = 5", "[0, 1]"}),
      extract("ExtractNumberOverflow",
              spelt(with(extract_params(), "reference_section", kSentinel), "12345.5", "1e999"),
              {"x.json", "not valid JSON"}),
      extract("ExtractUnknownKey", text(with(extract_params(), "reference", 0)),
              {"unknown parameter 'reference'"}),
      extract("ExtractBadMode", text(with(extract_params(), "mode", "fast")),
              {"'mode' = \"fast\"", "speed, joint, reflection"}),
      extract("ExtractSpeedSectionsNotAPair", text(with(extract_params(), "speed_sections", 1)),
              {"'speed_sections' = 1 must be a list of two section indices in [0, 1]"}),
      extract("ExtractJointTaperOutOfRange", text(with(joint_extract(), "taper", 2.0)),
              {"'taper' = 2", "[0, 1]"}),
      extract("ExtractJointBothWaveSpeeds", text(with(joint_extract(), "c_s_m_s", 3000.0)),
              {"exactly one of 'c_p_m_s' (a P wave) and 'c_s_m_s' (an S wave)"}),

      fit("FitMissingKey", text(with(ddt(), "rho_kg_m3", nullptr)), {"missing parameter 'rho_kg_m3'"}),
      fit("FitWrongType", text(with(ddt(), "c_p_m_s", "fast")),
          {"'c_p_m_s' = \"fast\" is not a number"}),
      fit("FitOutOfRange", text(with(ddt(), "band_fraction", 1.5)),
          {"'band_fraction' = 1.5", "[0.0001, 0.99]"}),
      fit("FitNumberOverflow", spelt(with(ddt(), "c_p_m_s", kSentinel), "12345.5", "1e999"),
          {"f.json", "not valid JSON"}),
      fit("FitUnknownKey", text(with(ddt(), "rho", 1.0)), {"unknown parameter 'rho'"}),
      fit("FitBothWaveSpeeds", text(with(ddt(), "c_s_m_s", 3000.0)),
          {"exactly one of 'c_p_m_s' (a P wave) and 'c_s_m_s' (an S wave)", "(0, 100000]"}),
      fit("FitNoWaveSpeed", text(with(ddt(), "c_p_m_s", nullptr)),
          {"exactly one of 'c_p_m_s' (a P wave) and 'c_s_m_s' (an S wave)"}),
      fit("FitShearSpeedOutOfRange", text(with(with(ddt(), "c_p_m_s", nullptr), "c_s_m_s", -1.0)),
          {"'c_s_m_s' = -1", "(0, 100000]"}),
      fit_waves("FitWavesOfAnotherMode", {{"mode", "speed"}},
                {"'w.json'", "not an extract-waves result of mode \"joint\""}),
      fit_waves("FitWavesMissingField", joint_waves_stub(),
                {"'w.json'", "missing field 'c_p_m_s'"}),
      fit_waves("FitWavesNaNWrittenAsNull", null_c_p(), {"'w.json'", "field 'c_p_m_s' = null is not a number"}),
  };
  return c;
}

class ParamsCatalogue : public Catalogue {};

TEST_P(ParamsCatalogue, IsRefused) { expect_refused(GetParam(), dir.path); }

INSTANTIATE_TEST_SUITE_P(BadParams, ParamsCatalogue, ::testing::ValuesIn(cases()), case_name);

}  // namespace
