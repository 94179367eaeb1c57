// Roughness measures (docs/joint_profiles.md#measures).
#include "bpm/build/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include "bpm/analysis/signal.hpp"

namespace bpm {

// The sums run in this order, term by term, as the joint cut's report has
// always computed them: its numbers stay the same to the last bit.
double rms_height(const std::vector<double>& z_m) {
  if (z_m.size() < 2) return 0.0;
  double mean = 0.0, square = 0.0;
  for (double v : z_m) mean += v / z_m.size();
  for (double v : z_m) square += (v - mean) * (v - mean) / z_m.size();
  return std::sqrt(square);
}

double z2_slope(const SampledProfile& p) {
  const auto& x = p.x_m;
  const auto& z = p.z_m;
  if (z.size() < 2) return 0.0;
  double square = 0.0;
  for (std::size_t k = 1; k < z.size(); ++k) {
    const double s = (z[k] - z[k - 1]) / (x[k] - x[k - 1]);
    square += s * s / (z.size() - 1);
  }
  return std::sqrt(square);
}

double jrc_from_z2(double z2) { return 32.2 + 32.47 * std::log10(z2); }

// docs/joint_profiles.md#power-spectrum. The window matters: a sampled
// profile is not periodic over its length, and the jump between its ends
// would leak power falling as k^-2 into every bin, pulling any Hurst
// estimate towards 0.5. Hann sidelobes fall as k^-6.
PowerSpectrum power_spectrum(const std::vector<double>& z_m, double dx_m) {
  const std::size_t n = z_m.size();
  if (n < 8) throw InputError("a power spectrum needs at least 8 samples, not " + std::to_string(n));
  const double mean = std::accumulate(z_m.begin(), z_m.end(), 0.0) / static_cast<double>(n);
  std::vector<double> windowed(n);
  double window_square = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = std::sin(0.5 * kTwoPi * static_cast<double>(k) / static_cast<double>(n));
    windowed[k] = s * s * (z_m[k] - mean);
    window_square += s * s * s * s / static_cast<double>(n);
  }
  const auto bins = real_fft(windowed);
  const double dk = kTwoPi / (static_cast<double>(n) * dx_m);
  // Parseval: variance = sum over the one-sided bins of 2 |X|^2 / (n^2 <w^2>)
  const double scale = 2.0 / (static_cast<double>(n) * static_cast<double>(n) * window_square * dk);
  PowerSpectrum out;
  for (std::size_t m = 1; m <= n / 2; ++m) {
    out.wavenumber_rad_per_m.push_back(dk * static_cast<double>(m));
    out.power_m3.push_back(scale * std::norm(bins[m]));
  }
  return out;
}

// docs/joint_profiles.md#hurst-exponent
double spectral_hurst(const PowerSpectrum& s, double longest_wavelength_m,
                      double shortest_wavelength_m) {
  const double k_lo = kTwoPi / longest_wavelength_m * (1.0 - 1e-12);
  const double k_hi = kTwoPi / shortest_wavelength_m * (1.0 + 1e-12);
  std::vector<double> u, v;  // ln k, ln P
  for (std::size_t m = 0; m < s.power_m3.size(); ++m) {
    const double k = s.wavenumber_rad_per_m[m];
    if (k < k_lo || k > k_hi || !(s.power_m3[m] > 0.0)) continue;
    u.push_back(std::log(k));
    v.push_back(std::log(s.power_m3[m]));
  }
  if (u.size() < 3)
    throw InputError("the Hurst fit needs at least 3 spectral bins between the cut-offs, not " +
                     std::to_string(u.size()));
  const double n = static_cast<double>(u.size());
  const double u_mean = std::accumulate(u.begin(), u.end(), 0.0) / n;
  const double v_mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double suv = 0.0, suu = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    suv += (u[k] - u_mean) * (v[k] - v_mean);
    suu += (u[k] - u_mean) * (u[k] - u_mean);
  }
  // -slope, not |slope|: a rising spectrum then shows as a negative H
  return (-suv / suu - 1.0) / 2.0;
}

std::vector<double> dominant_wavelengths(const PowerSpectrum& s, std::size_t count) {
  const auto& p = s.power_m3;
  std::vector<std::size_t> maxima;
  for (std::size_t m = 0; m < p.size(); ++m) {
    const bool above_left = m == 0 || p[m] > p[m - 1];
    const bool above_right = m + 1 == p.size() || p[m] >= p[m + 1];
    if (above_left && above_right && p[m] > 0.0) maxima.push_back(m);
  }
  std::stable_sort(maxima.begin(), maxima.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] > p[b]; });
  std::vector<double> out;
  for (std::size_t k = 0; k < std::min(count, maxima.size()); ++k)
    out.push_back(kTwoPi / s.wavenumber_rad_per_m[maxima[k]]);
  return out;
}

}  // namespace bpm
