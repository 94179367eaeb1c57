// Signal analysis of recorded waves: section averages, arrival times by peak
// and by cross-correlation, windows and amplitude spectra (FFTW).
#pragma once
#include <complex>
#include <string>
#include <vector>

#include "bpm/core/io.hpp"

namespace bpm {

// Mean of the probes of section k for component "vy" or "vx".
std::vector<double> section_average(const Traces& t, std::size_t section,
                                    const std::string& component);
std::size_t section_count(const Traces& t);
// The component a wave moves: "vx" for the traces of an S wave (meta
// "polarization": "S"), else "vy".
std::string wave_motion(const Traces& t);
double section_height(const Traces& t, std::size_t section);
// m, the mean height of the section's probe balls (meta "probe_height_m"), or
// the section's own height in records that do not give it: the distance a
// wave travels between two sections is that between their probes, which sit
// up to a ball radius off the nominal heights (docs/speed_estimators.md#section-distance).
double probe_height(const Traces& t, std::size_t section);

struct Peak {
  double time;       // s, refined by a parabola through the three top samples
  double amplitude;  // same unit as the signal
};
Peak find_peak(const std::vector<double>& v, double t0, double dt);

// Lag (s) of b behind a at the maximum of their cross-correlation, refined
// by a parabola; computed with zero-padded FFTs.
double xcorr_lag(const std::vector<double>& a, const std::vector<double>& b, double dt);

// Reflection of a boundary at normal incidence, from a run and a reference
// run of a model so much taller that its own boundary's echo arrives after
// the record ends (same lattice below, same probes, same pulse):
//   reflection = max_n |v(n) - v_ref(n)| / max_n |v_ref(n)|
// of the section average of `component` at `section` (Resende et al. 2010,
// Sect. 2.9: efficiency 1 - reflection above 99 %). Throws when the records
// do not share their sampling or the section's height.
struct BoundaryReflection {
  double reflection = 0.0;     // 1
  double incident_peak = 0.0;  // max |v_ref|, unit of the traces (m/s)
  double residual_peak = 0.0;  // max |v - v_ref|
};
BoundaryReflection boundary_reflection(const Traces& run, const Traces& reference,
                                       std::size_t section, const std::string& component);

// Tapered-cosine (Tukey) window; `taper` is the tapered fraction of the
// length, half at each end (taper = 0.05 in Resende et al. 2010, Sect. 4).
std::vector<double> tukey_window(std::size_t n, double taper);

// One-sided FFT of a real signal (FFTW r2c): bins k = 0..n/2 at f = k/(n dt).
std::vector<std::complex<double>> real_fft(const std::vector<double>& v);

}  // namespace bpm
