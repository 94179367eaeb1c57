// Shared by the bad-input catalogue (test_bad_input_catalogue.cpp,
// test_bad_file_catalogue.cpp, test_unsupported_result_catalogue.cpp): one
// table row per bad input, run through the executable, and byte-level edits
// of state and trace files that reseal the checksum, so that an edit reaches
// the field checks behind it.
#pragma once
#include <functional>
#include <map>
#include <vector>

#include "cli_test_helpers.hpp"

namespace catalogue {

using cli_test::TempDir;

// One bad input: the files it writes (made when the case runs, from the
// shared good inputs), the command, the exit code and the message fragments.
struct Case {
  std::string name;
  std::string exe;
  std::map<std::string, std::function<std::string()>> files;
  std::string args;
  int rc;
  std::vector<std::string> needles;
};

inline std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name; }
inline std::string case_name(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }

// The contract: exit rc, one line "<exe>: error: " (rc 2) or "<exe>: stopped: "
// (rc 3) holding every needle, and nothing written into the directory.
inline void expect_refused(const Case& c, const fs::path& dir) {
  for (const auto& [name, make] : c.files) cli_test::write_text(dir / name, make());
  const auto before = cli_test::listing(dir);
  const auto r = cli_test::run(c.exe, c.args, dir);
  SCOPED_TRACE(c.exe + " " + c.args + "\nstderr: " + r.err);
  EXPECT_EQ(r.rc, c.rc);
  const std::string prefix = c.exe + (c.rc == 3 ? ": stopped: " : ": error: ");
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr must start with '" << prefix << "'";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line only";
  for (const auto& n : c.needles)
    EXPECT_NE(r.err.find(n), std::string::npos) << "message lacks '" << n << "'";
  EXPECT_EQ(cli_test::listing(dir), before) << "an output or temporary file was left behind";
}

// The good state and trace of CliBadInput, for the tables' file recipes.
class Catalogue : public cli_test::CliBadInput, public ::testing::WithParamInterface<Case> {
 public:
  static std::string state() { return good_state(); }
  static std::string trace() { return good_trace(); }
};

inline std::function<std::string()> text(const std::string& s) {
  return [s] { return s; };
}
inline std::function<std::string()> text(const json& j) { return text(j.dump()); }
// j as JSON text with the number `from` spelt `to` (1e999, NaN: what json cannot hold).
inline std::function<std::string()> spelt(const json& j, const std::string& from,
                                          const std::string& to) {
  std::string s = j.dump();
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in " + s);
  return text(s.replace(at, from.size(), to));
}

// ------------------------------------------------ byte edits (layout: io.hpp)

constexpr std::size_t kHeader = 48;

template <class T>
T peek(const std::string& b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}
template <class T>
void poke(std::string& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

// Payload size and checksum recomputed, as the writer would have.
inline std::string reseal(std::string b) {
  poke<std::uint64_t>(b, 32, b.size() - kHeader);
  poke<std::uint64_t>(b, 40, bpm::fnv1a64(b.data() + kHeader, b.size() - kHeader));
  return b;
}

inline std::size_t arrays_start(const std::string& b) {
  return kHeader + 8 + peek<std::uint64_t>(b, kHeader);
}
inline json metadata(const std::string& b) {
  return json::parse(b.substr(kHeader + 8, peek<std::uint64_t>(b, kHeader)));
}
// The file with its metadata replaced (and the length in front of it).
inline std::string with_metadata(const std::string& b, const json& meta) {
  const std::string text = meta.dump();
  std::string out = b.substr(0, kHeader);
  out.append(8, '\0');
  poke<std::uint64_t>(out, kHeader, text.size());
  return reseal(out + text + b.substr(arrays_start(b)));
}

// State f64 arrays in file order; ball k of array `a`.
enum StateArray { kX, kY, kTheta, kVx, kVy, kOmega, kRadius, kMass, kInertia };
inline std::size_t state_f64(const std::string& b, StateArray a, std::size_t k) {
  return arrays_start(b) + (static_cast<std::size_t>(a) * peek<std::uint64_t>(b, 16) + k) * 8;
}
// Contact k's j index: after the balls' 9 f64 + 2 u32 arrays and the i array.
inline std::size_t contact_j(const std::string& b, std::size_t k) {
  const auto n = peek<std::uint64_t>(b, 16), nc = peek<std::uint64_t>(b, 24);
  return arrays_start(b) + n * 80 + nc * 4 + k * 4;
}
inline std::string state_with(const std::string& b, StateArray a, std::size_t k, double v) {
  std::string out = b;
  poke(out, state_f64(out, a, k), v);
  return reseal(out);
}
inline std::string trace_with(const std::string& b, std::size_t channel, std::size_t sample,
                              double v) {
  std::string out = b;
  const auto samples = peek<std::uint64_t>(b, 24);
  poke(out, arrays_start(out) + (channel * samples + sample) * 8, v);
  return reseal(out);
}

// ------------------------------------------------------ synthetic traces

// Two sections of two probes at 0.01 and 0.03 m; vy of each probe is
// shape(t - h / 5000 m/s): a record extract-waves' speed mode reads.
inline bpm::Traces section_traces(const std::function<double(double)>& shape,
                                  std::size_t samples = 400, double dt = 1e-7) {
  bpm::Traces t;
  t.dt = dt;
  t.meta["frequency_Hz"] = 5e4;
  for (std::size_t s = 0; s < 2; ++s) {
    const double h = 0.01 + 0.02 * static_cast<double>(s);
    t.meta["sections"].push_back({{"height_m", h}, {"ball_ids", {2 * s, 2 * s + 1}}});
    for (std::size_t q = 0; q < 2; ++q) {
      t.names.push_back("s" + std::to_string(s) + "p" + std::to_string(q) + "_vy");
      t.data.emplace_back(samples);
      for (std::size_t n = 0; n < samples; ++n)
        t.data.back()[n] = shape(dt * static_cast<double>(n) - h / 5000.0);
    }
  }
  return t;
}

// Ricker wavelet of 50 kHz peaking at t = 0.
inline double ricker(double t) {
  const double a = bpm::kPi * 5e4 * t;
  return (1.0 - 2.0 * a * a) * std::exp(-a * a);
}

inline std::string trace_bytes(const bpm::Traces& t) {
  TempDir d("bpm_catalogue_trace");
  bpm::save_traces(d / "t.trace", t);
  return cli_test::read_text(d / "t.trace");
}

}  // namespace catalogue
