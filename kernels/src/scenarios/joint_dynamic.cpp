#include "bpm/scenarios/joint_dynamic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "bpm/core/boundary.hpp"
#include "bpm/core/progress.hpp"
#include "bpm/scenarios/wave.hpp"
#include "bpm/scenarios/wave_record.hpp"

namespace bpm {

JointInjectParams JointInjectParams::from_json(const json& j) {
  reject_unknown_keys(j, {"mode", "stress_Pa", "frequency_Hz", "amplitude_m_s", "shift_periods",
                          "dt_s", "duration_s", "input_height_m", "reflected_offset_m",
                          "top_offset_m", "probes_per_section", "absorb_cp_m_s", "absorb_cs_m_s",
                          "record_every", "snapshot_half_band_m", "transition", "polarization"},
                      "dynamic-inject (joint mode)");
  JointInjectParams p;
  p.stress = require_positive(j, "stress_Pa", 1e10);
  read_wave_run_keys(j, p);
  p.input_height = require_number(j, "input_height_m", 0.0, 100.0);
  p.reflected_offset = require_positive(j, "reflected_offset_m", 100.0);
  p.top_offset = require_number(j, "top_offset_m", 0.0, 100.0);
  p.snapshot_half_band = require_number(j, "snapshot_half_band_m", 0.0, 100.0);
  p.polarization = polarization_from_json(j);
  if (!j.contains("transition") || !j.at("transition").is_object())
    throw ParamError("missing parameter object 'transition'");
  p.transition = TransitionSettings::from_json(j.at("transition"));
  return p;
}

double joint_line_height(const Model& m) {
  const auto up = m.members("joint_upper"), lo = m.members("joint_lower");
  if (up.empty() || lo.empty())
    throw InputError("the state has no joint (groups joint_upper / joint_lower are empty)");
  const auto& p = m.particles;
  double lowest_up = kInf, highest_lo = -kInf;
  for (auto i : up) lowest_up = std::min(lowest_up, p.y[i]);
  for (auto i : lo) highest_lo = std::max(highest_lo, p.y[i]);
  return 0.5 * (lowest_up + highest_lo) - bounding_box(p).ymin;
}

double rms_velocity(const Particles& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  return p.size() ? std::sqrt(s / static_cast<double>(p.size())) : 0.0;
}

ProbePositions joint_probe_positions(const Model& jointed, const JointInjectParams& p) {
  const Box b = bounding_box(jointed.particles);
  const double hj = joint_line_height(jointed);
  const double hr = hj - p.reflected_offset, ht = b.height() - p.top_offset;
  if (hr <= p.input_height)
    throw ParamError("parameter 'reflected_offset_m' = " + number_text(p.reflected_offset) +
                     " puts the reflected section at " + number_text(hr) +
                     " m, not above the input section at input_height_m = " +
                     number_text(p.input_height) + " m: allowed below " +
                     number_text(hj - p.input_height) + " m for this joint");
  if (ht <= hj)
    throw ParamError("parameter 'top_offset_m' = " + number_text(p.top_offset) +
                     " puts the transmitted section at " + number_text(ht) +
                     " m, not above the joint at " + number_text(hj) + " m: allowed below " +
                     number_text(b.height() - hj) + " m");
  const Probes pr = choose_probes(jointed, {p.input_height, hr, ht}, p.probes_per_section);
  ProbePositions out;
  out.heights = pr.heights;
  for (const auto& row : pr.balls) {
    std::vector<double> xs, ys;
    std::vector<std::uint32_t> id;
    for (auto i : row) {
      id.push_back(jointed.particles.id[i]);
      xs.push_back(jointed.particles.x[i]);
      ys.push_back(jointed.particles.y[i]);
    }
    out.x.push_back(xs);
    out.y.push_back(ys);
    out.ids.push_back(id);
  }
  return out;
}

namespace {

// The transition of the header comment; returns its report or throws.
TransitionReport settle(Stepper& st, Model& m, const JointInjectParams& p,
                        const std::vector<double>& inv_mass, const std::vector<double>& inv_inertia,
                        bool show_progress) {
  const auto& t = p.transition;
  auto& q = m.particles;
  TransitionReport r;
  r.limit = t.quiet_fraction * p.amplitude;
  auto set_scale = [&](double s) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      q.inv_mass[i] = inv_mass[i] / s;
      q.inv_inertia[i] = inv_inertia[i] / s;
    }
    st.set_dt(p.dt * std::sqrt(s));
  };
  const long total = t.stages * t.steps_per_stage + t.max_rounds * (t.decay_steps + t.quiet_steps);
  Progress progress("transition", total);
  auto advance = [&](long n) {
    for (long k = 0; k < n; ++k) {
      st.step();
      ++r.steps;
      if (show_progress) progress.update(r.steps, st.time());
    }
  };
  st.set_damping(t.damping);
  for (int k = 0; k < t.stages; ++k) {
    const double f = t.stages == 1 ? 1.0 : static_cast<double>(k) / (t.stages - 1);
    set_scale(std::pow(t.mass_scale_start, 1.0 - f));
    advance(t.steps_per_stage);
  }
  set_scale(1.0);
  for (r.rounds = 1; r.rounds <= t.max_rounds; ++r.rounds) {
    for (long k = 0; k < t.decay_steps; ++k) {
      st.set_damping(t.damping * (1.0 - static_cast<double>(k + 1) / t.decay_steps));
      advance(1);
    }
    st.set_damping(0.0);
    advance(t.quiet_steps);
    r.rms_velocity = rms_velocity(q);
    r.rms_history.push_back(r.rms_velocity);
    if (r.rms_velocity < r.limit) break;
    st.set_damping(t.damping);
  }
  if (show_progress) progress.finish(r.steps, st.time());
  if (r.rounds > t.max_rounds)
    throw SimulationError("the model is not quiet after the transition: RMS ball velocity " +
                          std::to_string(r.rms_velocity) + " m/s >= " + std::to_string(r.limit) +
                          " m/s (" + std::to_string(t.quiet_fraction * 100) +
                          " % of the wave amplitude) after " + std::to_string(t.max_rounds) +
                          " damped rounds; RMS at each check: " + json(r.rms_history).dump());
  return r;
}

// The stepper starts at the transition's scaled masses and dt * sqrt(s0); its
// refusal of a dt above the critical step would name that scaled dt. Said
// instead for the key the user wrote, at the real masses (both sides of the
// comparison scale by sqrt(s0)).
Stepper stepper_at_real_dt(Model& m, const StepSettings& s, BoundarySet boundaries, double dt,
                           double s0) {
  try {
    return Stepper(m, s, std::move(boundaries));
  } catch (const ParamError&) {
    const double dt_crit = critical_timestep(m) / std::sqrt(s0);
    if (!(dt > dt_crit)) throw;
    throw ParamError("parameter 'dt_s' = " + number_text(dt) + " s exceeds the critical timestep " +
                     number_text(dt_crit) + " s of this model (allowed range (0, " +
                     number_text(dt_crit) + "] s)");
  }
}

}  // namespace

JointInjectResult run_joint_inject(Model& m, const JointInjectParams& p,
                                   const ProbePositions& probes,
                                   const std::vector<double>& probe_heights_m,
                                   const std::vector<double>& snapshot_times, bool show_progress,
                                   const SettledState& settled) {
  const auto start = std::chrono::steady_clock::now();
  auto& q = m.particles;
  q.restore_physical_inertia();
  if (!settled.start_settled)
    for (auto* v : {&q.vx, &q.vy, &q.omega}) std::fill(v->begin(), v->end(), 0.0);
  auto gate = std::make_shared<double>(kInf);
  auto boundaries = build_joint_wave_boundaries(m, p, gate);  // halves the top
  const std::vector<double> inv_mass = q.inv_mass, inv_inertia = q.inv_inertia;
  const double s0 = settled.start_settled ? 1.0 : p.transition.mass_scale_start;
  for (std::size_t i = 0; i < q.size(); ++i) {
    q.inv_mass[i] /= s0;
    q.inv_inertia[i] /= s0;
  }
  StepSettings s{.dt = p.dt * std::sqrt(s0)};  // refused here when dt exceeds dt_crit
  s.max_kinetic_energy = 0.5 * m.total_mass() * std::pow(100.0 * p.amplitude, 2);
  Stepper st = stepper_at_real_dt(m, s, std::move(boundaries), p.dt, s0);

  JointInjectResult out;
  out.transition = settled.start_settled ? settled_transition(m, p)
                                         : settle(st, m, p, inv_mass, inv_inertia, show_progress);
  if (!settled.save_path.empty()) save_settled_state(settled.save_path, m, p, out.transition);

  // probes: the balls nearest to the given positions
  const Box box = bounding_box(q);
  std::vector<std::vector<std::uint32_t>> balls;
  std::unordered_map<std::uint32_t, std::uint32_t> by_id;
  for (std::uint32_t i = 0; i < q.size(); ++i) by_id[q.id[i]] = i;
  Traces& t = out.traces;
  json sections = json::array();
  double worst_match = 0.0;
  for (std::size_t k = 0; k < probes.x.size(); ++k) {
    std::vector<std::uint32_t> row;
    json ids = json::array();
    double y_sum = 0.0;
    for (std::size_t c = 0; c < probes.x[k].size(); ++c) {
      const bool known = k < probes.ids.size() && c < probes.ids[k].size() &&
                         by_id.count(probes.ids[k][c]);
      const auto i = known ? by_id[probes.ids[k][c]] : nearest_ball(q, probes.x[k][c], probes.y[k][c]);
      worst_match = std::max(worst_match, std::hypot(q.x[i] - probes.x[k][c], q.y[i] - probes.y[k][c]));
      row.push_back(i);
      ids.push_back(q.id[i]);
      y_sum += q.y[i] - box.ymin;
    }
    const double own = y_sum / static_cast<double>(row.size());
    sections.push_back({{"height_m", probes.heights[k]}, {"ball_ids", ids},
                        {"probe_height_m", probe_heights_m.empty() ? own : probe_heights_m[k]},
                        {"own_probe_height_m", own}});
    balls.push_back(row);
  }
  const bool shear = p.polarization == Polarization::S;
  const long n_steps = static_cast<long>(std::ceil(p.duration / p.dt));
  const WaveRecord record{balls, p.record_every};
  record.start(t, p.dt, n_steps, shear);
  const Ricker input{p.frequency, p.amplitude, p.shift_periods / p.frequency};
  t.meta = {{"sections", sections}, {"frequency_Hz", p.frequency},
            {"amplitude_m_s", p.amplitude}, {"shift_s", input.shift}, {"stress_Pa", p.stress},
            {"mean_radius_m", m.mean_radius()}, {"specimen_height_m", box.height()},
            {"probe_match_max_m", worst_match}, {"transition", out.transition.to_json()}};
  if (shear) t.meta["polarization"] = "S";  // P traces keep their bytes
  try {
    t.meta["joint_height_m"] = joint_line_height(m);
  } catch (const std::exception&) {  // the intact reference has no joint groups
  }

  // snapshot balls: within the band of the joint line (the reference: of
  // the same height)
  std::vector<std::uint32_t> band;
  if (!snapshot_times.empty()) {
    const double hj = t.meta.value("joint_height_m", 0.5 * box.height()) + box.ymin;
    for (std::uint32_t i = 0; i < q.size(); ++i)
      if (std::abs(q.y[i] - hj) <= p.snapshot_half_band) band.push_back(i);
  }
  std::size_t next_snap = 0;

  *gate = st.time();  // injection starts now
  const double t_on = st.time();
  // the band's balls at each snapshot time the step's half time has passed
  auto take_snapshots = [&](long, double t_half) {
    for (; next_snap < snapshot_times.size() && t_half >= snapshot_times[next_snap]; ++next_snap) {
      json xs = json::array(), ys = json::array(), vx = json::array(), vy = json::array(),
           r = json::array();
      for (auto i : band) {
        xs.push_back(q.x[i] - box.xmin);
        ys.push_back(q.y[i] - box.ymin);
        vx.push_back(q.vx[i]);
        vy.push_back(q.vy[i]);
        r.push_back(q.radius[i]);
      }
      out.snapshots.push_back({{"t_s", t_half}, {"x_m", xs}, {"y_m", ys}, {"radius_m", r},
                               {"vx_m_s", vx}, {"vy_m_s", vy}});
    }
  };
  record.run(st, t, input, n_steps, p.dt, t_on, "dynamic-inject joint", show_progress,
             take_snapshots);
  out.steps = n_steps;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace bpm
