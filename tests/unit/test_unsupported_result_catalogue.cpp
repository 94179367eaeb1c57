// Bad-input catalogue, analyses that cannot support their result: good
// files whose records hold no arrival, peak at an end of the record or are
// too short (extract-waves), and joint spectra in which no joint is seen
// (fit-ddt). Exit 3, one line "<exe>: stopped: " naming the file and why.
// Beside them, joint-mode parameters the traces cannot meet: bad input, exit 2.
// Two runs on good records show that the same tools accept what they should.
#include "bpm/analysis/joint_waves.hpp"
#include "catalogue_helpers.hpp"

using namespace catalogue;

namespace {

Case speed(const std::string& name, const std::function<double(double)>& shape,
           std::vector<std::string> needles, std::size_t samples = 400) {
  return {name, "extract-waves",
          {{"x.json", text(cli_test::extract_params())},
           {"in.trace", [shape, samples] { return trace_bytes(section_traces(shape, samples)); }}},
          "--params x.json --traces in.trace --out o.json", 3, std::move(needles)};
}

double pulse(double t) { return ricker(t - 2e-5); }

// A joint run's sections around a joint, c_p = 5000 m/s: the transmitted
// wave is T times the pulse, the reflected one R times it. The records have
// no echo; extract-waves times the next arrivals from the geometry, with the
// held bottom at 0 m.
struct JointGeometry {
  double input, reflected, transmitted, joint;  // m above the bottom
};
// Each window (60 us) ends before its next arrival: the input's 64 us after
// the pulse (2 x 0.16 m), the reflected one's 64 us (2 x 0.16 m), the
// transmitted one's 68 us (2 x 0.17 m).
constexpr JointGeometry kClean{0.01, 0.16, 0.18, 0.17};
// The reflected section 0.02 m above the bottom: the echo off the bottom
// comes 8 us after the reflected wave, inside its window.
constexpr JointGeometry kShort{0.01, 0.02, 0.04, 0.03};

bpm::Traces joint_traces(double T, double R, const JointGeometry& g = kClean) {
  bpm::Traces t;
  t.dt = 1e-7;
  const double c = 5000.0, heights[] = {g.input, g.reflected, g.transmitted};
  for (std::size_t s = 0; s < 3; ++s) {
    const double h = heights[s];
    t.meta["sections"].push_back({{"height_m", h}, {"ball_ids", {s}}});
    t.names.push_back("s" + std::to_string(s) + "p0_vy");
    t.data.emplace_back(2000);
    for (std::size_t n = 0; n < 2000; ++n) {
      const double time = t.dt * static_cast<double>(n);
      double v = (s == 2 ? T : 1.0) * pulse(time - h / c);
      if (s == 1) v += R * pulse(time - (2 * g.joint - h) / c);
      t.data.back()[n] = v;
    }
  }
  return t;
}

json joint_extract(const JointGeometry& g = kClean) {
  return {{"mode", "joint"},       {"input_section", 0},    {"reflected_section", 1},
          {"transmitted_section", 2}, {"joint_height_m", g.joint}, {"c_p_m_s", 5000.0},
          {"window_pre_s", 2e-5},  {"window_length_s", 6e-5}, {"taper", 0.05},
          {"pad_factor", 4},       {"f_max_Hz", 2e5}};
}

// What extract-waves' joint mode writes for a run and its intact reference.
std::string joint_waves(double T, double R) {
  const auto w = bpm::extract_joint_waves(joint_traces(T, R), joint_traces(1.0, 0.0),
                                          bpm::JointWaveParams::from_json(joint_extract()));
  return bpm::to_json(w).dump();
}

// extract-waves mode joint given parameters its traces cannot meet: bad input
// (exit 2), named by the traces and the key.
Case joint_extract_with(const std::string& name, const std::string& key, const json& value,
                        std::vector<std::string> needles) {
  auto params = joint_extract();
  params[key] = value;
  return {name, "extract-waves",
          {{"x.json", text(params)},
           {"run.trace", [] { return trace_bytes(joint_traces(0.7, 0.5)); }},
           {"ref.trace", [] { return trace_bytes(joint_traces(1.0, 0.0)); }}},
          "--params x.json --traces run.trace --reference ref.trace --out o.json", 2,
          std::move(needles)};
}

// extract-waves on a joint run whose reflected window holds the bottom's echo.
Case window_reaches_next_arrival() {
  return {"ExtractWindowReachesTheNextArrival", "extract-waves",
          {{"x.json", text(joint_extract(kShort))},
           {"run.trace", [] { return trace_bytes(joint_traces(0.7, 0.5, kShort)); }},
           {"ref.trace", [] { return trace_bytes(joint_traces(1.0, 0.0, kShort)); }}},
          "--params x.json --traces run.trace --reference ref.trace --out o.json", 3,
          {"'run.trace': the input window reaches the next arrival by 52",
           "set allow_window_overlap"}};
}

Case fit(const std::string& name, double T, double R, std::vector<std::string> needles) {
  const json p = {{"rho_kg_m3", 2977.0}, {"c_p_m_s", 5000.0}, {"band_fraction", 0.1}};
  return {name, "fit-ddt", {{"f.json", text(p)}, {"w.json", [T, R] { return joint_waves(T, R); }}},
          "--params f.json --waves w.json --out o.json", 3, std::move(needles)};
}

// A uniaxial test whose increments cannot reach the ratio in the steps allowed.
Case unconverged_uniaxial() {
  const json p = {{"mode", "uniaxial"}, {"stresses_Pa", {1e6, 2e6}}, {"equilibrium_ratio", 1e-9},
                  {"damping", 0.7}, {"max_steps_per_increment", 100}};
  return {"UniaxialDidNotConverge", "compress",
          {{"c.json", text(p)}, {"in.state", Catalogue::state}},
          "--params c.json --state in.state --out-dir out", 3,
          {"uniaxial test at 1 MPa did not reach the force ratio 1e-09 in 100 steps",
           "set allow_unconverged"}};
}

// A joint compression whose first probe cannot reach its ratio in the steps
// allowed. By then the run has written the jointed state and the intact
// state at 5 MPa; they were staged, so the failed run leaves neither.
Case unconverged_joint_probe() {
  const json compression = {
      {"stress_min_Pa", 1e6}, {"stress_max_Pa", 5e6}, {"n_increments", 2},
      {"required_Pa", {5e6}}, {"equilibrium_ratio", 1e-4}, {"max_steps_per_increment", 20000},
      {"damping", 0.7}, {"gauge_half_length_m", 5e-3}, {"gauge_band_half_width_m", 1e-3},
      {"probe_stress_Pa", 2e5}, {"probe_equilibrium_ratio", 1e-10}};
  const json joint = {{"height_fraction", 0.5}, {"band_half_width_m", 0.0}, {"wall_gap_m", 1.33e-3},
                      {"deletion", "nearer"}, {"d_ki", 0.01}, {"d_kf", 1.0}, {"d_radius", 0.1},
                      {"friction", 0.5}};
  const json p = {{"mode", "joint"}, {"joint", joint}, {"compression", compression}};
  return {"JointProbeDidNotConverge", "compress",
          {{"c.json", text(p)}, {"in.state", Catalogue::state}},
          "--params c.json --state in.state --out-dir out", 3,
          {"incremental probe at 5.2 MPa did not reach the force ratio 1e-10 in 20000 steps (ratio "}};
}

std::vector<Case> cases() {
  return {
      unconverged_uniaxial(),
      unconverged_joint_probe(),
      speed("ExtractNoArrival", [](double) { return 0.0; },
            {"'in.trace' section 0: no arrival: the peak vy is 0 m/s, allowed > 0"}),
      speed("ExtractOnlyDownwardMotion", [](double t) { return -std::abs(pulse(t)) - 1e-9; },
            {"'in.trace' section 0: no arrival"}),
      speed("ExtractPeakAtTheRecordsEnd", [](double t) { return t; },
            {"section 0: the peak of vy is at the record's last sample", "allowed inside (0, 399)"}),
      speed("ExtractPeakAtTheRecordsStart", [](double t) { return std::exp(-t / 1e-6); },
            {"section 0: the peak of vy is at the record's first sample (t = 0 s)"}),
      speed("ExtractLastSectionAfterTheRecord", [](double t) { return ricker(t - 3.6e-5); },
            {"'in.trace' section 1: the peak of vy is at the record's last sample"}),
      speed("ExtractTooFewSamples", pulse, {"the record has 2 samples, an arrival needs at least 3"},
            2),
      fit("FitReferenceIsTheRun", 1.0, 0.0,
          {"DDT fit of K_T: none of the", "band ratios lies in (0, 1) (first = 1)",
           "is the reference the joint run itself?"}),
      fit("FitTransmissionAboveOne", 1.5, 0.5, {"DDT fit of K_T: none of the", "(first = 1.5)"}),
      fit("FitNoReflection", 0.7, 0.0, {"DDT fit of K_R: none of the", "(first = 0)"}),
      window_reaches_next_arrival(),
      joint_extract_with("ExtractJointSectionOutOfRange", "input_section", 5,
                         {"'run.trace': parameter 'input_section' = 5 is out of range [0, 2]: "
                          "the traces hold 3 sections"}),
      joint_extract_with("ExtractJointAboveTheTransmittedSection", "joint_height_m", 0.5,
                         {"'run.trace': sections must be ordered", "'joint_height_m' = 0.5 m"}),
      joint_extract_with("ExtractJointWindowTooShort", "window_length_s", 5e-7,
                         {"x.json: parameter 'window_length_s' = 5e-07 s spans 5 samples",
                          "at least 8 samples"}),
  };
}

class UnsupportedCatalogue : public Catalogue {};

TEST_P(UnsupportedCatalogue, Stops) { expect_refused(GetParam(), dir.path); }

INSTANTIATE_TEST_SUITE_P(UnsupportedResults, UnsupportedCatalogue, ::testing::ValuesIn(cases()),
                         case_name);

// The positive controls: the pulse records above, unedited, are analysed.
TEST(UnsupportedCatalogueControls, GoodRecordsAreAnalysed) {
  TempDir dir;
  cli_test::write_text(dir.path / "x.json", cli_test::extract_params().dump());
  cli_test::write_text(dir.path / "in.trace", trace_bytes(section_traces(pulse)));
  const auto x = cli_test::run("extract-waves", "--params x.json --traces in.trace --out o.json",
                               dir.path);
  ASSERT_EQ(x.rc, 0) << x.err;
  // sections 0.02 m apart, the pulse 4 us later at the second: 5000 m/s
  const auto result = json::parse(cli_test::read_text(dir.path / "o.json"));
  EXPECT_NEAR(result["speed_peak_m_s"].get<double>(), 5000.0, 1.0);

  cli_test::write_text(dir.path / "f.json",
                       json{{"rho_kg_m3", 2977.0}, {"c_p_m_s", 5000.0}, {"band_fraction", 0.1}}.dump());
  cli_test::write_text(dir.path / "w.json", joint_waves(0.7, 0.5));
  const auto f = cli_test::run("fit-ddt", "--params f.json --waves w.json --out d.json", dir.path);
  ASSERT_EQ(f.rc, 0) << f.err;
  const auto fit = json::parse(cli_test::read_text(dir.path / "d.json"));
  EXPECT_GT(fit["K_T_Pa_per_m"].get<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(fit["K_R_Pa_per_m"].get<double>()));

  // The short specimen's records, kept on request: each overlap is a warning.
  auto keep = joint_extract(kShort);
  keep["allow_window_overlap"] = true;
  cli_test::write_text(dir.path / "k.json", keep.dump());
  cli_test::write_text(dir.path / "run.trace", trace_bytes(joint_traces(0.7, 0.5, kShort)));
  cli_test::write_text(dir.path / "ref.trace", trace_bytes(joint_traces(1.0, 0.0, kShort)));
  const auto k = cli_test::run(
      "extract-waves", "--params k.json --traces run.trace --reference ref.trace --out k_out.json",
      dir.path);
  ASSERT_EQ(k.rc, 0) << k.err;
  const auto warnings = json::parse(cli_test::read_text(dir.path / "k_out.json"))["diagnostics"]["warnings"];
  // every window: 8, 8 and 12 us to the next arrival, each 60 us long
  ASSERT_EQ(warnings.size(), 3u) << warnings.dump();
  const char* names[] = {"input", "reflected", "transmitted"};
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NE(warnings[i].get<std::string>().find(std::string("the ") + names[i] +
                                                  " window reaches the next arrival"),
              std::string::npos);
}

}  // namespace
