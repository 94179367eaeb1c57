#include "io_values.hpp"

#include <cmath>

#include "bpm/core/stepper.hpp"

namespace bpm {

namespace {

// Who refuses: a reader, whose file is corrupt (InputError), or a writer,
// whose run gave values no file may hold (SimulationError): then nothing is
// written, and the run does not end with a NaN saved and exit 0.
struct Check {
  const std::string& path;
  ValueCheck mode;
  [[noreturn]] void fail(const std::string& why) const {
    if (mode == ValueCheck::kWriting)
      throw SimulationError("not writing '" + path + "': the run gave " + why);
    throw InputError("'" + path + "' is corrupt: " + why);
  }
};

[[noreturn]] void refuse(const Check& path, const std::string& what, std::size_t item,
                         const char* field, double value, const char* allowed) {
  path.fail(what + " " + std::to_string(item) + " has " + field + " = " + number_text(value) +
            ", allowed " + allowed);
}

void finite(const Check& path, const char* what, const char* field,
            const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) refuse(path, what, k, field, v[k], "a finite number");
}

// Radii, masses and inertias divide the forces: zero is as bad as negative,
// and a subnormal one has an infinite inverse (the fuzz harness found one).
void positive(const Check& path, const char* field, const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!(v[k] > 0.0 && std::isnormal(v[k])))
      refuse(path, "ball", k, field, v[k], "(0, inf), a normal double (1/value finite)");
}

void check_groups(const Check& path, const Model& m) {
  const std::size_t bits = m.groups.names.size();
  const GroupMask named = bits >= 32 ? ~GroupMask{0} : (GroupMask{1} << bits) - 1;
  const auto& g = m.particles.groups;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g[k] & ~named)
      path.fail("ball " + std::to_string(k) + " has group mask " + std::to_string(g[k]) +
                ", allowed bits [0, " + std::to_string(bits) + ") (the file names " +
                std::to_string(bits) + " groups)");
  for (std::size_t k = 0; k < m.pair_rules.size(); ++k)
    if (m.pair_rules[k].law >= m.laws.size())
      path.fail("pair rule " + std::to_string(k) + " has law " +
                std::to_string(m.pair_rules[k].law) + ", allowed [0, " +
                std::to_string(m.laws.size()) + ")");
}

}  // namespace

void check_state_values(const std::string& file, const Model& m, ValueCheck mode) {
  const Check path{file, mode};
  const auto& p = m.particles;
  finite(path, "ball", "x", p.x);
  finite(path, "ball", "y", p.y);
  finite(path, "ball", "theta", p.theta);
  finite(path, "ball", "vx", p.vx);
  finite(path, "ball", "vy", p.vy);
  finite(path, "ball", "omega", p.omega);
  const auto& c = m.contacts();
  finite(path, "contact", "shear_force", c.shear_force);
  for (const auto& slot : c.bond) finite(path, "contact", "bond history", slot);
  // A writer checks what a run can spoil, the values it integrates; the rest
  // is set when the model is built (and the tests write such files on purpose
  // to see the reader refuse them).
  if (mode == ValueCheck::kWriting) return;
  positive(path, "radius", p.radius);
  positive(path, "mass", p.mass);
  positive(path, "inertia", p.inertia);
  check_groups(path, m);
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.bonded[k] > 1) refuse(path, "contact", k, "bonded", c.bonded[k], "0 or 1");
}

void check_trace_values(const std::string& file, const Traces& t, ValueCheck mode) {
  const Check path{file, mode};
  if (!std::isfinite(t.t0)) path.fail("t0_s = " + number_text(t.t0) + ", allowed a finite number");
  // analyses divide by dt; a record without samples has none to space
  if (t.samples() > 0 && !(t.dt > 0.0 && std::isnormal(t.dt)))
    path.fail("dt_s = " + number_text(t.dt) + ", allowed (0, inf), a normal double");
  for (std::size_t c = 0; c < t.data.size(); ++c)
    for (std::size_t s = 0; s < t.data[c].size(); ++s)
      if (!std::isfinite(t.data[c][s]))
        path.fail("channel '" + t.names[c] + "' sample " + std::to_string(s) + " = " +
                  number_text(t.data[c][s]) + ", allowed a finite number");
}

void check_counts_fit(const std::string& path, std::uint64_t count_a, std::size_t bytes_a,
                      std::uint64_t count_b, std::size_t bytes_b, std::size_t payload) {
  // by division, so that a corrupted count cannot overflow the product
  const bool fits = count_a <= payload / bytes_a &&
                    (bytes_b == 0 || count_b <= (payload - count_a * bytes_a) / bytes_b);
  if (!fits)
    throw InputError("'" + path + "' is truncated or corrupt: its header counts " +
                     std::to_string(count_a) + " and " + std::to_string(count_b) +
                     " items, more than its " + std::to_string(payload) + "-byte payload holds");
}

}  // namespace bpm
