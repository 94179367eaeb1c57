// Signal analysis of recorded waves: section averages, arrival times by peak
// and by cross-correlation, windows and amplitude spectra (FFTW).
#pragma once
#include <complex>
#include <string>
#include <vector>

#include "bpm/io.hpp"

namespace bpm {

// Mean of the probes of section k for component "vy" or "vx".
std::vector<double> section_average(const Traces& t, std::size_t section,
                                    const std::string& component);
std::size_t section_count(const Traces& t);
double section_height(const Traces& t, std::size_t section);

struct Peak {
  double time;       // s, refined by a parabola through the three top samples
  double amplitude;  // same unit as the signal
};
Peak find_peak(const std::vector<double>& v, double t0, double dt);

// Lag (s) of b behind a at the maximum of their cross-correlation, refined
// by a parabola; computed with zero-padded FFTs.
double xcorr_lag(const std::vector<double>& a, const std::vector<double>& b, double dt);

// Tapered-cosine (Tukey) window; `taper` is the tapered fraction of the
// length, half at each end (taper = 0.05 in Resende et al. 2010, Sect. 4).
std::vector<double> tukey_window(std::size_t n, double taper);

// One-sided FFT of a real signal (FFTW r2c): bins k = 0..n/2 at f = k/(n dt).
std::vector<std::complex<double>> real_fft(const std::vector<double>& v);

}  // namespace bpm
