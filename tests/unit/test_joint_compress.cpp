// Static normal compression of a rough joint in a small BPM (Resende et al.
// 2010, Sect. 3.1, Fig. 9): the closure curve is hyperbolic, i.e. the
// tangent stiffness grows with stress, and joint contacts are created.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "bpm/build/genesis.hpp"
#include "bpm/build/joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "physics_helpers.hpp"

namespace {

bpm::Model small_rock() { return bpm::test::small_bpm(0.04, 0.02, 11); }

bpm::json test_params() {
  return {{"mode", "joint"},
          {"joint", {{"height_fraction", 0.5}, {"band_half_width_m", 0.0},
                     {"wall_gap_m", 1.33e-3}, {"deletion", "nearer"}, {"d_ki", 0.01}, {"d_kf", 1.0},
                     {"d_radius", 0.1}, {"friction", 0.5}}},
          {"compression", {{"stress_min_Pa", 0.5e6}, {"stress_max_Pa", 120e6},
                           {"n_increments", 8}, {"required_Pa", {1e6, 120e6}},
                           {"equilibrium_ratio", 1e-4}, {"required_equilibrium_ratio", 1e-5},
                           {"max_steps_per_increment", 200000},
                           {"damping", 0.7}, {"gauge_half_length_m", 5e-3},
                           {"gauge_band_half_width_m", 1e-3}, {"probe_stress_Pa", 2e5},
                           {"probe_equilibrium_ratio", 1e-6}}}};
}

}  // namespace

TEST(JointCompression, ClosureIsHyperbolicAndContactsGrow) {
  auto m = small_rock();
  const std::string dir = ::testing::TempDir() + "/joint_compress";
  const auto r = bpm::run_joint_compression(m, test_params(), dir);
  const auto& pts = r["points"];
  ASSERT_GE(pts.size(), 9u);
  for (std::size_t k = 1; k < pts.size(); ++k) {
    EXPECT_GT(pts[k]["closure_m"].get<double>(), pts[k - 1]["closure_m"].get<double>())
        << "closure must grow with stress";
    EXPECT_GE(pts[k]["joint_contacts"].get<int>(), pts[k - 1]["joint_contacts"].get<int>() - 1);
  }
  // the criterion: tangent stiffness rises at least tenfold from 1 to
  // 120 MPa (pts[1] is 1 MPa: 0.5 MPa starts the schedule)
  ASSERT_DOUBLE_EQ(pts[1]["stress_Pa"].get<double>(), 1e6);
  const double k_low = pts[1]["tangent_stiffness_Pa_per_m"];
  const double k_high = pts.back()["tangent_stiffness_Pa_per_m"];
  EXPECT_GT(k_high, 10.0 * k_low);
  EXPECT_GT(pts.back()["joint_contacts"].get<int>(), pts.front()["joint_contacts"].get<int>());
  EXPECT_GT(pts.back()["second_branch_contacts"].get<int>(), 0);
  // the wave runs' states: jointed at every point, intact at the required ones only
  EXPECT_TRUE(std::filesystem::exists(dir + "/states/0.5MPa.bin"));
  for (const char* s : {"1MPa", "120MPa"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/states/intact/" + std::string(s) + ".bin")) << s;
  EXPECT_FALSE(std::filesystem::exists(dir + "/states/intact/0.5MPa.bin"));
  // the gauge closure grows too, and its fitted tangent is positive and finite
  for (std::size_t k = 1; k < pts.size(); ++k) {
    EXPECT_GT(pts[k]["closure_gauge_m"].get<double>(), pts[k - 1]["closure_gauge_m"].get<double>());
    const double kf = pts[k]["tangent_stiffness_fit_Pa_per_m"];
    EXPECT_TRUE(std::isfinite(kf) && kf > 0.0) << k;
  }
  EXPECT_GT(r["bandis"]["K_ni_Pa_per_m"].get<double>(), 0.0);
  // K_inc at both required stresses, the stiffer at 120 MPa, and its
  // equilibrium noise (the change when the probe ratio is halved) below 2 %:
  // well below the 10-15 % at which K_inc is compared with the DDT
  // stiffness (measured on this specimen: 4e-6 at 1 MPa, 1.0 % at 120 MPa)
  const auto& inc = r["incremental"];
  ASSERT_EQ(inc.size(), 2u);
  EXPECT_GT(inc[0]["K_inc_Pa_per_m"].get<double>(), 0.0);
  EXPECT_GT(inc[1]["K_inc_Pa_per_m"].get<double>(), inc[0]["K_inc_Pa_per_m"].get<double>());
  for (const auto& q : inc) {
    std::printf("K_inc at %.3g MPa: %.4g GPa/m (halved ratio: %+.2e)\n",
                q["stress_Pa"].get<double>() / 1e6, q["K_inc_Pa_per_m"].get<double>() / 1e9,
                q["noise_change"].get<double>());
    EXPECT_LT(std::abs(q["noise_change"].get<double>()), 0.02);
  }
  // Fig. 8 comes from the law itself: two straight branches that meet at the
  // knee U* (sample 20 of 60, U = 3 U* k / 60). Each branch's line through two
  // of its own samples reaches the knee's force to round-off; a jump at the
  // knee, or a knee elsewhere, misses it by the jump.
  const auto& law = r["law_curve"];
  const auto u = law["normal"]["overlap_m"].get<std::vector<double>>();
  const auto f = law["normal"]["force_N"].get<std::vector<double>>();
  ASSERT_EQ(f.size(), 61u);
  EXPECT_NEAR(u[20], law["u_star_m"].get<double>(), 1e-12 * u[20]);
  auto line = [&](int a, int b, double at) {
    return f[a] + (f[b] - f[a]) / (u[b] - u[a]) * (at - u[a]);
  };
  EXPECT_NEAR(line(17, 19, u[20]), f[20], 1e-9 * f[20]) << "first branch";
  EXPECT_NEAR(line(21, 23, u[20]), f[20], 1e-9 * f[20]) << "second branch";
  EXPECT_GT((f[23] - f[21]) / (u[23] - u[21]), (f[19] - f[17]) / (u[19] - u[17]))
      << "the second branch is the stiffer";
}

// The Bandis fit recovers the hyperbola it is given, from closures measured
// from the first stress, and the local-fit tangent follows its exact
// derivative K_ni / (1 - delta / V_m)^2. The points are log-spaced as the
// paper schedule's (30 from 0.5 to 120 MPa). The cubic in ln sigma over
// seven points leaves a truncation error of the fourth derivative: 2.5e-4
// inside (bound 1e-3), and 1.9 % at the ends, where the window is one-sided
// (bound 3 %). A quadratic over five points would be 1.9 % off inside.
TEST(JointCompression, BandisFitAndLocalTangentOnAnExactHyperbola) {
  const double k_ni = 40e9, v_m = 2e-5;  // Pa/m, m
  auto delta = [&](double s) { return v_m * s / (k_ni * v_m + s); };
  std::vector<double> s, d;
  for (int k = 0; k < 30; ++k) s.push_back(0.5e6 * std::pow(240.0, k / 29.0));
  for (double x : s) d.push_back(delta(x) - delta(s[0]));
  const auto f = bpm::fit_bandis(s, d);
  EXPECT_NEAR(f.K_ni / k_ni, 1.0, 1e-8);
  EXPECT_NEAR(f.V_m / v_m, 1.0, 1e-8);
  const auto t = bpm::local_fit_tangent(s, d);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double exact = k_ni / std::pow(1.0 - delta(s[k]) / v_m, 2);
    const bool inside = k >= 3 && k + 3 < s.size();
    EXPECT_NEAR(t[k] / exact, 1.0, inside ? 1e-3 : 0.03) << s[k];
  }
}

// The required (wave) states, and the first state, from which every closure
// is measured (docs/joint_static.md#the-closures-zero), are relaxed to the
// required ratio; the others stop at the usual one.
TEST(JointCompression, RequiredStatesAndTheClosuresZeroAreRelaxedTighter) {
  auto m = small_rock();
  auto j = test_params()["compression"];
  j["n_increments"] = 2;
  j["required_Pa"] = {1e6};
  // three decades apart, so that a usual state does not pass the tight ratio by chance
  j["equilibrium_ratio"] = 1e-3;
  j["required_equilibrium_ratio"] = 1e-6;
  const auto p = bpm::JointCompressParams::from_json(j);
  EXPECT_TRUE(p.is_required(1e6));
  EXPECT_FALSE(p.is_required(0.5e6));
  const auto pts = bpm::compress_normal(m, p);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_LT(pts[0].relax.ratio, 1e-6);  // 0.5 MPa: the closure's zero
  EXPECT_LT(pts[1].relax.ratio, 1e-6);  // 1 MPa: required
  EXPECT_LT(pts[2].relax.ratio, 1e-3);  // 120 MPa: neither, stops at the usual ratio
  EXPECT_GE(pts[2].relax.ratio, 1e-6);
}

TEST(JointCompression, BadScheduleIsRefused) {
  auto j = test_params()["compression"];
  j["stress_max_Pa"] = 0.1e6;  // below stress_min_Pa
  EXPECT_THROW(bpm::JointCompressParams::from_json(j), bpm::InputError);
  j = test_params()["compression"];
  j["required_equilibrium_ratio"] = 1e-3;  // looser than equilibrium_ratio
  EXPECT_THROW(bpm::JointCompressParams::from_json(j), bpm::InputError);
  // probe_depth_m: 0 (the whole specimen) or at least twice the gauge half-length (5 mm here)
  j = test_params()["compression"];
  j["probe_depth_m"] = 0.0;
  EXPECT_NO_THROW(bpm::JointCompressParams::from_json(j));
  j["probe_depth_m"] = 0.004;
  try {
    bpm::JointCompressParams::from_json(j);
    ADD_FAILURE() << "a probe block cut inside the gauge was accepted";
  } catch (const bpm::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'probe_depth_m' = 0.004"), std::string::npos) << what;
    EXPECT_NE(what.find("0 (the whole specimen) or [0.01, 100]"), std::string::npos) << what;
  }
  auto m = small_rock();
  auto p = test_params();
  p.erase("joint");
  EXPECT_THROW(bpm::run_joint_compression(m, p, ::testing::TempDir()), bpm::InputError);
}
