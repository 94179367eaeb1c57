// Exact check of the joint stiffness measures on a flat joint in the
// hexagonal lattice (kn = 62 GN/m = 2.5 ks, r = 0.665 mm, rho 2977 kg/m^3,
// rows horizontal): every contact across one row gap has the bilinear joint
// law, on its first branch. Closed form (docs/flat_joint.md), infinite lattice:
//   K = K_layer d_ki / (1 - d_ki),  K_layer = (3 kn + ks) / (4 r t).
// The column is 10 balls wide with mirror-plane walls (flat_joint.hpp), an
// exact strip W - 2r wide of that lattice: under the nominal stress F / (W t)
// the static closure gives K_nominal = K (W - 2r) / W; the waves see K.
//
// Wave geometry, from the windows (15 kHz Ricker, c_p = 5815 m/s, K = wZ at
// the peak): each window starts 100 us (1.5/f, the Ricker's lead) before its
// expected peak and lasts 250 us; the pulse is below 1e-7 of its peak 100 us
// after it and the joint's tail (Z / 2K = 5.3 us) is gone long before. Clean
// windows need 2 h_reflected / c and 2 (h_joint - h_input) / c above 250 us:
// reflected section at 0.76 m, joint 135 mm above, transmitted 135 mm above
// the joint; and the top's echo must miss them too, 2 (H - h_transmitted) / c
// above 250 us: H = 1.78 m (1546 rows, 14,700 balls; docs: what the echo
// did at 1.10 m). The law has no tension, so both runs start from the exact
// static state at 1 MPa (install_uniaxial_prestress); the wave adds 0.14 MPa.
//
// Failure checks done (each change made, run, undone):
//   - closed form with kn and ks swapped: K_inc, K_T and K_R all +54.5 %;
//   - ks dropped from the closed form: all +13.3 %; dropped from the joint
//     law instead: K_inc -13.0 %, K_T and K_R -12.0 %;
//   - the wall correction dropped (K_nominal = K): K_inc -10.0 %;
//   - d_ki 2 % high: K_inc +2.2 %, K_T, K_R +2.0 % (4 %: +4.5, +4.0 %): all fail;
//   - plain walls (full-mass, turning) put the waves at -2.7 %, sqrt(2(N-1)/(2N-1)) - 1 of
//     the homogenised column: outside 0.2 % (3 % before let it pass; docs/flat_joint.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bpm/analysis/ddt.hpp"
#include "bpm/build/flat_joint.hpp"
#include "bpm/scenarios/joint_compress.hpp"
#include "bpm/scenarios/joint_dynamic.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/scenarios/wave.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10, kRhoBall = 2977.0;  // m, N/m, kg/m^3
constexpr int kWidthBalls = 10;
constexpr double kRow = 1.7320508075688772 * kR;  // m between row centres
constexpr double kF = 15e3;                       // Hz

double wall_clock() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A height (m) that build_lattice fills with exactly `rows` rows.
double height_for_rows(int rows) { return 2 * kR + (rows - 0.75) * kRow; }

bpm::LatticeParams column(int rows) {
  return {"hexagonal", kWidthBalls * 2 * kR, height_for_rows(rows), kR, kRhoBall,
          {kKn, kKs, 0.5, bpm::test::kUnbreakable, bpm::test::kUnbreakable}, 0.5 * kR};
}

bpm::FlatJointParams joint(double d_ki, double height) {
  return {d_ki, 1.0, 0.05, 1.0, height};  // friction 1: |Fs| / Fn = 0.23 on the first branch
}

double c_p() { return bpm::lattice_cp("hexagonal", kKn, kKs, kRhoBall); }
double rho_continuum() { return kRhoBall * bpm::kPi / (2 * std::sqrt(3.0)); }

// ---- static incremental stiffness -----------------------------------------

// The balls of the rows nearest to joint_y + g and joint_y - g, picked on
// the unloaded column and followed by index.
struct Gauge {
  std::vector<std::uint32_t> upper, lower;
};

Gauge gauge_rows(const bpm::Model& m, double joint_y, double g) {
  auto row_y = [](double y) { return kR + kRow * std::round((y - kR) / kRow); };
  Gauge gauge;
  const auto& p = m.particles;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.y[i] - row_y(joint_y + g)) < 1e-3 * kR) gauge.upper.push_back(i);
    if (std::abs(p.y[i] - row_y(joint_y - g)) < 1e-3 * kR) gauge.lower.push_back(i);
  }
  return gauge;
}

// m, upper row's mean height minus the lower row's
double gauge_length(const bpm::Model& m, const Gauge& gauge) {
  double up = 0, low = 0;
  for (auto i : gauge.upper) up += m.particles.y[i] / gauge.upper.size();
  for (auto i : gauge.lower) low += m.particles.y[i] / gauge.lower.size();
  return up - low;
}

// Gauge lengths after each increment of compress_normal, relaxed to `ratio`.
std::vector<double> relaxed_gauge_lengths(bpm::Model m, const std::vector<double>& stresses,
                                          double ratio, const Gauge& gauge) {
  bpm::JointCompressParams cp;
  cp.stresses = stresses;
  cp.relax.ratio = ratio;
  cp.relax.max_steps = 2000000;
  std::vector<double> out;
  const auto joint_contacts = std::count(m.contacts().law.begin(), m.contacts().law.end(), 1);
  bpm::compress_normal(m, cp, [&](const bpm::Model& mm, const bpm::CompressionPoint& pt, auto&) {
    EXPECT_EQ(pt.joint_contacts, static_cast<std::size_t>(joint_contacts));  // all closed
    EXPECT_EQ(pt.second_branch, 0u);               // and on the first branch
    out.push_back(gauge_length(mm, gauge));
  });
  return out;
}

// The same from the exact static states of install_uniaxial_prestress.
std::vector<double> prestressed_gauge_lengths(const bpm::Model& m,
                                              const std::vector<double>& stresses,
                                              const Gauge& gauge) {
  std::vector<double> out;
  for (double s : stresses) {
    bpm::Model loaded = m;
    bpm::install_uniaxial_prestress(loaded, s);
    out.push_back(gauge_length(loaded, gauge));
  }
  return out;
}

// K_inc = 2 dsigma / (closure(+) - closure(-)), closure = intact gauge -
// jointed gauge, at the stresses {sigma - dsigma, sigma, sigma + dsigma}.
double incremental_stiffness(const std::vector<double>& jointed,
                             const std::vector<double>& intact, double dsigma) {
  return 2 * dsigma / ((intact[2] - jointed[2]) - (intact[0] - jointed[0]));
}

// 40 rows (46 mm), the joint in the middle, gauge rows 8.5 rows (9.8 mm)
// either side. All contacts stay linear (joint overlap at 1.25 MPa: 5e-3 of
// d_radius r; asserted: no second-branch contact, all 18 joint contacts
// closed) and the column's static state is affine (docs/flat_joint.md), so
// K_nominal is exact to first order in the strain. Tolerance 2 %, the
// required bound; the budget it has to hold is the equilibrium noise (a
// half-as-tight relaxation moves K_inc by 2e-5, asserted below 1e-3) and
// the second-order effect of the load (the loaded joint contacts turn and
// carry a geometric stiffness: -5e-5 at 1 MPa, docs/flat_joint.md). The
// code achieves -6e-5.
TEST(FlatJoint, StaticIncrementalStiffnessMatchesClosedForm) {
  bpm::test::SingleThread one_thread;
  const double t0 = wall_clock();
  const auto lp = column(40);
  bpm::FlatJoint fj;
  const auto jointed = bpm::build_flat_joint_lattice(lp, joint(0.1, 0.5 * lp.height), &fj);
  const auto intact = bpm::build_mirror_column(lp);
  EXPECT_EQ(fj.contacts, 2u * (kWidthBalls - 1));
  EXPECT_EQ(fj.long_row_balls, static_cast<std::size_t>(kWidthBalls));
  const double sigma = 1e6, dsigma = 0.25e6;  // Pa
  const std::vector<double> schedule = {sigma - dsigma, sigma, sigma + dsigma};
  const Gauge gauge = gauge_rows(intact, fj.joint_height, 8.5 * kRow);
  auto relaxed_K = [&](double ratio) {
    return incremental_stiffness(relaxed_gauge_lengths(jointed, schedule, ratio, gauge),
                                 relaxed_gauge_lengths(intact, schedule, ratio, gauge), dsigma);
  };
  const double K = relaxed_K(1e-6), K_half = relaxed_K(0.5e-6);
  // the wave test's start states, checked against the relaxation
  const double K_exact =
      incremental_stiffness(prestressed_gauge_lengths(jointed, schedule, gauge),
                            prestressed_gauge_lengths(intact, schedule, gauge), dsigma);
  std::printf("flat joint static: K_nominal = %.6g Pa/m (K = %.6g), K_inc = %.6g (%+.4f %%), "
              "at half the ratio %+.4f %%, from the exact static states %+.4f %%; %.1f s\n",
              fj.K_nominal, fj.K, K, 100 * (K / fj.K_nominal - 1),
              100 * (K_half / fj.K_nominal - 1), 100 * (K_exact / fj.K_nominal - 1),
              wall_clock() - t0);
  EXPECT_EQ(gauge.upper.size() + gauge.lower.size(), 2u * kWidthBalls - 1);  // two rows
  // Budget: relaxation noise (2e-5 on halving the ratio) on what the exact states leave
  // (7.4e-5): 3e-4 on K, 1e-4 between states. Measured: -5.8e-5, -4.0e-5 at half ratio.
  EXPECT_NEAR(K / fj.K_nominal, 1.0, 3e-4);
  EXPECT_NEAR(K_half / K, 1.0, 1e-4);   // equilibrium noise well below the closure step
  EXPECT_NEAR(K_exact / K, 1.0, 1e-4);  // install_uniaxial_prestress is that equilibrium
}

// ---- waves across the joint ----------------------------------------------

constexpr int kWaveRows = 1546;                      // 1.78 m
constexpr double kReflected = 0.76, kOffset = 0.135;  // m
constexpr double kPre = 100e-6, kWindow = 250e-6;     // s
constexpr double kPrestress = 1e6;                    // Pa

bpm::JointInjectParams injection(double chain_fraction, double transmitted_height) {
  bpm::JointInjectParams p{};
  p.stress = kPrestress;
  p.frequency = kF;
  p.amplitude = 8.8e-3;  // m/s, 0.14 MPa
  p.shift_periods = 1.5;
  p.dt = 5e-8;
  // the transmitted window's end, 20 us spare
  p.duration = 1.5 / kF + transmitted_height / c_p() - kPre + kWindow + 20e-6;
  p.probes_per_section = 5;
  // the top strip's dashpots act over W, the lattice's chains over W - 2r
  p.absorb_cp = c_p() * chain_fraction;
  p.absorb_cs = bpm::lattice_cs("hexagonal", kKn, kKs, kRhoBall) * chain_fraction;
  p.record_every = 10;
  p.snapshot_half_band = 0.0;
  // the state is the exact static one: no settling, only a check that
  // 200 undamped steps leave it still (RMS below 1e-4 of the amplitude)
  p.transition = {1.0, 1, 0, 0.7, 0, 200, 1e-4, 1};
  return p;
}

struct Sections {
  bpm::ProbePositions probes;
  std::vector<double> heights;  // m, the probes' mean height in the unloaded column
};

Sections sections(const bpm::Model& unloaded, double joint_height, int per_section) {
  Sections s;
  s.probes.heights = {6e-3, joint_height - kOffset, joint_height + kOffset};
  const auto& p = unloaded.particles;
  for (const auto& row : bpm::choose_probes(unloaded, s.probes.heights, per_section).balls) {
    s.probes.x.emplace_back(), s.probes.y.emplace_back(), s.probes.ids.emplace_back();
    double sum = 0;
    for (auto i : row) {
      s.probes.x.back().push_back(p.x[i]), s.probes.y.back().push_back(p.y[i]);
      s.probes.ids.back().push_back(p.id[i]);
      sum += p.y[i] - bpm::bounding_box(p).ymin;
    }
    s.heights.push_back(sum / row.size());
  }
  return s;
}

struct WaveRun {
  bpm::Traces traces;
  double start_rms = 0;       // m/s, RMS ball speed after 200 still steps
  double joint_overlap = 0;   // 1, largest joint overlap over d_radius r, prestressed
};

WaveRun waves_from_prestressed(bpm::Model m, const bpm::JointInjectParams& p, const Sections& s) {
  WaveRun run;
  run.joint_overlap = bpm::install_uniaxial_prestress(m, kPrestress).max_joint_overlap_ratio;
  auto r = bpm::run_joint_inject(m, p, s.probes, s.heights, {}, false);
  run.start_rms = r.transition.rms_velocity;
  run.traces = std::move(r.traces);
  return run;
}

double max_energy_norm_error(const bpm::json& r) {
  const auto T = r["T_ratio_reference"].get<std::vector<double>>();
  const auto R = r["R_ratio_reference"].get<std::vector<double>>();
  double worst = 0;
  for (std::size_t k = 0; k < T.size(); ++k)
    worst = std::max(worst, std::abs(std::hypot(T[k], R[k]) - 1));
  return worst;
}

// K = wZ at the 15 kHz peak (d_ki = 0.0183), x = wZ/2K = 0.5: |T| = 0.894,
// |R| = 0.447; a 3 % error in K moves |T| by 0.6 % (d ln|T|/d ln K =
// x^2/(1+x^2)) and |R| by 2.4 % (1/(1+x^2)). Tolerances 3 % on K_T and K_R
// and 1 % on sqrt(R^2+T^2) - 1 per bin, as required; their budget: the
// chain's discreteness (the exact chain is the DDT with K cos(qa/2), 1 - 2e-4
// at the band's top), the 1 MPa prestress (turned, loaded joint contacts:
// -2.7e-4, docs), the time step and the window cuts (below 1e-7). Achieved:
// K_T -0.04 %, K_R -0.04 %, energy 4e-6 (printed).
TEST(FlatJoint, DdtFitRecoversClosedFormAcrossTheJoint) {
  bpm::test::SingleThread one_thread;
  const double t0 = wall_clock();
  const auto lp = column(kWaveRows);
  const double Z = rho_continuum() * c_p(), omega = 2 * bpm::kPi * kF;
  const double K_layer = bpm::hexagonal_layer_stiffness(kKn, kKs, kR);
  const double d_ki = omega * Z / (K_layer + omega * Z);  // K = K_layer d/(1-d) = wZ
  bpm::FlatJoint fj;
  const auto jointed = bpm::build_flat_joint_lattice(lp, joint(d_ki, kReflected + kOffset), &fj);
  const auto intact = bpm::build_mirror_column(lp);
  const Sections s = sections(intact, fj.joint_height, 5);
  const auto p = injection(fj.chain_width_fraction, s.heights[2]);
  const WaveRun ref = waves_from_prestressed(intact, p, s);
  const WaveRun run = waves_from_prestressed(jointed, p, s);
  const bpm::JointWaveParams xp{0, 1, 2, fj.joint_height, c_p(), kPre, kWindow, 0.05, 4, 100e3};
  const auto waves = bpm::extract_joint_waves(run.traces, ref.traces, xp);
  const auto r = bpm::ddt::analyse(bpm::joint_waves_from_json(bpm::to_json(waves)),
                                   {rho_continuum(), c_p(), 0.1});
  const double KT = r["fit_T_reference"]["K_Pa_per_m"], KR = r["fit_R_reference"]["K_Pa_per_m"];
  const double energy = max_energy_norm_error(r);
  std::printf("flat joint waves: K = %.5g Pa/m (K/wZ = %.3f, d_ki = %.5f), K_T = %.5g (%+.3f %%), "
              "K_R = %.5g (%+.3f %%), max |sqrt(R^2+T^2) - 1| = %.2e over %.0f-%.0f Hz; "
              "start RMS %.1e / %.1e m/s, joint overlap %.3f of d_radius r; %.1f s\n",
              fj.K, fj.K / (omega * Z), d_ki, KT, 100 * (KT / fj.K - 1), KR, 100 * (KR / fj.K - 1),
              energy, r["band"]["f_lo_Hz"].get<double>(), r["band"]["f_hi_Hz"].get<double>(),
              run.start_rms, ref.start_rms, run.joint_overlap, wall_clock() - t0);
  for (const char* w : {"input_s", "reflected_s", "transmitted_s"})
    EXPECT_GE(waves.diagnostics["window_margin_s"][w].get<double>(), 0.0) << w;
  EXPECT_TRUE(waves.diagnostics["warnings"].empty());
  EXPECT_TRUE(waves.diagnostics["notes"].empty());  // no top echo in the transmitted window
  // first branch: the wave (0.14 MPa, < 0.3 with the reflection) adds < 30 % to 1 MPa
  EXPECT_LT(1.3 * run.joint_overlap, 1.0);
  // Budget: dispersion K cos(qa/2) > 0.9996 K (0.04 %) and the windows (a lossless joint:
  // a few 1e-6 on the energy): 0.2 %, 2e-5. Measured: -0.041 %, -0.037 %, 4.0e-6.
  EXPECT_NEAR(KT / fj.K, 1.0, 2e-3);
  EXPECT_NEAR(KR / fj.K, 1.0, 2e-3);
  EXPECT_LT(energy, 2e-5);
}

}  // namespace
