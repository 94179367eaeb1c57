// Golden force tables of the contact laws: one generic driver over every
// tests/golden/<law>.json. The tables are written by tests/golden/make_golden.py
// from the formulas in the header comments of bpm/laws/<law>.hpp, independently of
// the C++ code. Both sides evaluate the same formulas in IEEE double, only
// sometimes associated differently (e.g. kn*(d_ki*U* + d_kf*(U-U*)) against
// d_ki*kn*U* + d_kf*kn*(U-U*)), so a relative tolerance of 1e-12 (some
// thousand ulp) is ample: any difference of substance is many orders larger.
#include <gtest/gtest.h>

#include <vector>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "bpm/core/laws.hpp"

namespace fs = std::filesystem;

namespace {

// Budget (see the top): the same formulas, associated differently, a few ulp
// of ~1e-16 each; 1e-12 fails any change of substance in the law.
constexpr double kRelTol = 1e-12;

std::vector<fs::path> golden_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(BPM_GOLDEN_DIR))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bpm::json read(const fs::path& p) {
  std::ifstream in(p);
  return bpm::json::parse(in);
}

// |a - b| <= tol * max(|a|, |b|): an expected zero must come out exactly zero.
::testing::AssertionResult close(double expected, double actual) {
  const double scale = std::max(std::abs(expected), std::abs(actual));
  if (std::abs(expected - actual) <= kRelTol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "expected " << expected << ", got " << actual << " (relative difference "
         << std::abs(expected - actual) / scale << ")";
}

// A case's geometry and history; the keys after bonded_in are read only by
// laws that carry a bond, and are absent (zero) in the other tables.
std::pair<bpm::ContactGeometry, bpm::ContactHistory> inputs_of(const bpm::json& c) {
  bpm::ContactGeometry g{c.at("overlap_m"), c.at("r_min_m"), c.at("shear_rate_m_s"), c.at("dt_s")};
  g.normal_rate = c.value("normal_rate_m_s", 0.0);
  g.rotation_rate = c.value("rotation_rate_rad_s", 0.0);
  bpm::ContactHistory h{c.at("shear_force_in_N"), c.at("bonded_in")};
  if (c.contains("bond_in"))
    for (int s = 0; s < bpm::kBondSlots; ++s) h.bond[s] = c.at("bond_in").at(s);
  return {g, h};
}

}  // namespace

TEST(GoldenLaws, EveryLawInTheTableHasAGoldenFile) {
  std::set<std::string> files;
  for (const auto& p : golden_files()) files.insert(p.stem().string());
  for (const char* name : bpm::law_names())
    EXPECT_TRUE(files.count(name)) << "no golden table " << BPM_GOLDEN_DIR << "/"
                                         << name << ".json";
}

TEST(GoldenLaws, ForcesMatchTheTables) {
  const auto files = golden_files();
  ASSERT_GE(files.size(), bpm::kLawCount);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto table = read(path);
    const std::string name = table.at("law");
    EXPECT_EQ(name, path.stem().string()) << "a table is named after its law";
    const bpm::ContactLaw law = bpm::make_law(name, table.at("params"));
    EXPECT_EQ(bpm::law_name(law), name);
    const auto& cases = table.at("cases");
    ASSERT_GE(cases.size(), 10u);
    for (const auto& c : cases) {
      SCOPED_TRACE(c.value("what", std::string("?")));
      const auto [g, h] = inputs_of(c);
      const auto r = std::visit([&](const auto& l) { return l.force(g, h); }, law);
      EXPECT_TRUE(close(c.at("normal_force_N"), r.normal_force)) << "normal force";
      EXPECT_TRUE(close(c.at("shear_force_N"), r.next.shear_force)) << "shear force";
      EXPECT_EQ(c.at("bonded").get<bool>(), r.next.bonded) << "bond state";
      // the further outputs of laws that carry a bond (bpm/laws/contact.hpp)
      const double applied = c.value("applied_shear_force_N", double(c.at("shear_force_N")));
      EXPECT_TRUE(close(applied, r.shear_force)) << "applied shear force";
      EXPECT_TRUE(close(c.value("moment_N_m", 0.0), r.moment)) << "moment";
      if (c.contains("bond"))
        for (int s = 0; s < bpm::kBondSlots; ++s)
          EXPECT_TRUE(close(c.at("bond").at(s), r.next.bond[s])) << "bond slot " << s;
      if (c.contains("stored_energy_J"))
        EXPECT_TRUE(close(c.at("stored_energy_J"), bpm::law_stored_energy(law, g, r.next)))
            << "stored energy";
    }
    // a table that names its regimes must have a case in each
    for (const auto& regime : table.value("regimes", bpm::json::array())) {
      bool found = false;
      for (const auto& c : cases) found = found || c.value("regime", std::string()) == regime;
      EXPECT_TRUE(found) << "no case in regime " << regime;
    }
  }
}

// The step loop evaluates the linear law on eight contacts at once
// (bpm::Lanes). The same template must give, lane by lane, the table's
// values and exactly the scalar result: both run the same IEEE operations.
TEST(GoldenLaws, LinearLawOnEightLanesMatchesTheTableAndTheScalarLaw) {
  const auto table = read(fs::path(BPM_GOLDEN_DIR) / "linear_bonded.json");
  const auto law = std::get<bpm::LinearBondedLaw>(bpm::make_law("linear_bonded", table.at("params")));
  const auto& cases = table.at("cases");
  const double dt = cases.at(0).at("dt_s");
  for (std::size_t first = 0; first < cases.size(); first += bpm::kLanes) {
    bpm::ContactGeometryT<bpm::Lanes> g{{}, {}, {}, dt};
    bpm::ContactHistoryT<bpm::Lanes, bpm::LaneMask> h{};
    std::size_t index[bpm::kLanes];
    for (int l = 0; l < bpm::kLanes; ++l) {  // the last group wraps around to the first cases
      index[l] = (first + l) % cases.size();
      const auto& c = cases.at(index[l]);
      ASSERT_EQ(double(c.at("dt_s")), dt) << "the lanes share one dt";
      g.overlap[l] = c.at("overlap_m");
      g.r_min[l] = c.at("r_min_m");
      g.shear_rate[l] = c.at("shear_rate_m_s");
      h.shear_force[l] = c.at("shear_force_in_N");
      h.bonded[l] = c.at("bonded_in").get<bool>() ? -1 : 0;
    }
    const auto r = law.force(g, h);
    for (int l = 0; l < bpm::kLanes; ++l) {
      const auto& c = cases.at(index[l]);
      SCOPED_TRACE(c.value("what", std::string("?")));
      const auto one = law.force(bpm::ContactGeometry{g.overlap[l], g.r_min[l], g.shear_rate[l], dt},
                                 bpm::ContactHistory{h.shear_force[l], h.bonded[l] != 0});
      EXPECT_TRUE(close(c.at("normal_force_N"), r.normal_force[l])) << "normal force";
      EXPECT_TRUE(close(c.at("shear_force_N"), r.next.shear_force[l])) << "shear force";
      EXPECT_EQ(c.at("bonded").get<bool>(), r.next.bonded[l] != 0) << "bond state";
      EXPECT_EQ(one.normal_force, r.normal_force[l]) << "scalar and lane results differ";
      EXPECT_EQ(one.next.shear_force, r.next.shear_force[l]) << "scalar and lane results differ";
    }
  }
}

// The tables must cover what the laws are about; this guards against a
// regenerated table silently losing its interesting cases.
TEST(GoldenLaws, TablesCoverEveryRegime) {
  {
    const auto t = read(fs::path(BPM_GOLDEN_DIR) / "linear_bonded.json");
    const auto& p = t.at("params");
    const double mu = p.at("friction"), sn = p.at("bond_normal_strength_N");
    int compression = 0, tension_bonded = 0, gap_unbonded = 0, coulomb = 0, break_tension = 0,
        break_shear = 0;
    for (const auto& c : t.at("cases")) {
      const double u = c.at("overlap_m"), fn = c.at("normal_force_N"), fs = c.at("shear_force_N");
      const bool in = c.at("bonded_in"), out = c.at("bonded");
      compression += u > 0.0 && fn > 0.0;
      tension_bonded += u < 0.0 && in && out && fn < 0.0;
      gap_unbonded += u < 0.0 && !in && fn == 0.0;
      coulomb += !out && fn > 0.0 && std::abs(fs) == mu * fn;
      break_tension += in && !out && u < 0.0 && -double(p.at("kn_N_per_m")) * u > sn;
      break_shear += in && !out && u > 0.0;
    }
    EXPECT_GT(compression, 0);
    EXPECT_GT(tension_bonded, 0);
    EXPECT_GT(gap_unbonded, 0);
    EXPECT_GT(coulomb, 1);
    EXPECT_GT(break_tension, 0);
    EXPECT_GT(break_shear, 0);
  }
  {
    const auto t = read(fs::path(BPM_GOLDEN_DIR) / "joint_bilinear.json");
    const auto& p = t.at("params");
    const double mu = p.at("friction"), d_radius = p.at("d_radius");
    int gap = 0, first = 0, at_switch = 0, second = 0, sliding_first = 0, sliding_second = 0;
    for (const auto& c : t.at("cases")) {
      const double u = c.at("overlap_m"), us = d_radius * double(c.at("r_min_m"));
      const double fn = c.at("normal_force_N"), fs = c.at("shear_force_N");
      gap += u <= 0.0 && fn == 0.0;
      first += u > 0.0 && u < us;
      at_switch += u == us;
      second += u > us;
      sliding_first += u > 0.0 && u <= us && fn > 0.0 && std::abs(fs) == mu * fn;
      sliding_second += u > us && std::abs(fs) == mu * fn;
    }
    EXPECT_GT(gap, 0);
    EXPECT_GT(first, 0);
    EXPECT_GT(at_switch, 0);
    EXPECT_GT(second, 0);
    EXPECT_GT(sliding_first, 0);
    EXPECT_GT(sliding_second, 0);
  }
  {  // the parallel bond: each regime told from a case's inputs and outputs, not its label
    const auto t = read(fs::path(BPM_GOLDEN_DIR) / "parallel_bond.json");
    const auto& p = t.at("params");
    const double kn = p.at("kn_N_per_m"), mu = p.at("friction");
    const double bkn = p.at("bond_kn_Pa_per_m"), bks = p.at("bond_ks_Pa_per_m");
    const double sc = p.at("bond_tensile_strength_Pa"), tc = p.at("bond_shear_strength_Pa");
    int contact = 0, compression = 0, tension = 0, bending = 0, slip = 0, stays_broken = 0;
    int break_tension = 0, break_bending = 0, break_shear = 0;
    for (const auto& c : t.at("cases")) {
      const double u = c.at("overlap_m"), dt = c.at("dt_s"), r = c.at("r_min_m");
      const double rb = double(p.at("bond_radius_multiplier")) * r;
      const double area = 2.0 * rb, inertia = 2.0 / 3.0 * rb * rb * rb;  // per metre of thickness
      const bool in = c.at("bonded_in"), out = c.at("bonded");
      const auto bond_in = c.value("bond_in", std::vector<double>{0.0, 0.0, 0.0});
      const auto bond = c.at("bond").get<std::vector<double>>();
      // the bond's forces after this step's increments, before any break (the header's formulas)
      const double fn_b = bond_in[0] + bkn * area * c.value("normal_rate_m_s", 0.0) * dt;
      const double fs_b = bond_in[1] + bks * area * double(c.at("shear_rate_m_s")) * dt;
      const double m_b = bond_in[2] - bkn * inertia * c.value("rotation_rate_rad_s", 0.0) * dt;
      const double sigma = -fn_b / area + std::abs(m_b) * rb / inertia;
      const double tau = std::abs(fs_b) / area;
      EXPECT_FALSE(!in && out) << c.value("what", std::string()) << ": a bond formed";
      contact += !in && u > 0.0 && double(c.at("normal_force_N")) == kn * u;
      stays_broken += !in && !out && c.contains("normal_rate_m_s");
      compression += out && bond[0] > 0.0;
      tension += out && bond[0] < 0.0;
      bending += out && bond[2] != 0.0;
      slip += out && u > 0.0 && std::abs(double(c.at("shear_force_N"))) == mu * kn * u;
      const bool broke = in && !out;
      break_shear += broke && tau >= tc;
      break_tension += broke && tau < tc && sigma >= sc && m_b == 0.0;
      break_bending += broke && tau < tc && sigma >= sc && m_b != 0.0;
    }
    for (int n : {contact, compression, tension, bending, slip, stays_broken, break_tension,
                  break_bending, break_shear})
      EXPECT_GT(n, 0);
  }
}

// Fig. 8: the bilinear normal force is continuous at U* = d_radius * r_min.
TEST(GoldenLaws, JointLawIsContinuousAtTheSwitchPoint) {
  const auto t = read(fs::path(BPM_GOLDEN_DIR) / "joint_bilinear.json");
  const auto law = bpm::make_law("joint_bilinear", t.at("params"));
  const auto& jl = std::get<bpm::JointBilinearLaw>(law);
  const double r_min = 6.65e-4, us = jl.p.d_radius * r_min;
  auto fn = [&](double u) { return jl.force({u, r_min, 0.0, 5e-8}, {0.0, false}).normal_force; };
  const double below = fn(std::nextafter(us, 0.0)), at = fn(us), above = fn(std::nextafter(us, 1.0));
  EXPECT_LE(below, at);
  EXPECT_LE(at, above);
  EXPECT_NEAR(above, at, 1e-12 * at);
  EXPECT_NEAR(below, at, 1e-12 * at);
  EXPECT_FALSE(jl.second_branch({us, r_min, 0.0, 5e-8}));
  EXPECT_TRUE(jl.second_branch({std::nextafter(us, 1.0), r_min, 0.0, 5e-8}));
}

// The tables on disk are what make_golden.py writes now.
TEST(GoldenLaws, TablesAreUpToDateWithTheGenerator) {
  if (std::system("python3 -c 'pass' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  const std::string cmd =
      std::string("python3 '") + BPM_GOLDEN_DIR + "/make_golden.py' --check";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
