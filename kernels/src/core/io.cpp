#include "bpm/core/io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "io_values.hpp"

namespace bpm {

namespace {

constexpr std::uint32_t kHeaderBytes = 48;

struct Header {
  char magic[8];
  std::uint32_t version, header_bytes;
  std::uint64_t count_a, count_b, payload_bytes, checksum;
};
static_assert(sizeof(Header) == kHeaderBytes);

// Append-only byte buffer for the payload.
struct Writer {
  std::string bytes;
  template <class T>
  void array(const std::vector<T>& v) {
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void u64(std::uint64_t v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void text(const std::string& s) { u64(s.size()); bytes += s; }
};

// Bounds-checked reader over a payload.
struct Reader {
  const std::string& bytes;
  std::size_t pos = 0;
  std::string path;
  // n items of `size` bytes; written so that a corrupted count cannot overflow
  void need(std::size_t n, std::size_t size = 1) const {
    if (n > (bytes.size() - pos) / size)
      throw InputError("'" + path + "' is truncated: the payload ends early");
  }
  template <class T>
  void array(std::vector<T>& v, std::size_t n) {
    need(n, sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), bytes.data() + pos, n * sizeof(T));  // an empty v has no data()
    pos += n * sizeof(T);
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + pos, 8);
    pos += 8;
    return v;
  }
  std::string text() {
    const auto n = u64();
    need(n);
    std::string s = bytes.substr(pos, n);
    pos += n;
    return s;
  }
};

std::string pack(const char* magic, std::uint32_t version, std::uint64_t a, std::uint64_t b,
                 const std::string& payload) {
  Header h{};
  std::memcpy(h.magic, magic, 8);
  h.version = version;
  h.header_bytes = kHeaderBytes;
  h.count_a = a;
  h.count_b = b;
  h.payload_bytes = payload.size();
  h.checksum = fnv1a64(payload.data(), payload.size());
  std::string out(reinterpret_cast<const char*>(&h), sizeof h);
  return out + payload;
}

// The whole of a regular file. A directory, a device or a pipe is refused
// first: /dev/zero would otherwise be read until memory runs out.
std::string read_regular_file(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError("cannot open '" + path + "'");
  if (std::filesystem::is_directory(st))
    throw InputError("'" + path + "' is a directory, not an artefact file");
  if (!std::filesystem::is_regular_file(st))
    throw InputError("'" + path + "' is not a regular file (a device or a pipe is no artefact)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reads and checks the header and the checksum; returns the payload.
std::string unpack(const std::string& path, const char* magic, std::uint32_t version,
                   Header& h) {
  const std::string all = read_regular_file(path);
  if (all.size() < kHeaderBytes)
    throw InputError("'" + path + "' is truncated: shorter than its header");
  std::memcpy(&h, all.data(), kHeaderBytes);
  if (std::memcmp(h.magic, magic, 8) != 0)
    throw InputError("'" + path + "' is not a " + std::string(magic, 8) + " file (wrong magic)");
  if (h.version != version)
    throw InputError("'" + path + "' has format version " + std::to_string(h.version) +
                     ", this build reads version " + std::to_string(version));
  if (all.size() - kHeaderBytes != h.payload_bytes)
    throw InputError("'" + path + "' is truncated or padded: payload has " +
                     std::to_string(all.size() - kHeaderBytes) + " bytes, header says " +
                     std::to_string(h.payload_bytes));
  std::string payload = all.substr(kHeaderBytes);
  if (fnv1a64(payload.data(), payload.size()) != h.checksum)
    throw InputError("'" + path + "' is corrupt: checksum mismatch");
  return payload;
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  return h;
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)  // the path the caller asked for, and why (errno of the failed open)
      throw InputError("cannot write '" + path + "' (through '" + tmp + "'): " +
                       std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError("failed writing '" + tmp + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}

void write_json_atomically(const std::string& path, const json& j) {
  write_file_atomically(path, j.dump(2) + "\n");
}

// The bond arrays are in the file only when a law of the model reads them,
// so the files of models without one keep their layout (io.hpp).
static bool carries_bond(const std::vector<ContactLaw>& laws) {
  for (const auto& law : laws)
    if (law_carries_bond(law)) return true;
  return false;
}

void save_state(const std::string& path, const Model& m) {
  json meta = {{"groups", m.groups.names}, {"laws", json::array()},
               {"pair_rules", json::array()}, {"model", m.meta}};
  for (const auto& law : m.laws) meta["laws"].push_back(law_to_json(law));
  for (const auto& r : m.pair_rules)
    meta["pair_rules"].push_back({{"a", r.a}, {"b", r.b}, {"law", r.law}});
  // only periodic models carry the period and the images: other files keep their bytes
  if (m.periodic_x.on())
    meta["periodic_x"] = {{"x0_m", m.periodic_x.x0}, {"width_m", m.periodic_x.width}};
  check_state_values(path, m, ValueCheck::kWriting);
  const auto& p = m.particles;
  const auto& c = m.contacts();
  Writer w;
  w.text(meta.dump());
  w.array(p.x); w.array(p.y); w.array(p.theta);
  w.array(p.vx); w.array(p.vy); w.array(p.omega);
  w.array(p.radius); w.array(p.mass); w.array(p.inertia);
  w.array(p.groups); w.array(p.id);
  w.array(c.i); w.array(c.j); w.array(c.shear_force); w.array(c.bonded); w.array(c.law);
  if (carries_bond(m.laws))
    for (const auto& slot : c.bond) w.array(slot);
  if (m.periodic_x.on()) w.array(c.image);
  write_file_atomically(path, pack("BPMSTATE", kStateVersion, p.size(), c.size(), w.bytes));
}

Model load_state(const std::string& path) {
  Header h{};
  const std::string payload = unpack(path, "BPMSTATE", kStateVersion, h);
  Reader r{payload, 0, path};
  Model m;
  json meta;
  try {
    meta = json::parse(r.text());
    m.groups.names = meta.at("groups").get<std::vector<std::string>>();
    for (const auto& law : meta.at("laws")) m.laws.push_back(make_law(law.at("law"), law));
    for (const auto& rule : meta.at("pair_rules"))
      m.pair_rules.push_back({rule.at("a"), rule.at("b"), rule.at("law")});
    m.meta = meta.at("model");
    if (meta.contains("periodic_x"))
      m.periodic_x = {meta["periodic_x"].at("x0_m"), meta["periodic_x"].at("width_m")};
  } catch (const json::exception& e) {
    throw InputError("'" + path + "' has unreadable metadata: " + e.what());
  } catch (const InputError& e) {  // a law the build does not know, or out-of-range law params
    throw InputError("'" + path + "' has unusable metadata: " + e.what());
  }
  auto& p = m.particles;
  const std::size_t n = h.count_a, nc = h.count_b;
  // bytes of one ball and one contact in the arrays below
  const std::size_t ball_bytes = 9 * sizeof(double) + sizeof(GroupMask) + sizeof(std::uint32_t);
  const std::size_t contact_bytes = 2 * sizeof(std::uint32_t) + sizeof(double) + 2 +
                                    (carries_bond(m.laws) ? kBondSlots * sizeof(double) : 0);
  check_counts_fit(path, h.count_a, ball_bytes, h.count_b, contact_bytes, payload.size() - r.pos);
  r.array(p.x, n); r.array(p.y, n); r.array(p.theta, n);
  r.array(p.vx, n); r.array(p.vy, n); r.array(p.omega, n);
  r.array(p.radius, n); r.array(p.mass, n); r.array(p.inertia, n);
  r.array(p.groups, n); r.array(p.id, n);
  p.fx.assign(n, 0.0); p.fy.assign(n, 0.0); p.moment.assign(n, 0.0);
  p.inv_mass.resize(n); p.inv_inertia.resize(n);
  p.restore_physical_inertia();
  auto& c = m.edit_contacts();
  r.array(c.i, nc); r.array(c.j, nc); r.array(c.shear_force, nc);
  r.array(c.bonded, nc); r.array(c.law, nc);
  for (auto& slot : c.bond) {
    if (carries_bond(m.laws)) r.array(slot, nc);
    else slot.assign(nc, 0.0);
  }
  if (m.periodic_x.on()) r.array(c.image, nc);
  else c.image.assign(nc, 0);
  if (r.pos != payload.size()) throw InputError("'" + path + "' has trailing bytes");
  for (std::size_t k = 0; k < nc; ++k)
    if (c.i[k] >= n || c.j[k] >= n || c.i[k] >= c.j[k] || c.law[k] >= m.laws.size())
      throw InputError("'" + path + "' is corrupt: contact " + std::to_string(k) +
                       " refers to a missing ball or law");
  if (m.laws.empty()) throw InputError("'" + path + "' defines no contact law");
  check_state_values(path, m);
  return m;
}

const std::vector<double>& Traces::channel(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return data[k];
  throw InputError("trace file has no channel '" + name + "'");
}

void save_traces(const std::string& path, const Traces& t) {
  check_trace_values(path, t, ValueCheck::kWriting);
  const json meta = {{"names", t.names}, {"t0_s", t.t0}, {"dt_s", t.dt}, {"meta", t.meta}};
  Writer w;
  w.text(meta.dump());
  for (const auto& ch : t.data) {
    if (ch.size() != t.samples()) throw std::logic_error("trace channels differ in length");
    w.array(ch);
  }
  write_file_atomically(path, pack("BPMTRACE", kTraceVersion, t.data.size(), t.samples(), w.bytes));
}

Traces load_traces(const std::string& path) {
  Header h{};
  const std::string payload = unpack(path, "BPMTRACE", kTraceVersion, h);
  Reader r{payload, 0, path};
  Traces t;
  try {
    const json meta = json::parse(r.text());
    t.names = meta.at("names").get<std::vector<std::string>>();
    t.t0 = meta.at("t0_s");
    t.dt = meta.at("dt_s");
    t.meta = meta.at("meta");
  } catch (const json::exception& e) {
    throw InputError("'" + path + "' has unreadable metadata: " + e.what());
  }
  if (t.names.size() != h.count_a)
    throw InputError("'" + path + "' is corrupt: channel names do not match the header");
  t.data.resize(h.count_a);
  for (auto& ch : t.data) r.array(ch, h.count_b);
  if (r.pos != payload.size()) throw InputError("'" + path + "' has trailing bytes");
  check_trace_values(path, t);
  return t;
}

}  // namespace bpm
