// The record both wave scenarios keep, the resolution runs (bpm/wave.hpp)
// and the runs across a joint (bpm/joint_dynamic.hpp): every record_every
// steps, each probe ball's vy and vx, then the velocity injected at the
// bottom. Channels s<k>p<c>_vy and s<k>p<c>_vx for ball c of section k, then
// input_vy (P wave) or input_vx (S wave). Velocities live at half steps, so
// sample n is at t = (n record_every + 1/2) dt (bpm/io.hpp, Traces).
#pragma once
#include <cstdint>
#include <vector>

#include "bpm/io.hpp"
#include "bpm/state.hpp"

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
};

}  // namespace bpm
