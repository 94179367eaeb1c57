// Bad input to dynamic-inject and extract-waves: one line naming the field,
// its value and the allowed range, exit code 2, and no output file.
#include <cmath>

#include "bpm/core/state.hpp"
#include "cli_test_helpers.hpp"

using namespace cli_test;

TEST_F(CliBadInput, InjectMissingParameter) {
  auto j = inject_params();
  j.erase("dt_s");
  inject_with(j, {"missing parameter", "'dt_s'"});
}

TEST_F(CliBadInput, InjectOutOfRangeParameters) {
  auto j = inject_params();
  j["dt_s"] = -5e-8;
  inject_with(j, {"'dt_s'", "-5e-08", "(0, 1]"});
  j = inject_params();
  j["probes_per_section"] = 0;
  inject_with(j, {"'probes_per_section'", "= 0", "[1, 1000]"});
  j["probes_per_section"] = 2.5;
  inject_with(j, {"'probes_per_section'", "2.5", "integer in [1, 1000]"});
  j = inject_params();
  j["sections_m"] = {0.004, -0.01};
  inject_with(j, {"'sections_m[1]'", "-0.01", "[0, 100]"});
  j = inject_params();
  j["shift_periods"] = 0.1;
  inject_with(j, {"'shift_periods'", "0.1", "[0.5, 100]"});
}

TEST_F(CliBadInput, InjectSectionAboveTheSpecimen) {
  auto j = inject_params();
  j["sections_m"] = {0.004, 0.07};  // the specimen is 0.05 m high
  inject_with(j, {"'sections_m[1]' = 0.07 m lies above the specimen: allowed [0, "});
}

TEST_F(CliBadInput, InjectUnknownKey) {
  auto j = inject_params();
  j["dt"] = 5e-8;
  inject_with(j, {"unknown parameter", "'dt'"});
}

TEST_F(CliBadInput, InjectTruncatedState) {
  const auto s = good_state();
  for (std::size_t cut : {std::size_t{0}, std::size_t{30}, std::size_t{48}, s.size() / 2,
                          s.size() - 1}) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    inject_with(inject_params(), {"in.state", "truncated"}, s.substr(0, cut));
  }
}

TEST_F(CliBadInput, InjectCorruptedState) {
  auto s = good_state();
  s[s.size() / 2] = static_cast<char>(s[s.size() / 2] ^ 0x04);
  inject_with(inject_params(), {"in.state", "corrupt", "checksum"}, s);
  // a particle count in the header (not covered by the checksum) that
  // overflows count * 8 bytes: bad input (exit 2), not an internal error
  s = good_state();
  const std::uint64_t count = std::uint64_t{1} << 61;
  std::memcpy(s.data() + 16, &count, sizeof count);
  inject_with(inject_params(), {"in.state", "truncated"}, s);
}

TEST_F(CliBadInput, InjectGivenATraceFile) {
  inject_with(inject_params(), {"in.state", "not a BPMSTATE file"}, good_trace());
}

// dt above the critical step of the paper's hexagonal lattice: the message
// names the timestep and the critical value, and the critical value it
// prints is honest: a run just below it is accepted.
TEST_F(CliBadInput, InjectTimestepAboveCritical) {
  auto j = inject_params();
  j["dt_s"] = 1e-6;
  input("w.json", j);
  input("in.state", good_state());
  const auto r = run("dynamic-inject",
                     "--params w.json --state in.state --traces out.trace --summary summary.json",
                     dir.path);
  inject_with(j, {"timestep", "dt = 1e-06 s", "critical timestep", "allowed range (0, "});
  std::smatch m;
  const std::regex re("critical timestep ([0-9.eE+-]+) s");
  ASSERT_TRUE(std::regex_search(r.err, m, re)) << r.err;
  const double dt_crit = std::stod(m[1]);
  // By hand: the stiffest ball per unit mass is one of the top row, at half
  // mass (the absorbing strip) with 4 springs (2 below, 2 beside), so
  // dt_crit = sqrt((m / 2) / (4 (kn + ks))), m = rho pi r^2 per metre; the
  // second row lies below the 1 mm strip (sqrt(3) r = 1.15 mm). The message
  // prints 6 significant digits.
  const double r_ball = 0.000665, mass = 2977.0 * bpm::kPi * r_ball * r_ball;
  const double by_hand = std::sqrt(0.5 * mass / (4.0 * (6.2e10 + 6.2e10)));
  EXPECT_NEAR(dt_crit / by_hand, 1.0, 1e-5) << "printed " << dt_crit << " s";
  j["dt_s"] = 0.99 * dt_crit;
  input("w.json", j);
  const auto ok = run("dynamic-inject",
                      "--params w.json --state in.state --traces out.trace --summary summary.json",
                      dir.path);
  EXPECT_EQ(ok.rc, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir.path / "out.trace"));
}

// extract-waves

TEST_F(CliBadInput, ExtractOutOfRangeSection) {
  auto j = extract_params();
  j["reference_section"] = 5;
  extract_with(j, {"'reference_section'", "5", "[0, 1]"});
  j = extract_params();
  j["speed_sections"] = {0, 3};
  extract_with(j, {"'speed_sections[1]' = 3", "[0, 1]"});
  j["speed_sections"] = {1, 1};
  extract_with(j, {"'speed_sections' = [1,1]", "two different sections"});
}

TEST_F(CliBadInput, ExtractMissingAndUnknownKeys) {
  auto j = extract_params();
  j.erase("reference_section");
  extract_with(j, {"missing parameter", "'reference_section'"});
  j = extract_params();
  j["reference"] = 0;
  extract_with(j, {"unknown parameter", "'reference'"});
  j = extract_params();
  j.erase("mode");
  extract_with(j, {"missing parameter", "'mode'"});
  j["mode"] = "fast";
  extract_with(j, {"'mode'", "fast", "speed, joint, reflection"});
}

TEST_F(CliBadInput, ExtractReflectionNeedsAComparableReference) {
  extract_with({{"mode", "reflection"}, {"section", 0}}, {"mode \"reflection\" needs --reference"});
  input("x.json", json{{"mode", "reflection"}, {"section", 9}});
  input("in.trace", good_trace());
  expect_bad_input("extract-waves",
                   "--params x.json --traces in.trace --reference in.trace --out result.json",
                   {"'section'", "= 9"});
}

TEST_F(CliBadInput, ExtractGivenAStateFileOrATruncatedTrace) {
  extract_with(extract_params(), {"in.trace", "not a BPMTRACE file"}, good_state());
  const auto t = good_trace();
  extract_with(extract_params(), {"in.trace", "truncated"}, t.substr(0, t.size() - 5));
}

// A missing command-line option is bad input too: non-zero exit, no output.
TEST_F(CliBadInput, MissingCommandLineOption) {
  input("p.json", packing_params());
  const auto before = listing(dir.path);
  const auto r = run("packing", "--params p.json --out out.state", dir.path);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--report"), std::string::npos) << r.err;
  EXPECT_EQ(listing(dir.path), before);
}

// A summary that cannot be written takes back the traces written before it.
// The run itself went through, so its progress lines precede the error.
TEST_F(CliBadInput, InjectWhoseSummaryFailsLeavesNoTraces) {
  input("w.json", inject_params());
  input("in.state", good_state());
  const auto before = listing(dir.path);
  const auto r = run("dynamic-inject",
                     "--params w.json --state in.state --traces out.trace --summary nodir/s.json",
                     dir.path);
  EXPECT_EQ(r.rc, 2);
  const auto last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
  EXPECT_EQ(last.rfind("dynamic-inject: error: cannot write 'nodir/s.json'", 0), 0u) << r.err;
  EXPECT_NE(last.find("No such file or directory"), std::string::npos) << r.err;
  EXPECT_EQ(listing(dir.path), before) << "the traces were left behind";
}
