// The executables in BPM_BIN_DIR: --help works for every one of them, and
// bad input gives a one-line "name: error: ..." on stderr naming the field,
// its value and the allowed range, exit code 2, and no output file.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "bpm/io.hpp"

namespace fs = std::filesystem;
using bpm::json;

namespace {

const fs::path kBin = BPM_BIN_DIR;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& stem = "bpm_cli") {
    std::string tmpl = (fs::temp_directory_path() / (stem + "_XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Run {
  int rc = -1;
  std::string out, err;
};

// Runs bin/<exe> with `args` inside `cwd`; stdout and stderr are captured in
// a separate directory, so `cwd` holds only what the executable writes.
Run run(const std::string& exe, const std::string& args, const fs::path& cwd,
        const std::string& env = "") {
  TempDir cap("bpm_cli_capture");
  const std::string cmd = "cd " + quote(cwd.string()) + " && " + env + " " +
                          quote((kBin / exe).string()) + " " + args + " >" + quote(cap / "out") +
                          " 2>" + quote(cap / "err");
  const int status = std::system(cmd.c_str());
  Run r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(cap / "out");
  r.err = read_text(cap / "err");
  return r;
}

std::vector<std::string> executables() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kBin)) {
    if (!e.is_regular_file()) continue;
    if (::access(e.path().c_str(), X_OK) != 0) continue;
    out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// --- parameter sets that work (see the task brief and the from_json readers)

json packing_params() {
  return {{"kind", "hexagonal"},      {"width_m", 0.02},         {"height_m", 0.05},
          {"radius_m", 0.000665},     {"kn_N_per_m", 6.2e10},    {"ks_N_per_m", 6.2e10},
          {"rho_ball_kg_m3", 2977},   {"friction", 0.5},         {"bond_normal_strength_N", 1e30},
          {"bond_shear_strength_N", 1e30}, {"strip_depth_m", 0.001}};
}

json inject_params() {
  return {{"frequency_Hz", 1e4},     {"amplitude_m_s", 0.0088}, {"shift_periods", 1.5},
          {"dt_s", 5e-8},            {"duration_s", 2e-6},      {"sections_m", {0.004, 0.04}},
          {"probes_per_section", 5}, {"absorb_cp_m_s", 6306.8}, {"absorb_cs_m_s", 4459.6},
          {"record_every", 2}};
}

json extract_params() {
  return {{"mode", "speed"}, {"speed_sections", {0, 1}}, {"reference_section", 0}};
}

}  // namespace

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

// ------------------------------------------------------------- bad input

class CliBadInput : public ::testing::Test {
 protected:
  // A good state and a good trace, made once for all tests.
  static inline TempDir* shared_ = nullptr;
  static void SetUpTestSuite() {
    shared_ = new TempDir("bpm_cli_shared");
    write_text(shared_->path / "pack.json", packing_params().dump());
    write_text(shared_->path / "inject.json", inject_params().dump());
    const auto p = run("packing", "--params pack.json --out good.state --report report.json",
                       shared_->path);
    ASSERT_EQ(p.rc, 0) << p.err;
    const auto d = run("dynamic-inject",
                       "--params inject.json --state good.state --traces good.trace "
                       "--summary summary.json",
                       shared_->path);
    ASSERT_EQ(d.rc, 0) << d.err;
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  static std::string good_state() { return read_text(shared_->path / "good.state"); }
  static std::string good_trace() { return read_text(shared_->path / "good.trace"); }

  TempDir dir;

  void input(const std::string& name, const std::string& bytes) { write_text(dir.path / name, bytes); }
  void input(const std::string& name, const json& j) { input(name, j.dump()); }

  // Runs `exe` on the inputs in `dir` and checks the bad-input contract.
  void expect_bad_input(const std::string& exe, const std::string& args,
                        std::initializer_list<std::string> needles) {
    const auto before = listing(dir.path);
    const auto r = run(exe, args, dir.path);
    SCOPED_TRACE(exe + " " + args + "\nstderr: " + r.err);
    EXPECT_EQ(r.rc, 2);
    const std::string prefix = exe + ": error: ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr must start with '" << prefix << "'";
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line only";
    for (const auto& n : needles)
      EXPECT_NE(r.err.find(n), std::string::npos) << "message lacks '" << n << "'";
    EXPECT_EQ(listing(dir.path), before) << "an output or temporary file was left behind";
  }
  void packing_with(const json& params, std::initializer_list<std::string> needles) {
    input("p.json", params);
    expect_bad_input("packing", "--params p.json --out out.state --report report.json", needles);
  }
  void inject_with(const json& params, std::initializer_list<std::string> needles,
                   const std::string& state_bytes = good_state()) {
    input("w.json", params);
    input("in.state", state_bytes);
    expect_bad_input("dynamic-inject",
                     "--params w.json --state in.state --traces out.trace --summary summary.json",
                     needles);
  }
  void extract_with(const json& params, std::initializer_list<std::string> needles,
                    const std::string& trace_bytes = good_trace()) {
    input("x.json", params);
    input("in.trace", trace_bytes);
    expect_bad_input("extract-waves", "--params x.json --traces in.trace --out result.json",
                     needles);
  }
};

// packing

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
  packing_with(j, {"'kind'", "square", "rectangular, hexagonal"});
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
  inject_with(j, {"section", "0.07", "above the specimen", "height"});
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
  // the paper's lattices have dt_crit ~ 1e-7 s (kn 62 GN/m, r 0.665 mm): the
  // printed number is the right order, 1e-6 s is refused
  EXPECT_GT(dt_crit, 1e-8);
  EXPECT_LT(dt_crit, 1e-6);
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
  extract_with(j, {"3", "[0, 1]"});
  j["speed_sections"] = {1, 1};
  extract_with(j, {"'speed_sections'", "two different sections"});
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
