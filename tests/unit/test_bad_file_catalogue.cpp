// Bad-input catalogue, state and trace files: truncation, wrong magic and
// version, a checksum mismatch, and values no run writes (non-finite,
// negative, out of range) behind a resealed checksum, so that only the field
// checks can refuse them; a directory or a device instead of a file; header
// counts the payload cannot hold. Exit 2, one line naming the file and what
// is wrong.
#include <limits>

#include "catalogue_helpers.hpp"

using namespace catalogue;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using Edit = std::function<std::string(const std::string&)>;

// The state goes to dynamic-inject, whose parameters are good.
Case state(const std::string& name, const Edit& edit, std::vector<std::string> needles,
           const std::string& path = "in.state") {
  return {name, "dynamic-inject",
          {{"w.json", text(cli_test::inject_params())},
           {"in.state", [edit] { return edit(Catalogue::state()); }}},
          "--params w.json --state " + path + " --traces o.trace --summary s.json", 2,
          std::move(needles)};
}
// The trace goes to extract-waves, whose parameters are good.
Case trace(const std::string& name, const Edit& edit, std::vector<std::string> needles,
           const std::string& path = "in.trace") {
  return {name, "extract-waves",
          {{"x.json", text(cli_test::extract_params())},
           {"in.trace", [edit] { return edit(Catalogue::trace()); }}},
          "--params x.json --traces " + path + " --out o.json", 2, std::move(needles)};
}

Edit cut(std::size_t n) {
  return [n](const std::string& b) { return b.substr(0, n); };
}
template <class T>
Edit header(std::size_t at, T v) {  // not covered by the checksum: no reseal needed
  return [at, v](const std::string& b) {
    std::string out = b;
    poke(out, at, v);
    return out;
  };
}
Edit flip_payload_byte() {
  return [](const std::string& b) {
    std::string out = b;
    out[out.size() / 2] = static_cast<char>(out[out.size() / 2] ^ 0x20);
    return out;
  };
}
Edit ball(StateArray a, std::size_t k, double v) {
  return [a, k, v](const std::string& b) { return state_with(b, a, k, v); };
}
Edit negated(StateArray a, std::size_t k) {
  return [a, k](const std::string& b) { return state_with(b, a, k, -peek<double>(b, state_f64(b, a, k))); };
}
Edit meta(const std::function<void(json&)>& change) {
  return [change](const std::string& b) {
    json m = metadata(b);
    change(m);
    return with_metadata(b, m);
  };
}
Edit sample(std::size_t channel, std::size_t s, double v) {
  return [channel, s, v](const std::string& b) { return trace_with(b, channel, s, v); };
}
Edit unchanged() {
  return [](const std::string& b) { return b; };
}

std::vector<Case> state_cases() {
  return {
      state("StateTruncatedHeader", cut(30), {"'in.state' is truncated: shorter than its header"}),
      state("StateTruncatedPayload", cut(200), {"'in.state' is truncated or padded"}),
      state("StateBadMagic", header(0, std::uint64_t{0x5858585858585858}),
            {"'in.state' is not a BPMSTATE file (wrong magic)"}),
      state("StateWrongVersion", header(8, std::uint32_t{2}),
            {"'in.state' has format version 2, this build reads version 1"}),
      state("StateChecksumMismatch", flip_payload_byte(), {"'in.state' is corrupt: checksum mismatch"}),
      state("StatePaddedPayloadSize", header(32, std::uint64_t{1} << 50),
            {"'in.state' is truncated or padded", "header says 1125899906842624"}),
      state("StateNaNPosition", ball(kX, 3, kNaN), {"'in.state' is corrupt: ball 3 has x = nan",
                                                   "allowed a finite number"}),
      state("StateInfVelocity", ball(kVy, 7, kInf), {"ball 7 has vy = inf", "finite"}),
      state("StateMinusInfSpin", ball(kOmega, 0, -kInf), {"ball 0 has omega = -inf"}),
      state("StateNaNAngle", ball(kTheta, 1, kNaN), {"ball 1 has theta = nan"}),
      state("StateNegativeRadius", negated(kRadius, 2),
            {"'in.state' is corrupt: ball 2 has radius = -0.000665", "allowed (0, inf)"}),
      state("StateNegativeMass", negated(kMass, 4), {"ball 4 has mass = -", "allowed (0, inf)"}),
      state("StateSubnormalMass", ball(kMass, 4, 4.9e-324),
            {"ball 4 has mass = 4.94066e-324", "a normal double (1/value finite)"}),
      state("StateZeroInertia", ball(kInertia, 5, 0.0), {"ball 5 has inertia = 0", "(0, inf)"}),
      state("StateContactToAMissingBall",
            [](const std::string& b) {
              std::string out = b;
              poke(out, contact_j(out, 0), std::uint32_t{4000000000u});
              return reseal(out);
            },
            {"'in.state' is corrupt: contact 0 refers to a missing ball or law"}),
      state("StateGroupBitWithoutName",
            [](const std::string& b) {
              std::string out = b;
              poke(out, arrays_start(out) + peek<std::uint64_t>(b, 16) * 72, std::uint32_t{1u << 30});
              return reseal(out);
            },
            {"ball 0 has group mask 1073741824", "allowed bits [0, "}),
      state("StateUnknownLawName", meta([](json& m) { m["laws"][0]["law"] = "quadratic"; }),
            {"'in.state' has unusable metadata", "unknown contact law 'quadratic'", "known: "}),
      state("StateLawParameterOutOfRange",
            meta([](json& m) { m["laws"][0]["kn_N_per_m"] = -1.0; }),
            {"'in.state' has unusable metadata", "'kn_N_per_m' = -1"}),
      state("StateMetadataWithoutGroups", meta([](json& m) { m.erase("groups"); }),
            {"'in.state' has unreadable metadata", "'groups'"}),
      state("StateHeaderCountsBeyondThePayload", header(16, std::uint64_t{1} << 40),
            {"'in.state' is truncated or corrupt", "1099511627776", "-byte payload"}),
      state("StateHeaderContactCountBeyondThePayload", header(24, ~std::uint64_t{0}),
            {"'in.state' is truncated or corrupt", "18446744073709551615"}),
      state("StateIsADirectory", unchanged(), {"'.' is a directory, not an artefact file"}, "."),
      state("StateIsADevice", unchanged(), {"'/dev/zero' is not a regular file"}, "/dev/zero"),
      state("StateIsMissing", unchanged(), {"cannot open 'nope.state'"}, "nope.state"),
      state("StateGivenATrace", [](const std::string&) { return Catalogue::trace(); },
            {"'in.state' is not a BPMSTATE file"}),
  };
}

std::vector<Case> trace_cases() {
  return {
      trace("TraceTruncatedHeader", cut(47), {"'in.trace' is truncated: shorter than its header"}),
      trace("TraceBadMagic", header(0, std::uint64_t{0}), {"'in.trace' is not a BPMTRACE file"}),
      trace("TraceWrongVersion", header(8, std::uint32_t{0}), {"'in.trace' has format version 0"}),
      trace("TraceChecksumMismatch", flip_payload_byte(), {"'in.trace' is corrupt: checksum mismatch"}),
      trace("TraceNaNSample", sample(0, 5, kNaN), {"'in.trace' is corrupt: channel '",
                                                   "' sample 5 = nan, allowed a finite number"}),
      trace("TraceInfSample", sample(3, 0, kInf), {"' sample 0 = inf"}),
      trace("TraceZeroInterval", meta([](json& m) { m["dt_s"] = 0.0; }),
            {"'in.trace' is corrupt: dt_s = 0, allowed (0, inf)"}),
      trace("TraceNegativeInterval", meta([](json& m) { m["dt_s"] = -1e-7; }),
            {"dt_s = -1e-07, allowed (0, inf)"}),
      trace("TraceNullStartTime", meta([](json& m) { m["t0_s"] = nullptr; }),
            {"'in.trace' has unreadable metadata"}),
      trace("TraceChannelNamesMissOne", meta([](json& m) { m["names"].erase(0); }),
            {"'in.trace' is corrupt: channel names do not match the header"}),
      trace("TraceHeaderSamplesBeyondThePayload", header(24, std::uint64_t{1} << 58),
            {"'in.trace' is truncated"}),
      trace("TraceWithoutSections", meta([](json& m) { m["meta"].erase("sections"); }),
            {"metadata has no 'sections' list"}),
      trace("TraceIsADirectory", unchanged(), {"'.' is a directory"}, "."),
      trace("TraceIsADevice", unchanged(), {"'/dev/zero' is not a regular file"}, "/dev/zero"),
  };
}

class StateCatalogue : public Catalogue {};
class TraceCatalogue : public Catalogue {};

TEST_P(StateCatalogue, IsRefused) { expect_refused(GetParam(), dir.path); }
TEST_P(TraceCatalogue, IsRefused) { expect_refused(GetParam(), dir.path); }

INSTANTIATE_TEST_SUITE_P(BadStateFiles, StateCatalogue, ::testing::ValuesIn(state_cases()),
                         case_name);
INSTANTIATE_TEST_SUITE_P(BadTraceFiles, TraceCatalogue, ::testing::ValuesIn(trace_cases()),
                         case_name);

// The edits themselves keep a good file good: resealing an unchanged state
// or rewriting its metadata as it was is accepted, so each refusal above is
// the edited value's.
TEST(CatalogueEdits, ResealedFilesStayGood) {
  TempDir dir;
  bpm::Model m;
  m.laws.push_back(bpm::LinearBondedLaw{{6.2e10, 2.48e10, 0.5, 1.25e4, 3.5e4}});
  m.groups.add("rock");
  for (int i = 0; i < 4; ++i) m.particles.add(0.002 * i, 0.0, 1e-3, 2600.0, 1);
  m.edit_contacts().push(0, 1, 0.0, 1, 0);
  bpm::save_state(dir / "a.state", m);
  const auto bytes = cli_test::read_text(dir / "a.state");
  cli_test::write_text(dir / "b.state", with_metadata(reseal(bytes), metadata(bytes)));
  EXPECT_EQ(cli_test::read_text(dir / "b.state"), bytes);
  cli_test::write_text(dir / "c.state", state_with(bytes, kRadius, 2, 2e-3));
  EXPECT_EQ(bpm::load_state(dir / "c.state").particles.radius[2], 2e-3);
}

}  // namespace
