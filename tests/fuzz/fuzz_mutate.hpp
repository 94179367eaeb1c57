// Seeds and mutations of the fuzz harness (fuzz_readers.cpp): small valid
// state and trace files, and deterministic edits of them that reseal the
// checksum, so that most edits get past it to the field checks behind it.
#pragma once
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "bpm/core/io.hpp"

namespace fuzz {

constexpr std::size_t kHeader = 48;  // io.hpp: magic, version, sizes, counts, checksum

template <class T>
T peek(const std::string& b, std::size_t at) {
  T v{};
  if (at + sizeof v <= b.size()) std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}
template <class T>
void poke(std::string& b, std::size_t at, T v) {
  if (at + sizeof v <= b.size()) std::memcpy(b.data() + at, &v, sizeof v);
}

// The header's payload size and checksum, as the writer computes them.
inline void reseal(std::string& b) {
  if (b.size() < kHeader) return;
  poke<std::uint64_t>(b, 32, b.size() - kHeader);
  poke<std::uint64_t>(b, 40, bpm::fnv1a64(b.data() + kHeader, b.size() - kHeader));
}

// Start of the arrays: after the header and the length-prefixed metadata.
inline std::size_t arrays_start(const std::string& b) {
  const auto n = peek<std::uint64_t>(b, kHeader);
  return n < b.size() ? kHeader + 8 + n : b.size();
}

// Every stored field is used: two laws, one of them with bond slots, groups,
// pair rules, bonded and unbonded contacts.
inline bpm::Model seed_model(bool with_bond) {
  bpm::Model m;
  const auto rock = m.groups.add("rock"), top = m.groups.add("top");
  for (int i = 0; i < 6; ++i) {
    m.particles.add(1e-3 * i, 2e-3 * (i % 2), 5e-4 + 1e-5 * i, 2600.0, i < 3 ? rock : rock | top);
    m.particles.vx[i] = 1e-3 * i;
    m.particles.omega[i] = -0.5 * i;
  }
  m.laws.push_back(bpm::LinearBondedLaw{{6.2e10, 2.48e10, 0.5, 1.25e4, 3.5e4}});
  if (with_bond)
    m.laws.push_back(bpm::ParallelBondLaw{{6.2e10, 2.48e10, 0.5, 1e14, 4e13, 1.0, 1e7, 2e7}});
  m.pair_rules.push_back({rock, top, static_cast<std::uint8_t>(m.laws.size() - 1)});
  for (std::uint32_t i = 0; i + 1 < 6; ++i)
    m.edit_contacts().push(i, i + 1, 0.1 * i, i % 2, static_cast<std::uint8_t>(with_bond ? i % 2 : 0));
  m.meta = {{"kind", "fuzz"}};
  return m;
}

inline bpm::Traces seed_traces() {
  bpm::Traces t;
  t.names = {"s0p0_vy", "s0p1_vy", "s1p0_vy"};
  t.t0 = 1e-7;
  t.dt = 2e-7;
  t.meta = {{"sections", {{{"height_m", 0.01}, {"ball_ids", {1, 2}}}}}};
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    t.data.emplace_back();
    for (int s = 0; s < 16; ++s) t.data.back().push_back(std::sin(0.3 * s + c) * 1e-3);
  }
  return t;
}

// Values a field check must refuse, and some it must let through.
inline double special(std::mt19937_64& rng) {
  const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           -1.0, -1e-300, 0.0, -0.0, 4.9e-324, 1e308, -1e308, 1.0};
  return values[rng() % (sizeof values / sizeof values[0])];
}

inline std::uint64_t odd_count(std::mt19937_64& rng, std::uint64_t real) {
  const std::uint64_t values[] = {0, 1, real - 1, real + 1, real * 2, std::uint64_t{1} << 32,
                                  std::uint64_t{1} << 61, ~std::uint64_t{0}, rng()};
  return values[rng() % (sizeof values / sizeof values[0])];
}

enum Kind { kFlip, kTruncate, kHeaderField, kSpecialDouble, kIndex, kByte, kMetadata, kKinds };
inline const char* kind_name(int k) {
  const char* names[] = {"byte flips", "truncation", "header field", "special f64",
                         "u32 index",  "u8 field",   "metadata text", "unmutated seed"};
  return names[k];
}

// One mutation of `b`; all but the raw flips and the header edits reseal.
inline std::string mutate(std::string b, Kind kind, std::mt19937_64& rng) {
  const std::size_t start = arrays_start(b), n = b.size();
  auto at = [&](std::size_t lo, std::size_t width) {
    return lo + width > n ? lo : lo + rng() % ((n - lo - width) + 1);
  };
  switch (kind) {
    case kFlip:
      for (int k = 0, m = 1 + rng() % 4; k < m; ++k) b[rng() % n] ^= char(1u << rng() % 8);
      if (rng() % 2) reseal(b);
      break;
    case kTruncate:
      b.resize(rng() % n);
      if (rng() % 2) reseal(b);
      break;
    case kHeaderField: {
      const std::size_t field = (rng() % 2) ? 16 : 24;
      if (rng() % 4 == 0) poke<std::uint32_t>(b, 8, static_cast<std::uint32_t>(rng() % 3));
      else poke<std::uint64_t>(b, field, odd_count(rng, peek<std::uint64_t>(b, field)));
      break;
    }
    case kSpecialDouble:  // aligned to the f64 grid of the arrays
      poke(b, start + 8 * ((at(start, 8) - start) / 8), special(rng));
      reseal(b);
      break;
    case kIndex:
      poke<std::uint32_t>(b, at(start, 4), static_cast<std::uint32_t>(rng() % 12) - 2u);
      reseal(b);
      break;
    case kByte:
      poke<std::uint8_t>(b, at(start, 1), static_cast<std::uint8_t>(rng()));
      reseal(b);
      break;
    case kMetadata:  // a character of the JSON text (a NUL too), for the parser and the laws
      if (start > kHeader + 8) b[kHeader + 8 + rng() % (start - kHeader - 8)] = "0-9.e\"{}[],:x"[rng() % 14];
      reseal(b);
      break;
    default:
      break;
  }
  return b;
}

}  // namespace fuzz
