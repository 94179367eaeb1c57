#include "bpm/scenarios/wave.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bpm/scenarios/wave_record.hpp"

namespace bpm {

double Ricker::operator()(double t) const {
  const double a = kPi * frequency * (t - shift);
  return amplitude * (1.0 - 2.0 * a * a) * std::exp(-a * a);
}

WaveTestParams WaveTestParams::from_json(const json& j) {
  reject_unknown_keys(j, {"frequency_Hz", "amplitude_m_s", "shift_periods", "dt_s", "duration_s",
                          "sections_m", "probes_per_section", "absorb_cp_m_s", "absorb_cs_m_s",
                          "record_every", "polarization"},
                      "dynamic-inject");
  WaveTestParams w;
  read_wave_run_keys(j, w);
  w.sections = require_number_list(j, "sections_m", 0.0, 100.0);
  // two sections at one height have no travel time between them: speeds of 0 / 0
  for (std::size_t k = 1; k < w.sections.size(); ++k)
    if (!(w.sections[k] > w.sections[k - 1]))
      throw ParamError("parameter 'sections_m' must increase: entry " + std::to_string(k) + " = " +
                       exact_number_text(w.sections[k]) + " m is not above the one before");
  w.polarization = polarization_from_json(j);
  return w;
}

Polarization polarization_from_json(const json& j) {
  if (!j.contains("polarization")) return Polarization::P;
  const std::string pol = require_string(j, "polarization");
  if (pol != "P" && pol != "S")
    throw ParamError("parameter 'polarization' = \"" + pol + "\" is not one of P, S");
  return pol == "S" ? Polarization::S : Polarization::P;
}

Probes choose_probes(const Model& m, const std::vector<double>& heights, int per_section) {
  const auto& p = m.particles;
  const Box b = bounding_box(p);
  Probes pr;
  pr.heights = heights;
  for (double h : heights) {
    if (h > b.height())
      throw ParamError("parameter 'sections_m[" + std::to_string(pr.balls.size()) + "]' = " +
                       exact_number_text(h) + " m lies above the specimen: allowed [0, " +
                       exact_number_text(b.height()) + "] m, the height of its ball centres");
    std::vector<std::uint32_t> row;
    for (int k = 0; k < per_section; ++k) {
      const double tx = b.xmin + b.width() * (k + 0.5) / per_section, ty = b.ymin + h;
      std::uint32_t best = 0;
      double best_d = kInf;
      for (std::uint32_t i = 0; i < p.size(); ++i) {
        const double d = std::hypot(p.x[i] - tx, p.y[i] - ty);
        if (d < best_d) { best_d = d; best = i; }
      }
      row.push_back(best);
    }
    // sections closer than a ball pick the same balls: their delay would be 0
    if (!pr.balls.empty() && row == pr.balls.back())
      throw ParamError("sections at " + number_text(pr.heights[pr.balls.size() - 1]) + " and " +
                       number_text(h) + " m pick the same probe balls: space 'sections_m' by "
                       "more than a ball diameter");
    pr.balls.push_back(row);
  }
  return pr;
}

void check_shear_wave(const Model& m, double absorb_cs) {
  if (law_stiffness(m.laws.at(0), m.mean_radius()).shear <= 0.0)
    throw ParamError("parameter 'polarization' = \"S\" needs shear stiffness, but the rock's "
                     "ks_N_per_m is 0: a packing without shear springs carries no S wave (use \"P\")");
  if (absorb_cs <= 0.0)
    throw ParamError("parameter 'absorb_cs_m_s' = 0 leaves out the top's shear dashpot, which "
                     "'polarization' = \"S\" needs: set it to the packing's c_s (> 0)");
}

std::vector<BoundaryCondition> wave_test_boundaries(const Model& m, const WaveTestParams& w) {
  const bool shear = w.polarization == Polarization::S;
  if (shear) check_shear_wave(m, w.absorb_cs);
  const Box b = bounding_box(m.particles);
  const double rho = m.meta.at("rho_continuum_kg_m3").get<double>();
  const Ricker pulse{w.frequency, w.amplitude, w.shift_periods / w.frequency};
  // The source row is a rigid platen (no rotation), moved along the wave's
  // motion and held across it: a plane wave has no motion across it, and a
  // free platen would radiate the other wave (docs/periodic_boundaries.md#s-waves).
  BoundaryCondition bottom;
  bottom.group = "bottom";
  bottom.fixed = (shear ? kDofY : kDofX) | kDofRot;
  (shear ? bottom.velocity_x : bottom.velocity_y) = pulse;
  BoundaryCondition top;
  top.group = "top";
  top.absorbing = Absorbing{1, rho, w.absorb_cp, w.absorb_cs};
  // the top row spans one period of a periodic model (Eq. 5: l_bound)
  top.bf_depth = strip_bf_depth(m, "top", m.periodic_x.on() ? m.periodic_x.width : b.width());
  if (m.periodic_x.on()) return {bottom, top};
  BoundaryCondition left, right;
  left.group = "left";
  right.group = "right";
  left.fixed = right.fixed = shear ? kDofY : kDofX;
  return {bottom, top, left, right};
}

namespace {

// A wave test starts from rest, or its probes record their own drift as the
// wave. Nothing can reach a section before the fastest signal of the
// assembly: a straight chain of touching disks carries one at
// 2 sqrt(kn / (pi rho_ball)), which is at most 1.5 c_p in the paper's packings
// (the rectangular lattice's c_p itself; 1.44 c_p in the BPM). So until
//   t_k = (h_k - h_0) / (2 c_p)
// every probe of section k must be still: moving faster than kQuietFraction
// of the pulse amplitude there stops the run (a packing relaxed too loosely
// drifts at up to a third of the amplitude; configs: equilibrium_ratio).
constexpr double kQuietFraction = 0.01;

struct StillnessCheck {
  std::vector<double> until;  // s, t_k per section
  double limit;               // m/s
  double largest = 0.0;       // m/s, fastest probe before its t_k

  StillnessCheck(const Probes& probes, const WaveTestParams& w)
      : limit(kQuietFraction * w.amplitude) {
    for (double h : probes.heights)
      until.push_back((h - probes.heights.front()) / (2.0 * w.absorb_cp));
  }
  void check(const Model& m, const Probes& probes, double t) {
    const auto& p = m.particles;
    for (std::size_t k = 0; k < probes.balls.size(); ++k) {
      if (t >= until[k]) continue;
      for (auto i : probes.balls[k]) {
        const double v = std::hypot(p.vx[i], p.vy[i]);
        largest = std::max(largest, v);
        if (v > limit) {
          std::ostringstream msg;
          msg << "the state is not at rest: probe ball " << p.id[i] << " of section " << k
              << " moves at " << v << " m/s (more than " << 100.0 * kQuietFraction
              << " % of the pulse amplitude) at t = " << t << " s, before any wave can reach it"
              << " (t < " << until[k] << " s); relax the packing to a lower equilibrium_ratio";
          throw SimulationError(msg.str());
        }
      }
    }
  }
};

}  // namespace

void require_run_length(double duration_s, double dt_s, int record_every) {
  constexpr double kMaxSteps = 1e8, kMaxSamples = 1e7;
  const double steps = std::ceil(duration_s / dt_s), samples = steps / record_every;
  if (steps > kMaxSteps || samples > kMaxSamples)
    throw ParamError("parameters 'duration_s' = " + number_text(duration_s) + " s and 'dt_s' = " +
                     number_text(dt_s) + " s make " + number_text(steps) + " steps and, at " +
                     "'record_every' = " + std::to_string(record_every) + ", " +
                     number_text(samples) + " samples a channel; allowed: at most " +
                     number_text(kMaxSteps) + " steps and " + number_text(kMaxSamples) + " samples");
}

Traces run_wave_test(Model& m, const WaveTestParams& w, bool show_progress) {
  const Probes probes = choose_probes(m, w.sections, w.probes_per_section);
  StepSettings s{.dt = w.dt};
  // Runaway: more kinetic energy than the whole model moving at 100x the
  // pulse amplitude can only come from an instability.
  s.max_kinetic_energy = 0.5 * m.total_mass() * std::pow(100.0 * w.amplitude, 2);
  auto boundaries = build_boundaries(m, wave_test_boundaries(m, w));
  Stepper stepper(m, s, std::move(boundaries));
  const long n_steps = static_cast<long>(std::ceil(w.duration / w.dt));
  const Ricker input{w.frequency, w.amplitude, w.shift_periods / w.frequency};

  Traces t;
  json sections = json::array();
  const Box box = bounding_box(m.particles);
  for (std::size_t k = 0; k < probes.heights.size(); ++k) {
    json ids = json::array();
    double y_sum = 0.0;  // where the probes actually are, for travel times
    for (const auto i : probes.balls[k]) {
      ids.push_back(m.particles.id[i]);
      y_sum += m.particles.y[i] - box.ymin;
    }
    sections.push_back({{"height_m", probes.heights[k]}, {"ball_ids", ids},
                        {"probe_height_m", y_sum / static_cast<double>(probes.balls[k].size())}});
  }
  const bool shear = w.polarization == Polarization::S;
  const WaveRecord record{probes.balls, w.record_every};
  record.start(t, w.dt, n_steps, shear);
  t.meta = {{"sections", sections}, {"frequency_Hz", w.frequency},
            {"amplitude_m_s", w.amplitude}, {"shift_s", input.shift},
            {"mean_radius_m", m.mean_radius()}, {"specimen_height_m", box.height()}};
  if (shear) t.meta["polarization"] = "S";  // P traces keep their bytes

  StillnessCheck still(probes, w);
  record.run(stepper, t, input, n_steps, w.dt, 0.0, "dynamic-inject", show_progress,
             [&](long k, double t_half) {
               if (record.due(k)) still.check(m, probes, t_half);
             });
  t.meta["pre_arrival_motion"] = still.largest / w.amplitude;
  return t;
}

double wave_critical_timestep(const Model& m) {
  Model run = m;  // a copy: the check leaves the packing as it was built
  // the wave runs' absorbing top, built as they build it; its dashpots do not
  // enter the step's limit, only the halved masses do
  BoundaryCondition top;
  top.group = "top";
  top.absorbing = Absorbing{1, 1.0, 1.0, 1.0};
  build_boundaries(run, {top});
  return critical_timestep(run);
}

}  // namespace bpm
