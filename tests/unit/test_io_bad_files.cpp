// Artefact formats: rejection of bad files with bpm::InputError and a
// clear reason, and atomic writes.
#include "io_test_helpers.hpp"

using namespace io_test;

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
  m.edit_contacts().push(3, 99, 0.0, 1, 0);
  bpm::save_state(dir / "ball.state", m);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(dir / "ball.state"); },
                                 {"missing ball or law"}));
  m = rich_model();
  m.edit_contacts().push(3, 4, 0.0, 1, 7);
  bpm::save_state(dir / "law.state", m);
  EXPECT_TRUE(throws_input_error([&] { bpm::load_state(dir / "law.state"); },
                                 {"missing ball or law"}));
  m = rich_model();
  m.edit_contacts().clear();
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
