// The executables in BPM_BIN_DIR: --help works for every one of them, and
// bad input gives a one-line "name: error: ..." on stderr naming the field,
// its value and the allowed range, exit code 2, and no output file.
#include "cli_test_helpers.hpp"

using namespace cli_test;

// ------------------------------------------------------------------ --help

TEST(Cli, EveryExecutableAnswersHelp) {
  const auto exes = executables();
  const std::set<std::string> found(exes.begin(), exes.end());
  for (const char* required : {"packing", "dynamic-inject", "extract-waves"})
    EXPECT_TRUE(found.count(required)) << "missing executable " << (kBin / required);
  TempDir dir;
  for (const auto& exe : exes) {
    SCOPED_TRACE(exe);
    const auto r = run(exe, "--help", dir.path);
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_FALSE(r.out.empty());
    EXPECT_TRUE(r.err.empty()) << r.err;
    // the project's executables are CLI11 apps named after their file;
    // bench_* are google-benchmark binaries with their own help text
    if (exe.rfind("bench", 0) != 0) {
      EXPECT_NE(r.out.find("Usage: " + exe), std::string::npos);
    }
  }
  EXPECT_TRUE(listing(dir.path).empty()) << "--help wrote a file";
}

// A bad command line (bpm::CommandLine): one line naming the problem and
// pointing to --help, exit 2, no file, for every executable of the project.
TEST_F(CliBadInput, EveryExecutableRefusesABadCommandLine) {
  int checked = 0;
  for (const auto& exe : executables()) {
    if (exe.rfind("bench", 0) == 0) continue;  // google-benchmark's own parser
    expect_bad_input(exe, "", {"--params is required", "(see --help)"});
    expect_bad_input(exe, "--params", {"--params", "missing", "(see --help)"});
    ++checked;
  }
  EXPECT_GE(checked, 5) << "the five executables of the study";
}

TEST_F(CliBadInput, PackingMissingParameter) {
  auto j = packing_params();
  j.erase("kn_N_per_m");
  packing_with(j, {"missing parameter", "'kn_N_per_m'"});
}

TEST_F(CliBadInput, PackingNegativeStiffness) {
  auto j = packing_params();
  j["kn_N_per_m"] = -6.2e10;
  packing_with(j, {"'kn_N_per_m'", "-6.2e+10", "out of range (0, 1e+15]"});
}

TEST_F(CliBadInput, PackingNegativeBondStrength) {
  auto j = packing_params();
  j["bond_shear_strength_N"] = -1.0;
  packing_with(j, {"'bond_shear_strength_N'", "= -1", "[0, inf)"});
}

TEST_F(CliBadInput, PackingRadiusLargerThanTheSpecimen) {
  auto j = packing_params();
  j["radius_m"] = 0.03;  // 2r = 0.06 m > width 0.02 m
  packing_with(j, {"'width_m'", "0.02", "[0.06, 100]"});
  j["radius_m"] = 2.0;
  packing_with(j, {"'radius_m'", "= 2", "(0, 1]"});
}

TEST_F(CliBadInput, PackingUnknownKey) {
  auto j = packing_params();
  j["kn_N_m"] = 1.0;  // misspelt
  packing_with(j, {"unknown parameter", "'kn_N_m'"});
}

TEST_F(CliBadInput, PackingBadKindAndType) {
  auto j = packing_params();
  j["kind"] = "square";
  packing_with(j, {"'kind'", "square", "bpm, rectangular, hexagonal"});
  j = packing_params();
  j["friction"] = "0.5";
  packing_with(j, {"'friction'", "\"0.5\"", "not a number"});
}

TEST_F(CliBadInput, PackingBadLinearInterface) {
  auto j = packing_params();
  j["kind"] = "rectangular";
  j["linear_interface"] = {{"K_Pa_per_m", -1e12}, {"height_m", 0.025}};
  packing_with(j, {"'K_Pa_per_m'", "-1e+12", "(0, 1e+18]"});
  j["linear_interface"] = {{"K_Pa_per_m", 1e12}, {"height_m", 5.0}};  // above the specimen
  packing_with(j, {"'height_m'", "= 5"});
  j["linear_interface"] = {{"K_Pa_per_m", 1e12}, {"height_m", 0.025}};
  j["kind"] = "hexagonal";
  packing_with(j, {"linear interface needs a rectangular lattice", "hexagonal"});
}

TEST_F(CliBadInput, PackingUnreadableParameterFile) {
  input("p.json", std::string("{\"kind\": \"hexagonal\",\n \"width_m\": 0.02,\n oops }\n"));
  expect_bad_input("packing", "--params p.json --out out.state --report report.json",
                   {"p.json", "not valid JSON"});
  expect_bad_input("packing", "--params nope.json --out out.state --report report.json",
                   {"cannot open", "nope.json"});
}

// dynamic-inject

// A report that cannot be written takes back the state written before it:
// a run leaves all its outputs or none (bpm::all_or_none).
TEST_F(CliBadInput, PackingWhoseReportFailsLeavesNoState) {
  input("p.json", packing_params());
  expect_bad_input("packing", "--params p.json --out out.state --report nodir/report.json",
                   {"cannot write 'nodir/report.json'", "No such file or directory"});
}
