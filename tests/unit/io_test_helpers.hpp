// Shared by the artefact-format tests (test_io_roundtrip.cpp,
// test_io_bad_files.cpp): a scratch directory, byte-level file access and
// models and traces that use every stored field.
#pragma once
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include "bpm/core/io.hpp"
#include "bpm/build/lattice.hpp"


namespace fs = std::filesystem;

namespace io_test {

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

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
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
inline bpm::Model rich_model() {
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
    m.edit_contacts().push(i, i + 1, 10.0 * i - 55.5, static_cast<std::uint8_t>(i % 2),
                    static_cast<std::uint8_t>(i % 4 == 1));
    if (i + 5 < static_cast<std::uint32_t>(n))
      m.edit_contacts().push(i, i + 5, -1e-3 * i, 0, static_cast<std::uint8_t>((i / 2) % 2));
  }
  m.meta = {{"kind", "test"}, {"width_m", 0.02}, {"nested", {{"list", {1, 2, 3}}, {"s", "x"}}},
            {"rho_continuum_kg_m3", 2500.5}};
  return m;
}

inline void expect_same_model(const bpm::Model& a, const bpm::Model& b) {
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
  const auto& c = a.contacts();
  const auto& d = b.contacts();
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

inline bpm::Traces rich_traces() {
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

}  // namespace io_test
