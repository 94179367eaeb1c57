// The record both wave scenarios keep, the resolution runs (bpm/scenarios/wave.hpp)
// and the runs across a joint (bpm/scenarios/joint_dynamic.hpp): every record_every
// steps, each probe ball's vy and vx, then the velocity injected at the
// bottom. Channels s<k>p<c>_vy and s<k>p<c>_vx for ball c of section k, then
// input_vy (P wave) or input_vx (S wave). Velocities live at half steps, so
// sample n is at t = (n record_every + 1/2) dt (bpm/core/io.hpp, Traces).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bpm/core/io.hpp"
#include "bpm/core/state.hpp"
#include "bpm/core/stepper.hpp"
#include "bpm/scenarios/wave.hpp"

namespace bpm {

struct WaveRecord {
  std::vector<std::vector<std::uint32_t>> balls;  // the probe balls, by section
  int every = 1;                                   // steps between samples

  // Names the channels, sets the sample times of a run of n_steps steps of
  // dt (s) and makes room for its samples.
  void start(Traces& t, double dt, long n_steps, bool shear) const;
  // Whether step k (from 0) of the run is followed by a sample.
  bool due(long k) const { return k % every == 0; }
  // One sample: the probe balls' velocities and the input velocity (m/s).
  void take(Traces& t, const Particles& p, double input) const;

  // The run both scenarios make once their boundaries are built and the
  // record started: n_steps steps of `stepper`, each due step followed by a
  // sample with the injected velocity input(t_half), where t_half = t - t_on
  // + dt/2 is the step's half time since the injection started (s); then
  // after_step(k, t_half) (the scenario's own checks and snapshots).
  // Progress goes to stderr as `label` when show_progress.
  void run(Stepper& stepper, Traces& t, const Ricker& input, long n_steps, double dt, double t_on,
           const std::string& label, bool show_progress,
           const std::function<void(long, double)>& after_step) const;
};

}  // namespace bpm
