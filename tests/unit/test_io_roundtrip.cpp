// Artefact formats: BPMSTATE and BPMTRACE round trips, rejection of bad
// files with bpm::InputError and a clear reason, and atomic writes.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include "bpm/io.hpp"
#include "bpm/lattice.hpp"

namespace fs = std::filesystem;

namespace {

// A fresh directory under the system temp dir, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "bpm_io_XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
  std::vector<std::string> listing() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects `f` to throw bpm::InputError whose message contains every needle.
template <class F>
::testing::AssertionResult throws_input_error(F&& f, std::initializer_list<std::string> needles) {
  try {
    f();
  } catch (const bpm::InputError& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos)
      return ::testing::AssertionFailure() << "message has several lines: " << what;
    for (const auto& n : needles)
      if (what.find(n) == std::string::npos)
        return ::testing::AssertionFailure() << "message '" << what << "' lacks '" << n << "'";
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

// A model in which every stored array has distinct, non-trivial values, both
// laws of the table, several groups, pair rules and nested metadata.
bpm::Model rich_model() {
  bpm::Model m;
  const auto rock = m.groups.add("rock"), joint_a = m.groups.add("joint_a");
  const auto joint_b = m.groups.add("joint_b"), bottom = m.groups.add("bottom");
  auto& p = m.particles;
  const int n = 37;
  for (int i = 0; i < n; ++i) {
    const double r = 5e-4 + 1e-5 * i;
    bpm::GroupMask g = (i % 3 == 0) ? rock : (i % 3 == 1 ? joint_a : joint_b);
    if (i < 5) g |= bottom;
    p.add(0.001 * i + 1e-7 * i * i, 0.002 * (i % 7) - 1e-3, r, 2500.0 + 10.0 * i, g);
    p.theta[i] = 0.01 * i - 0.2;
    p.vx[i] = 1e-3 * std::sin(i);
    p.vy[i] = -2e-3 * std::cos(i);
    p.omega[i] = 0.5 * i - 3.0;
    p.fx[i] = 1.0 * i;  // forces are not stored: loaded as zero
    p.id[i] = static_cast<std::uint32_t>(1000 + 3 * i);
  }
  p.inv_mass[3] *= 2.0;  // integrator masses are not stored either
  m.laws.push_back(bpm::LinearBondedLaw{{6.2e10, 2.48e10, 0.5, 1.25e4, 3.5e4}});
  m.laws.push_back(bpm::JointBilinearLaw{{6.2e10, 2.48e10, 0.1, 0.8, 0.05, 0.6}});
  m.pair_rules.push_back({joint_a, joint_b, 1});
  m.pair_rules.push_back({rock, bottom, 0});
  for (std::uint32_t i = 0; i + 1 < static_cast<std::uint32_t>(n); ++i) {
    m.contacts.push(i, i + 1, 10.0 * i - 55.5, static_cast<std::uint8_t>(i % 2),
                    static_cast<std::uint8_t>(i % 4 == 1));
    if (i + 5 < static_cast<std::uint32_t>(n))
      m.contacts.push(i, i + 5, -1e-3 * i, 0, static_cast<std::uint8_t>((i / 2) % 2));
  }
  m.meta = {{"kind", "test"}, {"width_m", 0.02}, {"nested", {{"list", {1, 2, 3}}, {"s", "x"}}},
            {"rho_continuum_kg_m3", 2500.5}};
  return m;
}

void expect_same_model(const bpm::Model& a, const bpm::Model& b) {
  const auto& p = a.particles;
  const auto& q = b.particles;
  ASSERT_EQ(p.size(), q.size());
  EXPECT_EQ(p.x, q.x);
  EXPECT_EQ(p.y, q.y);
  EXPECT_EQ(p.theta, q.theta);
  EXPECT_EQ(p.vx, q.vx);
  EXPECT_EQ(p.vy, q.vy);
  EXPECT_EQ(p.omega, q.omega);
  EXPECT_EQ(p.radius, q.radius);
  EXPECT_EQ(p.mass, q.mass);
  EXPECT_EQ(p.inertia, q.inertia);
  EXPECT_EQ(p.groups, q.groups);
  EXPECT_EQ(p.id, q.id);
  const auto& c = a.contacts;
  const auto& d = b.contacts;
  ASSERT_EQ(c.size(), d.size());
  EXPECT_EQ(c.i, d.i);
  EXPECT_EQ(c.j, d.j);
  EXPECT_EQ(c.shear_force, d.shear_force);
  EXPECT_EQ(c.bonded, d.bonded);
  EXPECT_EQ(c.law, d.law);
  EXPECT_EQ(a.groups.names, b.groups.names);
  ASSERT_EQ(a.laws.size(), b.laws.size());
  for (std::size_t k = 0; k < a.laws.size(); ++k) {
    EXPECT_EQ(a.laws[k].index(), b.laws[k].index());
    EXPECT_EQ(bpm::law_to_json(a.laws[k]), bpm::law_to_json(b.laws[k]));
  }
  ASSERT_EQ(a.pair_rules.size(), b.pair_rules.size());
  for (std::size_t k = 0; k < a.pair_rules.size(); ++k) {
    EXPECT_EQ(a.pair_rules[k].a, b.pair_rules[k].a);
    EXPECT_EQ(a.pair_rules[k].b, b.pair_rules[k].b);
    EXPECT_EQ(a.pair_rules[k].law, b.pair_rules[k].law);
  }
  EXPECT_EQ(a.meta, b.meta);
}

bpm::Traces rich_traces() {
  bpm::Traces t;
  t.names = {"s0p0_vy", "s0p0_vx", "s1p0_vy", "input_vy"};
  t.t0 = 2.5e-8;
  t.dt = 1e-7;
  t.meta = {{"sections", {{{"height_m", 0.004}, {"ball_ids", {1, 2}}}}}, {"frequency_Hz", 1e4}};
  t.data.resize(t.names.size());
  for (std::size_t c = 0; c < t.names.size(); ++c)
    for (int s = 0; s < 257; ++s)
      t.data[c].push_back(std::sin(0.1 * s + static_cast<double>(c)) * 1e-3 + 1e-310 * s);
  t.data[2][7] = -0.0;
  return t;
}

// Header field offsets (see io.hpp): magic[8], version u32 at 8,
// header_bytes u32 at 12, count_a u64 at 16, count_b u64 at 24,
// payload_bytes u64 at 32, checksum u64 at 40.
constexpr std::size_t kHeader = 48;

template <class T>
void poke(std::string& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

}  // namespace

// ---------------------------------------------------------------- round trips

TEST(StateFile, RoundTripKeepsEveryStoredField) {
  TempDir dir;
  const auto m = rich_model();
  bpm::save_state(dir / "a.state", m);
  const auto back = bpm::load_state(dir / "a.state");
  expect_same_model(m, back);
  // not stored: forces start at zero and the integrator has physical inertia
  const auto& q = back.particles;
  ASSERT_EQ(q.fx.size(), q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(q.fx[i], 0.0);
    EXPECT_EQ(q.fy[i], 0.0);
    EXPECT_EQ(q.moment[i], 0.0);
    EXPECT_EQ(q.inv_mass[i], 1.0 / q.mass[i]);
    EXPECT_EQ(q.inv_inertia[i], 1.0 / q.inertia[i]);
  }
  // the joint law keeps its parameters and the law of each contact survives
  const auto& jl = std::get<bpm::JointBilinearLaw>(back.laws[1]);
  EXPECT_EQ(jl.p.d_ki, 0.1);
  EXPECT_EQ(jl.p.d_kf, 0.8);
  EXPECT_EQ(jl.p.d_radius, 0.05);
  EXPECT_EQ(jl.p.friction, 0.6);
  EXPECT_EQ(back.law_for_pair(1, 2), 1);
  // saving what was loaded writes the same bytes
  bpm::save_state(dir / "b.state", back);
  EXPECT_EQ(read_bytes(dir / "a.state"), read_bytes(dir / "b.state"));
}

TEST(StateFile, RoundTripOfALattice) {
  TempDir dir;
  const bpm::LatticeParams lp{"hexagonal", 0.02, 0.05, 0.000665, 6.2e10, 6.2e10, 2977.0,
                              0.5, 1e30, 1e30, 0.001};
  const auto m = bpm::build_lattice(lp);
  bpm::save_state(dir / "hex.state", m);
  expect_same_model(m, bpm::load_state(dir / "hex.state"));
}

TEST(StateFile, EmptyContactListRoundTrips) {
  TempDir dir;
  auto m = rich_model();
  m.contacts.clear();
  bpm::save_state(dir / "a.state", m);
  expect_same_model(m, bpm::load_state(dir / "a.state"));
}

TEST(TraceFile, RoundTripKeepsEverything) {
  TempDir dir;
  const auto t = rich_traces();
  bpm::save_traces(dir / "a.trace", t);
  const auto back = bpm::load_traces(dir / "a.trace");
  EXPECT_EQ(back.names, t.names);
  EXPECT_EQ(back.t0, t.t0);
  EXPECT_EQ(back.dt, t.dt);
  EXPECT_EQ(back.meta, t.meta);
  ASSERT_EQ(back.data.size(), t.data.size());
  for (std::size_t c = 0; c < t.data.size(); ++c) {
    ASSERT_EQ(back.data[c].size(), t.data[c].size());
    EXPECT_EQ(0, std::memcmp(back.data[c].data(), t.data[c].data(),
                             t.data[c].size() * sizeof(double)))
        << "channel " << t.names[c] << " differs bitwise";
  }
  EXPECT_TRUE(std::signbit(back.data[2][7]));
  EXPECT_EQ(&back.channel("s1p0_vy"), &back.data[2]);
  EXPECT_TRUE(throws_input_error([&] { back.channel("nope"); }, {"nope"}));
  bpm::save_traces(dir / "b.trace", back);
  EXPECT_EQ(read_bytes(dir / "a.trace"), read_bytes(dir / "b.trace"));
}

TEST(TraceFile, ZeroSamplesRoundTrip) {
  TempDir dir;
  bpm::Traces t;
  t.names = {"a", "b"};
  t.data.resize(2);
  bpm::save_traces(dir / "a.trace", t);
  const auto back = bpm::load_traces(dir / "a.trace");
  EXPECT_EQ(back.names, t.names);
  ASSERT_EQ(back.data.size(), 2u);
  EXPECT_EQ(back.samples(), 0u);
}

TEST(TraceFile, ChannelsOfDifferentLengthAreNotWritten) {
  TempDir dir;
  auto t = rich_traces();
  t.data[1].pop_back();
  EXPECT_THROW(bpm::save_traces(dir / "a.trace", t), std::logic_error);
  EXPECT_TRUE(dir.listing().empty());
}

// ------------------------------------------------------------------ rejection

class BadFiles : public ::testing::Test {
 protected:
  TempDir dir;
  std::string state_path, trace_path, state_bytes, trace_bytes;
  void SetUp() override {
    state_path = dir / "good.state";
    trace_path = dir / "good.trace";
    bpm::save_state(state_path, rich_model());
    bpm::save_traces(trace_path, rich_traces());
    state_bytes = read_bytes(state_path);
    trace_bytes = read_bytes(trace_path);
  }
  std::string bad(const std::string& name, const std::string& bytes) {
    const auto path = dir / name;
    write_bytes(path, bytes);
    return path;
  }
};

TEST_F(BadFiles, MissingFile) {
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(dir / "nope.state"); },
                                 {"cannot open", "nope.state"}));
  EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(dir / "nope.trace"); },
                                 {"cannot open", "nope.trace"}));
}

TEST_F(BadFiles, WrongMagic) {
  auto s = state_bytes;
  std::memcpy(s.data(), "BPMSTATX", 8);
  const auto p = bad("magic.state", s);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(p); }, {p, "BPMSTATE", "wrong magic"}));
  auto t = trace_bytes;
  t[0] = 'X';
  const auto q = bad("magic.trace", t);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(q); }, {q, "BPMTRACE", "wrong magic"}));
  const auto r = bad("text.state", "this is not a state file at all, it is text......\n");
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(r); }, {"wrong magic"}));
}

TEST_F(BadFiles, WrongVersion) {
  auto s = state_bytes;
  poke<std::uint32_t>(s, 8, bpm::kStateVersion + 1);
  const auto p = bad("version.state", s);
  EXPECT_TRUE(throws_input_error(
      [&] { bpm::load_state(p); },
      {p, "version " + std::to_string(bpm::kStateVersion + 1),
       "reads version " + std::to_string(bpm::kStateVersion)}));
  auto t = trace_bytes;
  poke<std::uint32_t>(t, 8, 0);
  const auto q = bad("version.trace", t);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(q); }, {q, "version 0"}));
}

TEST_F(BadFiles, TruncatedAtManyPoints) {
  const std::size_t n = state_bytes.size();
  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{20},
                          kHeader - 1, kHeader, kHeader + 3, kHeader + 100, n / 2, n - 8,
                          n - 1}) {
    SCOPED_TRACE("state cut at " + std::to_string(cut) + " of " + std::to_string(n));
    const auto p = bad("cut.state", state_bytes.substr(0, cut));
    EXPECT_TRUE(throws_input_error([&] { bpm::load_state(p); }, {p, "truncated"}));
  }
  const std::size_t m = trace_bytes.size();
  for (std::size_t cut : {std::size_t{0}, std::size_t{47}, std::size_t{48}, std::size_t{60},
                          m / 3, m - 1}) {
    SCOPED_TRACE("trace cut at " + std::to_string(cut) + " of " + std::to_string(m));
    const auto p = bad("cut.trace", trace_bytes.substr(0, cut));
    EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(p); }, {p, "truncated"}));
  }
}

TEST_F(BadFiles, PaddedFile) {
  const auto p = bad("padded.state", state_bytes + std::string(8, '\0'));
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(p); }, {p, "padded"}));
}

TEST_F(BadFiles, CorruptedPayloadByte) {
  // one flipped bit anywhere in the payload: metadata, positions, contacts
  for (std::size_t at : {kHeader + 1, kHeader + 20, state_bytes.size() / 2,
                         state_bytes.size() - 1}) {
    SCOPED_TRACE("state byte " + std::to_string(at));
    auto s = state_bytes;
    s[at] = static_cast<char>(s[at] ^ 0x10);
    const auto p = bad("corrupt.state", s);
    EXPECT_TRUE(throws_input_error([&] { bpm::load_state(p); }, {p, "corrupt", "checksum"}));
  }
  auto t = trace_bytes;
  t[t.size() - 3] = static_cast<char>(t[t.size() - 3] ^ 0x01);
  const auto q = bad("corrupt.trace", t);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(q); }, {q, "checksum"}));
  // a corrupted stored checksum is caught as well
  auto c = state_bytes;
  c[40] = static_cast<char>(c[40] ^ 0x80);
  const auto r = bad("checksum.state", c);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(r); }, {"checksum"}));
}

// The counts in the header are not covered by the checksum: a corrupted
// count must still give an InputError, never a crash or a huge allocation.
TEST_F(BadFiles, CorruptedHeaderCounts) {
  const std::uint64_t counts[] = {0, 1, 36, 38, 1000, std::uint64_t{1} << 40,
                                  std::uint64_t{1} << 61, std::uint64_t{1} << 62,
                                  ~std::uint64_t{0}};
  for (std::size_t field : {std::size_t{16}, std::size_t{24}}) {
    for (auto count : counts) {
      SCOPED_TRACE("header offset " + std::to_string(field) + " count " + std::to_string(count));
      auto s = state_bytes;
      poke<std::uint64_t>(s, field, count);
      const auto p = bad("count.state", s);
      EXPECT_TRUE(throws_input_error([&] { bpm::load_state(p); }, {p}));
      auto t = trace_bytes;
      poke<std::uint64_t>(t, field, count);
      const auto q = bad("count.trace", t);
      EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(q); }, {q}));
    }
  }
}

TEST_F(BadFiles, TraceGivenForStateAndStateGivenForTrace) {
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(trace_path); },
                                 {trace_path, "not a BPMSTATE file"}));
  EXPECT_TRUE(throws_input_error([&] { bpm::load_traces(state_path); },
                                 {state_path, "not a BPMTRACE file"}));
}

TEST_F(BadFiles, ContactToAMissingBallOrLaw) {
  auto m = rich_model();
  m.contacts.push(3, 99, 0.0, 1, 0);
  bpm::save_state(dir / "ball.state", m);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(dir / "ball.state"); },
                                 {"missing ball or law"}));
  m = rich_model();
  m.contacts.push(3, 4, 0.0, 1, 7);
  bpm::save_state(dir / "law.state", m);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(dir / "law.state"); },
                                 {"missing ball or law"}));
  m = rich_model();
  m.contacts.clear();
  m.laws.clear();
  bpm::save_state(dir / "nolaw.state", m);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(dir / "nolaw.state"); },
                                 {"no contact law"}));
}

// ------------------------------------------------------------- atomic writes

TEST(AtomicWrite, LeavesNoTemporaryFile) {
  TempDir dir;
  bpm::save_state(dir / "a.state", rich_model());
  bpm::save_traces(dir / "a.trace", rich_traces());
  bpm::write_json_atomically(dir / "a.json", {{"x", 1}});
  // overwriting an existing artefact also leaves nothing else behind
  bpm::save_state(dir / "a.state", rich_model());
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"a.json", "a.state", "a.trace"}));
}

TEST(AtomicWrite, FailedWriteLeavesNoPartialFile) {
  TempDir dir;
  // the directory does not exist
  EXPECT_TRUE(throws_input_error(
      [&] { bpm::save_state(dir / "missing/a.state", rich_model()); }, {"cannot write"}));
  // the parent is a file
  write_bytes(dir / "plain", "x");
  EXPECT_TRUE(throws_input_error(
      [&] { bpm::save_traces(dir / "plain/a.trace", rich_traces()); }, {"cannot write"}));
  // the target is a directory: the temporary is written, the rename fails
  fs::create_directory(dir.path / "isdir");
  EXPECT_TRUE(throws_input_error([&] { bpm::save_state(dir / "isdir", rich_model()); },
                                 {"cannot rename"}));
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"isdir", "plain"}));
  EXPECT_TRUE(fs::is_empty(dir.path / "isdir"));
}

TEST(AtomicWrite, UnwritableDirectoryLeavesNoFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  TempDir dir;
  fs::create_directory(dir.path / "ro");
  fs::permissions(dir.path / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_TRUE(throws_input_error([&] { bpm::save_state(dir / "ro/a.state", rich_model()); },
                                 {"cannot write"}));
  fs::permissions(dir.path / "ro", fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(dir.path / "ro"));
}

// A write that fails half way (file size limit, as for a full disk) removes
// its temporary and leaves an existing artefact untouched.
TEST(AtomicWrite, WriteFailingHalfWayLeavesNoPartialFile) {
  TempDir dir;
  bpm::save_state(dir / "a.state", rich_model());
  const auto before = read_bytes(dir / "a.state");
  auto big = rich_model();
  for (int k = 0; k < 2000; ++k) big.particles.add(1.0 + k, 0.0, 1e-3, 2000.0);
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    bpm::save_state(dir / "a.state", big);
  } catch (const bpm::InputError&) {
    threw = true;
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{"a.state"}));
  EXPECT_EQ(read_bytes(dir / "a.state"), before);
}
