// The library's long runs do not depend on the number of OpenMP threads:
// the BPM genesis, a joint compression (compress_normal + probe_increment)
// and a joint wave run (transition + injection) give bit-identical states
// and traces with 1 and 2 threads. Why they should: the stepper cuts the
// balls into chunks whose count depends on N only (N / kChunkParticles,
// band_layout.cpp) and adds every contact force in a fixed order
// (stepper.cpp, "Determinism"). A specimen below 2 x 4096 balls has one
// chunk and runs on one thread whatever the setting, so the comparison
// would be vacuous; the test asserts at least two chunks.
#include <gtest/gtest.h>

#include <omp.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "band_layout.hpp"
#include "bpm/build/genesis.hpp"
#include "bpm/core/io.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"
#include "physics_helpers.hpp"

namespace {

// Restores the thread count the test found.
class Threads {
 public:
  explicit Threads(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~Threads() { omp_set_num_threads(saved_); }
  Threads(const Threads&) = delete;
  Threads& operator=(const Threads&) = delete;

 private:
  int saved_;
};

// The state file's bytes: every particle and contact array, groups, meta.
std::string state_bytes(const bpm::Model& m, const std::string& name) {
  const std::string path = ::testing::TempDir() + "thread_det_" + name + ".bin";
  bpm::save_state(path, m);
  std::ifstream in(path, std::ios::binary);
  std::string s{std::istreambuf_iterator<char>(in), {}};
  std::remove(path.c_str());
  return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// make_band_layout sorts the contacts it is given: it gets a copy
std::size_t chunks_of(const bpm::Model& m) {
  auto contacts = m.contacts();
  const auto L = bpm::detail::make_band_layout(
      contacts, static_cast<std::uint32_t>(m.particles.size()), bpm::detail::lane_laws(m.laws));
  return L.chunk_begin.size() - 1;
}

// 60 x 240 mm at the paper's radii and n0 = 0.087: about 9,300 balls, two
// chunks of about 4,650 (N / 4096 = 2).
bpm::json rock_params() { return bpm::test::small_bpm_params(0.06, 0.24, 3); }

bpm::JointCompressParams compression() {
  bpm::JointCompressParams c;
  c.stresses = {2e6};
  // A loose ratio keeps the test short; the comparison is of bits, which
  // any number of steps tells apart.
  c.relax.ratio = 1e-3;
  c.relax.max_steps = 100000;
  c.relax.damping = 0.7;
  c.gauge_half_length = 5e-3;
  c.gauge_band = 1e-3;
  c.probe_stress = 2e5;
  c.probe_ratio = 1e-3;
  return c;
}

bpm::JointInjectParams inject_params() {
  // A short transition and 10 us of a 200 kHz pulse: the determinism of
  // every stage, not a physical result. quiet_fraction 1 lets the first round pass.
  const bpm::json j = {
      {"mode", "joint"}, {"stress_Pa", 2e6}, {"frequency_Hz", 200e3}, {"amplitude_m_s", 8.8e-3},
      {"shift_periods", 1.5}, {"dt_s", 5e-8}, {"duration_s", 10e-6}, {"input_height_m", 0.002},
      {"reflected_offset_m", 0.008}, {"top_offset_m", 0.002}, {"probes_per_section", 3},
      {"absorb_cp_m_s", 4000.0}, {"absorb_cs_m_s", 2400.0}, {"record_every", 1},
      {"snapshot_half_band_m", 0.003},
      {"transition", {{"mass_scale_start", 100.0}, {"stages", 2}, {"steps_per_stage", 100},
                      {"damping", 0.7}, {"decay_steps", 100}, {"quiet_steps", 100},
                      {"quiet_fraction", 1.0}, {"max_rounds", 1}}}};
  return bpm::JointInjectParams::from_json(j);
}

struct ChainRun {
  std::string genesis, compressed, probe;
  bpm::JointInjectResult wave;
  std::size_t balls = 0, chunks = 0;
};

// The whole chain on `threads` threads. The joint stages start from
// `rock` (the genesis of one thread count), so a difference is the
// stage's own.
ChainRun chain(int threads, const bpm::Model* rock) {
  const Threads t(threads);
  ChainRun r;
  bpm::Model m = rock ? *rock : bpm::build_bpm(bpm::GenesisParams::from_json(rock_params()));
  r.genesis = state_bytes(m, "genesis");
  const bpm::json jp = {{"height_fraction", 0.5}, {"band_half_width_m", 0.6e-3},
                        {"wall_gap_m", 1.33e-3}, {"deletion", "nearer"}, {"d_ki", 0.01},
                        {"d_kf", 1.0}, {"d_radius", 0.1}, {"friction", 0.5}};
  bpm::cut_joint(m, bpm::JointParams::from_json(jp, m));
  const auto cp = compression();
  bpm::add_gauge_bands(m, bpm::joint_line_height(m), cp);
  bpm::compress_normal(m, cp);
  r.balls = m.particles.size();
  r.chunks = chunks_of(m);
  r.compressed = state_bytes(m, "compressed");
  const auto probe = bpm::probe_increment(m, cp.stresses[0], cp);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%a %a %a %a %ld", probe.gauge_plus, probe.gauge_minus,
                probe.gauge_plus_half, probe.gauge_minus_half, probe.steps);
  r.probe = buf;
  const auto p = inject_params();
  r.wave = bpm::run_joint_inject(m, p, bpm::joint_probe_positions(m, p), {}, {}, false);
  return r;
}

}  // namespace

// By default idle threads spin at the barriers; on a machine whose cores
// are busy a 2-thread run was then some 10x slower than one thread (measured
// 155-250 against 2,000 steps/s in the compression). libgomp reads
// OMP_WAIT_POLICY when it loads, so the test reruns itself with passive
// waiting, which changes when a thread sleeps, not what it computes.
TEST(ThreadDeterminism, GenesisJointCompressionAndWaveDoNotDependOnThreads) {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (!policy || std::string(policy) != "PASSIVE") {
    const auto self = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string cmd = "OMP_WAIT_POLICY=PASSIVE '" + self +
                            "' --gtest_filter=ThreadDeterminism.GenesisJointCompressionAndWaveDoNot"
                            "DependOnThreads";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the passive-waiting rerun failed";
    return;
  }
  const ChainRun one = chain(1, nullptr);
  std::printf("jointed specimen: %zu balls, %zu chunks\n", one.balls, one.chunks);
  // the specimen is cut into several chunks, so two threads share the sweep
  ASSERT_GE(one.chunks, 2u) << one.balls << " balls";
  ASSERT_GE(one.balls, 2u * bpm::detail::kChunkParticles);

  // genesis alone on two threads
  const bpm::Model rock = [] {
    const Threads t(2);
    return bpm::build_bpm(bpm::GenesisParams::from_json(rock_params()));
  }();
  EXPECT_TRUE(state_bytes(rock, "genesis2") == one.genesis) << "genesis depends on threads";
  EXPECT_GE(chunks_of(rock), 2u);

  // the joint stages on two threads, from the same genesis
  const ChainRun two = chain(2, &rock);
  EXPECT_EQ(two.balls, one.balls);
  EXPECT_TRUE(two.compressed == one.compressed) << "compressed state depends on threads";
  EXPECT_EQ(two.probe, one.probe) << "incremental probe depends on threads";
  const auto& t1 = one.wave.traces;
  const auto& t2 = two.wave.traces;
  ASSERT_EQ(t1.names, t2.names);
  ASSERT_FALSE(t1.data.empty());
  for (std::size_t c = 0; c < t1.data.size(); ++c)
    EXPECT_TRUE(same_bits(t1.data[c], t2.data[c])) << "channel " << t1.names[c];
  EXPECT_TRUE(same_bits(one.wave.transition.rms_history, two.wave.transition.rms_history));

  // the comparison is not vacuous: the pulse has reached the input section
  double peak = 0.0;
  for (std::size_t c = 0; c < t1.data.size(); ++c)
    if (t1.names[c].rfind("s0", 0) == 0 && t1.names[c].find("_vy") != std::string::npos)
      for (double v : t1.data[c]) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 0.3 * 8.8e-3) << "no pulse at the input section";
}
