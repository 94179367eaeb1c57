// Shared by the command-line tests (test_cli.cpp, test_cli_waves.cpp): running
// an executable, scratch directories and parameter sets that work.
#pragma once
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

#include "bpm/core/io.hpp"

namespace fs = std::filesystem;
using bpm::json;

namespace cli_test {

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

inline std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

inline std::string quote(const std::string& s) {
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
inline Run run(const std::string& exe, const std::string& args, const fs::path& cwd,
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

inline std::vector<std::string> executables() {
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

inline json packing_params() {
  return {{"kind", "hexagonal"},      {"width_m", 0.02},         {"height_m", 0.05},
          {"radius_m", 0.000665},     {"kn_N_per_m", 6.2e10},    {"ks_N_per_m", 6.2e10},
          {"rho_ball_kg_m3", 2977},   {"friction", 0.5},         {"bond_normal_strength_N", 1e30},
          {"bond_shear_strength_N", 1e30}, {"strip_depth_m", 0.001}};
}

inline json inject_params() {
  return {{"frequency_Hz", 1e4},     {"amplitude_m_s", 0.0088}, {"shift_periods", 1.5},
          {"dt_s", 5e-8},            {"duration_s", 2e-6},      {"sections_m", {0.004, 0.04}},
          {"probes_per_section", 5}, {"absorb_cp_m_s", 6306.8}, {"absorb_cs_m_s", 4459.6},
          {"record_every", 2}};
}

inline json extract_params() {
  return {{"mode", "speed"}, {"speed_sections", {0, 1}}, {"reference_section", 0}};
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

}  // namespace cli_test
