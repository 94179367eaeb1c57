// Roughness measures of a sampled profile (docs/joint_profiles.md#measures):
// rms height, Z2, JRC from Z2, the power spectrum, the spectral Hurst
// exponent and the dominant wavelengths.
#pragma once
#include <vector>

#include "bpm/build/joint_profile.hpp"

namespace bpm {

// m, root mean square of z about its mean; 0 for fewer than two samples.
double rms_height(const std::vector<double>& z_m);

// 1, Z2 = sqrt(mean over neighbouring samples of ((z[k+1] - z[k]) / (x[k+1] - x[k]))^2);
// 0 for fewer than two samples. It depends on the sampling interval.
double z2_slope(const SampledProfile& p);

// 1, JRC = 32.2 + 32.47 log10 Z2 (Tse & Cruden 1979); -inf for Z2 = 0.
double jrc_from_z2(double z2);

// One-sided power spectral density of uniformly spaced samples, mean
// removed, Hann window: sum_k power[k] * dk is the variance, dk = 2 pi / (n dx).
struct PowerSpectrum {
  std::vector<double> wavenumber_rad_per_m;  // k_m = 2 pi m / (n dx), m = 1 .. n/2
  std::vector<double> power_m3;              // m^2 per rad/m
};
PowerSpectrum power_spectrum(const std::vector<double>& z_m, double dx_m);

// H = (-slope - 1) / 2 of the least-squares line of ln P against ln k over
// the bins with wavelengths between the cut-offs (at least 3 bins).
double spectral_hurst(const PowerSpectrum& s, double longest_wavelength_m,
                      double shortest_wavelength_m);

// m, the wavelengths 2 pi / k of the `count` strongest local maxima of the
// spectrum, strongest first (fewer if the spectrum has fewer maxima).
std::vector<double> dominant_wavelengths(const PowerSpectrum& s, std::size_t count);

}  // namespace bpm
