// Fuzz harness of load_state and load_traces:
//   fuzz_readers [inputs = 10000] [seed = 1]
// feeds `inputs` deterministic mutations (fuzz_mutate.hpp) of small valid
// files to the readers. Passing means: every input is either refused with
// bpm::InputError or accepted with every field in range (checked here, field
// by field, independently of the readers' own checks); nothing else is
// thrown. Under -fsanitize=address,undefined (run_fuzz.sh) a memory or UB
// error aborts the run as well. Prints the counts of accepted and refused
// inputs, by mutation and by reason; exits 1 on the first failure.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "fuzz_mutate.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(),
                                                               static_cast<std::streamsize>(bytes.size()));
}

// Empty when the model is one a run could have written, else what is wrong.
std::string state_fault(const bpm::Model& m) {
  const auto& p = m.particles;
  const std::size_t n = p.size();
  for (const auto* v : {&p.y, &p.theta, &p.vx, &p.vy, &p.omega, &p.radius, &p.mass, &p.inertia,
                        &p.fx, &p.inv_mass, &p.inv_inertia})
    if (v->size() != n) return "ball arrays differ in length";
  if (p.groups.size() != n || p.id.size() != n) return "ball arrays differ in length";
  for (std::size_t k = 0; k < n; ++k) {
    for (double v : {p.x[k], p.y[k], p.theta[k], p.vx[k], p.vy[k], p.omega[k]})
      if (!std::isfinite(v)) return "non-finite ball value";
    for (double v : {p.radius[k], p.mass[k], p.inertia[k]})
      if (!(v > 0.0 && std::isnormal(v))) return "radius, mass or inertia not in (0, inf)";
    // what the integrator divides by must be finite too
    for (double v : {p.inv_mass[k], p.inv_inertia[k]})
      if (!(v > 0.0 && std::isfinite(v))) return "infinite inverse mass or inertia";
    if (m.groups.names.size() < 32 && (p.groups[k] >> m.groups.names.size()) != 0)
      return "group bit without a name";
  }
  const auto& c = m.contacts();
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!(c.i[k] < c.j[k] && c.j[k] < n)) return "contact to a missing ball";
    if (c.law[k] >= m.laws.size()) return "contact with a missing law";
    if (c.bonded[k] > 1) return "bonded flag not 0 or 1";
    if (!std::isfinite(c.shear_force[k])) return "non-finite shear force";
    for (const auto& slot : c.bond)
      if (slot.size() != c.size() || !std::isfinite(slot[k])) return "bad bond history";
  }
  for (const auto& r : m.pair_rules)
    if (r.law >= m.laws.size()) return "pair rule with a missing law";
  return m.laws.empty() ? "no law" : "";
}

std::string trace_fault(const bpm::Traces& t) {
  if (!std::isfinite(t.t0)) return "non-finite t0";
  if (t.samples() > 0 && !(t.dt > 0.0 && std::isnormal(t.dt))) return "dt not in (0, inf)";
  if (t.data.size() != t.names.size()) return "channels and names differ";
  for (const auto& ch : t.data) {
    if (ch.size() != t.samples()) return "channels differ in length";
    for (double v : ch)
      if (!std::isfinite(v)) return "non-finite sample";
  }
  return "";
}

// The reason of a refusal, in a few words, for the summary.
std::string reason(const std::string& what) {
  const char* keys[] = {"shorter than its header", "truncated or padded", "truncated or corrupt",
                        "payload ends early", "wrong magic", "format version", "checksum",
                        "unreadable metadata", "unusable metadata", "missing ball or law",
                        "channel names", "trailing bytes", "no contact law", "group mask",
                        "pair rule", "dt_s", "t0_s", "sample", "has x", "has y", "has theta",
                        "has vx", "has vy", "has omega", "has radius", "has mass",
                        "has inertia", "shear_force", "bond history", "bonded"};
  for (const char* k : keys)
    if (what.find(k) != std::string::npos) return k;
  return "other: " + what;
}

struct Tally {
  std::map<std::string, long> accepted, refused;
  long inputs = 0;
};

// One input: false (after printing why) when the readers misbehave.
bool feed(const std::string& path, bool is_state, int kind, Tally& tally) {
  const std::string label = std::string(is_state ? "state " : "trace ") + fuzz::kind_name(kind);
  ++tally.inputs;
  try {
    const std::string fault =
        is_state ? state_fault(bpm::load_state(path)) : trace_fault(bpm::load_traces(path));
    if (!fault.empty()) {
      std::fprintf(stderr, "FAIL input %ld (%s): accepted with %s\n", tally.inputs, label.c_str(),
                   fault.c_str());
      return false;
    }
    ++tally.accepted[label];
  } catch (const bpm::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) {
      std::fprintf(stderr, "FAIL input %ld (%s): message of several lines\n", tally.inputs,
                   label.c_str());
      return false;
    }
    ++tally.refused[(is_state ? "state: " : "trace: ") + reason(e.what())];
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FAIL input %ld (%s): threw a non-InputError: %s\n", tally.inputs,
                 label.c_str(), e.what());
    return false;
  }
  return true;
}

void print(const Tally& t) {
  long accepted = 0, refused = 0;
  for (const auto& [k, v] : t.accepted) accepted += v;
  for (const auto& [k, v] : t.refused) refused += v;
  std::printf("inputs %ld: accepted %ld, refused %ld\n", t.inputs, accepted, refused);
  for (const auto& [k, v] : t.accepted) std::printf("  accepted  %-28s %ld\n", k.c_str(), v);
  for (const auto& [k, v] : t.refused) std::printf("  refused   %-34s %ld\n", k.c_str(), v);
}

}  // namespace

int main(int argc, char** argv) {
  const long inputs = argc > 1 ? std::atol(argv[1]) : 10000;
  const auto seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1ull;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("bpm_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string seed_path = (dir / "seed").string(), path = (dir / "input").string();
  std::vector<std::pair<bool, std::string>> seeds;  // (is a state, bytes)
  for (bool bond : {false, true}) {
    bpm::save_state(seed_path, fuzz::seed_model(bond));
    seeds.emplace_back(true, read_file(seed_path));
  }
  bpm::save_traces(seed_path, fuzz::seed_traces());
  seeds.emplace_back(false, read_file(seed_path));

  std::mt19937_64 rng(seed);
  Tally tally;
  bool ok = true;
  for (const auto& [is_state, bytes] : seeds) {  // the seeds themselves load
    write_file(path, bytes);
    ok = ok && feed(path, is_state, fuzz::kKinds, tally) && tally.refused.empty();
  }
  for (long k = 0; ok && k < inputs; ++k) {
    const auto& [is_state, bytes] = seeds[rng() % seeds.size()];
    const auto kind = static_cast<fuzz::Kind>(rng() % fuzz::kKinds);
    // one mutation, or two stacked, so that a resealed edit meets another
    std::string input = fuzz::mutate(bytes, kind, rng);
    if (rng() % 4 == 0) input = fuzz::mutate(input, kind, rng);
    write_file(path, input);
    ok = feed(path, is_state, kind, tally);
  }
  std::filesystem::remove_all(dir);
  print(tally);
  return ok ? 0 : 1;
}
