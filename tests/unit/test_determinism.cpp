// Determinism of the artefacts: the same parameters give byte-identical state
// and trace files, and the traces do not depend on the number of threads.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bpm/core/io.hpp"

namespace fs = std::filesystem;
using bpm::json;

namespace {

const fs::path kBin = BPM_BIN_DIR;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "bpm_det_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs a command in `cwd`; returns the exit code, puts stderr in `err`.
int sh(const fs::path& cwd, const std::string& cmd, std::string& err) {
  const std::string full = "cd '" + cwd.string() + "' && " + cmd + " 2>stderr.txt";
  const int status = std::system(full.c_str());
  err = read_bytes(cwd / "stderr.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// Small enough to run in a second, large enough (more than 4 x 4096 balls)
// that the stepper cuts it into several chunks, which threads share.
json packing_params() {
  return {{"kind", "hexagonal"},      {"width_m", 0.09},         {"height_m", 0.3},
          {"radius_m", 0.000665},     {"kn_N_per_m", 6.2e10},    {"ks_N_per_m", 2.48e10},
          {"rho_ball_kg_m3", 2977},   {"friction", 0.5},         {"bond_normal_strength_N", 1e30},
          {"bond_shear_strength_N", 1e30}, {"strip_depth_m", 0.001}};
}

// A 100 kHz pulse: it has entered the specimen and passed the first
// section by the end, so the traces carry a real signal.
json inject_params() {
  return {{"frequency_Hz", 1e5},       {"amplitude_m_s", 0.0088}, {"shift_periods", 1.5},
          {"dt_s", 5e-8},              {"duration_s", 3e-5},      {"sections_m", {0.004, 0.04, 0.1}},
          {"probes_per_section", 5},   {"absorb_cp_m_s", 6306.8}, {"absorb_cs_m_s", 4459.6},
          {"record_every", 2}};
}

// packing + dynamic-inject in `dir` with OMP_NUM_THREADS=threads. Passive
// waiting changes no result; it keeps a 2-thread run fast on a machine
// whose cores are busy (spinning threads made it some 20x slower there).
void pipeline(const TempDir& dir, int threads) {
  std::ofstream(dir / "pack.json") << packing_params().dump();
  std::ofstream(dir / "inject.json") << inject_params().dump();
  const std::string env =
      "OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=" + std::to_string(threads) + " ";
  std::string err;
  ASSERT_EQ(sh(dir.path, env + "'" + (kBin / "packing").string() +
                             "' --params pack.json --out s.state --report r.json",
                err),
            0)
      << err;
  ASSERT_EQ(sh(dir.path, env + "'" + (kBin / "dynamic-inject").string() +
                             "' --params inject.json --state s.state --traces t.trace "
                             "--summary summary.json",
                err),
            0)
      << err;
}

// Three runs of the same parameters, made once: two with 2 threads, one
// with 1 thread.
class Determinism : public ::testing::Test {
 protected:
  static inline TempDir *a_ = nullptr, *b_ = nullptr, *one_ = nullptr;
  static void SetUpTestSuite() {
    a_ = new TempDir;
    b_ = new TempDir;
    one_ = new TempDir;
    pipeline(*a_, 2);
    pipeline(*b_, 2);
    pipeline(*one_, 1);
  }
  static void TearDownTestSuite() {
    delete a_;
    delete b_;
    delete one_;
  }
  void SetUp() override {
    for (const auto* d : {a_, b_, one_})
      ASSERT_TRUE(fs::exists(d->path / "t.trace")) << "a run failed in the set-up";
  }
};

}  // namespace

TEST_F(Determinism, SameParametersGiveIdenticalFiles) {
  const auto state = read_bytes(*a_ / "s.state");
  ASSERT_GT(state.size(), 1000000u);
  EXPECT_TRUE(state == read_bytes(*b_ / "s.state")) << "state files differ";
  EXPECT_TRUE(read_bytes(*a_ / "r.json") == read_bytes(*b_ / "r.json"))
      << "packing reports differ";
  EXPECT_TRUE(read_bytes(*a_ / "t.trace") == read_bytes(*b_ / "t.trace")) << "trace files differ";

  // the comparison is not vacuous: enough balls for several chunks, and
  // the pulse has reached section 1
  const auto m = bpm::load_state(*a_ / "s.state");
  EXPECT_GT(m.particles.size(), 4u * 4096u);
  const auto t = bpm::load_traces(*a_ / "t.trace");
  double peak = 0.0;
  for (const auto& v : t.channel("s1p2_vy")) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 0.1 * 0.0088) << "no signal at section 1";
}

TEST_F(Determinism, TracesDoNotDependOnThreads) {
  EXPECT_TRUE(read_bytes(*a_ / "s.state") == read_bytes(*one_ / "s.state"))
      << "state files differ";
  const auto t2 = bpm::load_traces(*a_ / "t.trace");
  const auto t1 = bpm::load_traces(*one_ / "t.trace");
  ASSERT_EQ(t1.names, t2.names);
  for (std::size_t c = 0; c < t1.data.size(); ++c)
    EXPECT_TRUE(t1.data[c] == t2.data[c]) << "channel " << t1.names[c] << " depends on threads";
  EXPECT_TRUE(read_bytes(*a_ / "t.trace") == read_bytes(*one_ / "t.trace"))
      << "trace files differ";
}
