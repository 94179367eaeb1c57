// Wave tests: a Ricker velocity pulse injected at the bottom strip, an
// absorbing top strip, laterally held sides (or none, across an x-periodic
// model), and probe balls recorded at horizontal sections (Resende et al.
// 2010, Sect. 2.10-2.13). The pulse is a P wave (vertical motion) or an S
// wave (motion along x; docs/periodic_boundaries.md#s-waves).
#pragma once
#include <vector>

#include "bpm/core/io.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

// Standard Ricker wavelet (docs/paper.md; the paper's Eq. 14 has a typo):
//   v(t) = A (1 - 2 pi^2 f^2 (t-t0)^2) exp(-pi^2 f^2 (t-t0)^2)
// the second derivative of a Gaussian; zero mean, spectrum peaking at f.
struct Ricker {
  double frequency;  // Hz
  double amplitude;  // same unit as v
  double shift;      // s, t0
  double operator()(double t) const;
};

// Motion of the injected plane wave: along its travel (y) or across it (x).
enum class Polarization { P, S };
// Key "polarization": "P" (also when absent) or "S"; anything else is refused.
Polarization polarization_from_json(const json& j);
// An S wave needs shear springs to travel and a shear dashpot to leave the
// top: refused (InputError naming 'polarization' or 'absorb_cs_m_s') otherwise.
void check_shear_wave(const Model& m, double absorb_cs);

struct WaveTestParams {
  double frequency, amplitude, shift_periods;  // Hz, m/s, 1
  double dt, duration;                         // s
  std::vector<double> sections;                // m above the specimen bottom
  int probes_per_section;
  double absorb_cp, absorb_cs;                 // m/s, speeds for the top dashpots
  int record_every;                            // steps between samples
  Polarization polarization = Polarization::P; // key "polarization": "P" or "S"
  static WaveTestParams from_json(const json& j);
};

// The keys every wave run reads alike (the resolution test here, the joint
// run of joint_dynamic.hpp): the Ricker pulse, the step and duration, the
// probes, the top's dashpot speeds and the record interval.
//
// A run of more than 1e8 steps (hours for the studies' 10^4), or of more than
// 1e7 samples a channel (its traces alone gigabytes), is bad input: refused
// naming duration_s, dt_s and record_every, instead of failing to allocate.
void require_run_length(double duration_s, double dt_s, int record_every);

template <class Run>
void read_wave_run_keys(const json& j, Run& p) {
  p.frequency = require_positive(j, "frequency_Hz", 1e8);
  p.amplitude = require_positive(j, "amplitude_m_s", 100.0);
  p.shift_periods = require_number(j, "shift_periods", 0.5, 100.0);
  p.dt = require_positive(j, "dt_s", 1.0);
  p.duration = require_positive(j, "duration_s", 100.0);
  p.probes_per_section = static_cast<int>(require_integer(j, "probes_per_section", 1, 1000));
  p.absorb_cp = require_positive(j, "absorb_cp_m_s", 1e5);
  p.absorb_cs = require_number(j, "absorb_cs_m_s", 0.0, 1e5);
  p.record_every = static_cast<int>(require_integer(j, "record_every", 1, 1000000));
  require_run_length(p.duration, p.dt, p.record_every);
}

// Probe balls: for each section, `per_section` balls nearest to points
// spread evenly across the width, at mid-width of equal slices.
struct Probes {
  std::vector<double> heights;                    // m above the bottom
  std::vector<std::vector<std::uint32_t>> balls;  // [section][probe]
};
Probes choose_probes(const Model& m, const std::vector<double>& heights, int per_section);

// P: the bottom strip has a prescribed Ricker vy and is held in x and
// rotation; the sides are held in x. S: the bottom strip has a prescribed
// Ricker vx and is held in y and rotation; the sides are held in y. An
// x-periodic model has no sides. Top: absorbing (c_p normal, c_s along x).
// S is refused (InputError naming 'polarization') when the rock has no shear
// stiffness, or the top no shear dashpot ('absorb_cs_m_s' = 0).
std::vector<BoundaryCondition> wave_test_boundaries(const Model& m, const WaveTestParams& w);

// Runs the test and returns traces: vy and vx of every probe ball, channels
// "s<k>p<m>_vy" / "s<k>p<m>_vx", and the injected velocity "input_vy" (P)
// or "input_vx" (S; meta "polarization": "S").
// Sample n is at t = (n*record_every + 1/2) dt: velocities live at half steps.
// The model must start at rest: a probe moving faster than 1 % of the
// amplitude before any wave can reach its section stops the run
// (SimulationError); meta "pre_arrival_motion" is the fastest such probe
// speed over the amplitude (wave.cpp).
Traces run_wave_test(Model& m, const WaveTestParams& w, bool show_progress);

// The critical timestep a wave run of this model will have: the absorbing top
// strip stands for half a continuing medium, so its balls run at half mass
// (boundary.cpp), which raises their stiffness per mass. The packing stage
// checks the waves' dt against it before any wave job (docs/timestep.md).
double wave_critical_timestep(const Model& m);

}  // namespace bpm
