// Waves across the compressed joint (Resende et al. 2010, Sect. 2.8 and 3.2):
// the static -> dynamic transition of a compressed state, then a Ricker
// velocity pulse injected at the bottom strip, recorded at three sections.
//
// Boundaries, the same in the transition and in the injection (one boundary
// set, so the absorbing strip's density is halved once):
//   bottom  P: held in x and rotation; vy prescribed: zero, then the Ricker
//           pulse (Eq. 10 amplitude) once the model is quiet.
//           S: held in y and rotation, the pulse on vx;
//   top     the static stress as ball forces (Eq. 7, bf_depth) plus the
//           Lysmer-Kuhlemeyer dashpots (c_p, c_s of the BPM);
//   sides   P: held in x. S: held in y, and loaded in x by the reactions
//           they had when held in x (shear_sides.hpp): a plane S wave has
//           no vertical motion, and moves the sides along x.
//
// Transition (Sect. 2.8). compress_normal leaves the state at static
// equilibrium (mean force ratio below its limit) with physical masses and
// zero velocities. The residual unbalanced forces would set the real-mass
// model in motion, so, as in PFC, the masses come back gradually while local
// damping is on: `stages` stages with every ball's mass scaled by a factor
// s going geometrically from mass_scale_start down to 1 and dt = dt_final *
// sqrt(s) (the same fraction of the critical step at every stage), each
// `steps_per_stage` steps at the damping alpha. Then, at the real masses and
// dt_final, the damping decays linearly to 0 over decay_steps, and the model
// runs quiet_steps undamped. The RMS ball velocity then has to be below
// quiet_fraction of the wave's particle velocity; otherwise another damped
// round (decay again), up to max_rounds, and then the run is refused
// (SimulationError) with the value.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "bpm/core/io.hpp"
#include "bpm/core/model.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"

namespace bpm {

struct TransitionSettings {
  double mass_scale_start = 100.0;  // 1, first stage's mass factor
  int stages = 5;                   // stages of the mass factor, the last at 1
  long steps_per_stage = 400;
  double damping = 0.7;             // PFC local damping alpha while settling
  long decay_steps = 1000;          // damping alpha -> 0 at the real masses
  long quiet_steps = 400;           // undamped steps before the quiet check
  double quiet_fraction = 0.01;     // RMS velocity limit over the wave amplitude
  int max_rounds = 4;               // damped rounds before the run is refused
  static TransitionSettings from_json(const json& j);
  json to_json() const;
};

struct TransitionReport {
  bool reused = false;         // the run started from a settled state: these are its transition's
  long steps = 0;              // all transition steps
  int rounds = 0;              // damped rounds taken (1 when the first was enough)
  double rms_velocity = 0.0;   // m/s, at the check that passed
  double limit = 0.0;          // m/s, quiet_fraction * amplitude
  std::vector<double> rms_history;  // m/s, at every check
  json to_json() const;
  static TransitionReport from_json(const json& j);
};

struct JointInjectParams {
  double stress;                 // Pa, the static compression (top strip, downward)
  double frequency, amplitude, shift_periods;  // Hz, m/s (Eq. 10), periods
  double dt, duration;           // s: dt_final; recording time after injection starts
  double input_height;           // m above the bottom: the input section
  double reflected_offset;       // m below the joint: the reflected section (0.135)
  double top_offset;             // m below the specimen top: the transmitted section
  int probes_per_section;
  double absorb_cp, absorb_cs;   // m/s, BPM speeds for the top dashpots
  int record_every;
  double snapshot_half_band;     // m, balls within it of the joint line go into snapshots
  TransitionSettings transition;
  Polarization polarization = Polarization::P;  // key "polarization", "P" when absent
  static JointInjectParams from_json(const json& j);  // keys of dynamic-inject "joint" mode
};

// Height of the joint line above the specimen bottom: midway between the
// lowest ball of group joint_upper and the highest of joint_lower. A model
// without these groups (the intact reference) throws.
double joint_line_height(const Model& m);

// The boundary conditions above (joint_boundaries.cpp); the bottom's driven
// velocity is `*gate`-shifted Ricker: 0 while *gate is infinite, R(t - *gate)
// after. S is refused without shear springs or a shear dashpot (wave.hpp).
std::vector<BoundaryCondition> joint_wave_boundaries(const Model& m, const JointInjectParams& p,
                                                     std::shared_ptr<double> gate);
// The boundary set of a run: the conditions built on `m` (halving the top
// strip's density), for S with the sides' x reactions as loads.
BoundarySet build_joint_wave_boundaries(Model& m, const JointInjectParams& p,
                                        std::shared_ptr<double> gate);

struct ProbePositions {
  std::vector<double> heights;                  // requested, m above the bottom
  std::vector<std::vector<double>> x, y;        // [section][probe], absolute positions
  std::vector<std::vector<std::uint32_t>> ids;  // [section][probe] ball ids (may be empty)
};

struct JointInjectResult {
  Traces traces;
  TransitionReport transition;
  json snapshots = json::array();  // [{t_s, x, y, vx, vy}] (when asked)
  double wall_time_s = 0.0;
  long steps = 0;                  // injection steps
};

// A settled state: the model right after a transition, with its velocities
// and contact histories, and the transition's report in meta
// "settled_transition". A run of the same stress, amplitude, dt and
// transition settings would settle the same way, so the frequency series and
// the S runs start from the main series' settled states instead of settling
// again (docs/joint_shear.md#one-transition-per-state).
struct SettledState {
  bool start_settled = false;  // `m` is a settled state: no transition
  std::string save_path;       // where to write the settled state (empty: nowhere)
};

// What a transition's outcome depends on: stress, amplitude (the quiet limit),
// dt, the top's dashpot speeds and the transition settings (meta "settled_by").
json settling_conditions(const JointInjectParams& p);
// Writes `m` as settled by a run of `p`, with the transition's report.
void save_settled_state(const std::string& path, const Model& m, const JointInjectParams& p,
                        const TransitionReport& r);
// The report of the transition that settled `m` (reused = true); refused
// (InputError naming the key) when `m` is not a settled state or was settled
// under other conditions than `p`'s.
TransitionReport settled_transition(const Model& m, const JointInjectParams& p);

// Runs transition + injection on a compressed state. Probes are the balls
// with the given ids (genesis ids survive the joint cut), else those
// nearest to the positions, so the joint and the reference run record
// the same places; `probe_heights_m` (when not empty) is written as the
// sections' probe_height_m, so both runs name the same sections (their own
// mean probe height is written as own_probe_height_m). Snapshot times are
// relative to the injection start.
JointInjectResult run_joint_inject(Model& m, const JointInjectParams& p,
                                   const ProbePositions& probes,
                                   const std::vector<double>& probe_heights_m,
                                   const std::vector<double>& snapshot_times, bool show_progress,
                                   const SettledState& settled = {});

// Probe positions of the joint run: per section, the balls choose_probes
// picks at input_height, joint - reflected_offset, height - top_offset.
ProbePositions joint_probe_positions(const Model& jointed, const JointInjectParams& p);

// RMS ball speed sqrt(mean(vx^2 + vy^2)) over all balls (m/s).
double rms_velocity(const Particles& p);

}  // namespace bpm
