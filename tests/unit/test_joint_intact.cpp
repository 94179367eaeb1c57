// One intact run shared by several joints (bpm/scenarios/joint_intact.hpp,
// docs/roughness_study.md#one-intact-run): a joint compressed against an
// intact reference read from a file reports the same bytes as when it
// compresses the intact copy itself, and a reference made from another
// specimen or schedule is refused, naming what differs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bpm/scenarios/joint_compress.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::Model rock(int seed = 11) { return bpm::test::small_bpm(0.03, 0.02, seed); }

bpm::json params(int n_increments, bpm::json profile = nullptr) {
  bpm::json cut = {{"height_fraction", 0.5}, {"band_half_width_m", 0.0}, {"wall_gap_m", 1.33e-3},
                   {"deletion", "nearer"}, {"d_ki", 0.01}, {"d_kf", 1.0}, {"d_radius", 0.1},
                   {"friction", 0.5}};
  if (!profile.is_null()) cut["profile"] = profile;
  return {{"mode", "joint"},
          {"joint", cut},
          {"compression", {{"stress_min_Pa", 1e6}, {"stress_max_Pa", 40e6},
                           {"n_increments", n_increments}, {"required_Pa", {5e6}},
                           {"equilibrium_ratio", 1e-4}, {"max_steps_per_increment", 200000},
                           {"damping", 0.7}, {"gauge_half_length_m", 5e-3},
                           {"gauge_band_half_width_m", 1e-3}, {"probe_stress_Pa", 2e5},
                           {"probe_equilibrium_ratio", 1e-5}}}};
}

std::string dir(const char* name) { return ::testing::TempDir() + "/joint_intact_" + name; }

const bpm::json kSines = {{"kind", "sines"}, {"wavelengths_m", {0.03}}, {"amplitudes_m", {5e-4}}, {"phases_rad", {0.0}}};

}  // namespace

TEST(JointIntact, ReadReferenceGivesTheSameReportAsTheIntactRun) {
  auto a = rock(), b = rock();
  const auto own = bpm::run_joint_compression(a, params(4), dir("own"));
  ASSERT_TRUE(std::filesystem::exists(dir("own") + "/intact.json"));
  const auto shared = bpm::run_joint_compression(b, params(4), dir("shared"), dir("own"));
  EXPECT_EQ(own.dump(), shared.dump());
  // the intact states stay with the run that made them
  EXPECT_FALSE(std::filesystem::exists(dir("shared") + "/states/intact/5MPa.bin"));
  EXPECT_FALSE(std::filesystem::exists(dir("shared") + "/intact.json"));
}

TEST(JointIntact, AnotherJointOfTheSameSpecimenUsesTheReference) {
  auto a = rock(), b = rock();
  const auto flat = bpm::run_joint_compression(a, params(4), dir("flat"));
  const auto rough = bpm::run_joint_compression(b, params(4, kSines), dir("rough"), dir("flat"));
  // the same intact run under both: the intact shortening of the probes is shared
  EXPECT_EQ(flat["incremental"][0]["intact_step_m"], rough["incremental"][0]["intact_step_m"]);
  EXPECT_NE(flat["points"].back()["closure_gauge_m"], rough["points"].back()["closure_gauge_m"]);
}

TEST(JointIntact, ReferenceOfAnotherScheduleOrSpecimenIsRefused) {
  auto a = rock();
  bpm::run_joint_compression(a, params(4), dir("ref"));
  auto b = rock();
  std::filesystem::remove_all(dir("other_schedule"));  // TempDir outlives a run
  try {
    bpm::run_joint_compression(b, params(5), dir("other_schedule"), dir("ref"));
    FAIL() << "a reference of another schedule was accepted";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stresses_Pa"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("intact.json"), std::string::npos) << e.what();
  }
  // a refusal writes nothing: no jointed state, no state folder
  EXPECT_FALSE(std::filesystem::exists(dir("other_schedule"))) << "partial output left behind";
  // relaxed another way: the intact path differs too
  auto damped = params(4);
  damped["compression"]["damping"] = 0.5;
  auto d = rock();
  try {
    bpm::run_joint_compression(d, damped, dir("other_damping"), dir("ref"));
    FAIL() << "a reference relaxed with another damping was accepted";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damping"), std::string::npos) << e.what();
  }
  // a file that is not one compress wrote is refused, naming it
  std::filesystem::create_directories(dir("broken"));
  {
    std::ofstream f(dir("broken") + "/intact.json");
    f << R"({"conditions": {}, "points": [{"stress_Pa": 1}], "probes": []})";
  }
  auto e = rock();
  try {
    bpm::run_joint_compression(e, params(4), dir("from_broken"), dir("broken"));
    FAIL() << "a broken intact.json was accepted";
  } catch (const bpm::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("broken/intact.json"), std::string::npos) << err.what();
  }
  auto c = rock(12);
  EXPECT_THROW(bpm::run_joint_compression(c, params(4), dir("other_rock"), dir("ref")),
               bpm::InputError);
}
