// The profile generators and z(s) (docs/joint_profiles.md#generators).
#include "bpm/build/joint_profile.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

namespace bpm {

namespace {

// Uniform in [0, 1) from the top 53 bits of one draw. std distributions are
// not specified bit for bit and differ between standard libraries; this is.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The wavenumber indices m (wavelength width / m) that lie between the
// cut-offs; the relative slack of 1e-12 keeps a cut-off given as width / m
// on the right side of its rounding.
std::pair<std::size_t, std::size_t> band_indices(double width_m, const SelfAffineParams& p) {
  const double lo = std::ceil(width_m / p.longest_wavelength_m * (1.0 - 1e-12));
  const double hi = std::floor(width_m / p.shortest_wavelength_m * (1.0 + 1e-12));
  return {static_cast<std::size_t>(std::max(lo, 1.0)), static_cast<std::size_t>(std::max(hi, 0.0))};
}

std::size_t grid_size(std::size_t m_hi) {
  std::size_t n = 64;
  while (n < static_cast<std::size_t>(kSamplesPerShortestWavelength) * m_hi) n <<= 1;
  return n;
}

// Inverse real FFT of a one-sided spectrum of n / 2 + 1 bins: n samples.
std::vector<double> inverse_real_fft(std::vector<std::complex<double>> spectrum, std::size_t n) {
  std::vector<double> out(n);
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(n),
                                        reinterpret_cast<fftw_complex*>(spectrum.data()),
                                        out.data(), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  return out;
}

void scale_to_rms(std::vector<double>& z, double rms_m) {
  double mean = 0.0, square = 0.0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(z.size());
  for (double v : z) square += (v - mean) * (v - mean);
  const double factor = rms_m / std::sqrt(square / static_cast<double>(z.size()));
  for (double& v : z) v = (v - mean) * factor;
}

}  // namespace

const char* profile_kind_name(ProfileKind k) {
  switch (k) {
    case ProfileKind::kFlat: return "flat";
    case ProfileKind::kSines: return "sines";
    case ProfileKind::kSelfAffine: return "self_affine";
    case ProfileKind::kFile: return "file";
  }
  return "flat";
}

JointProfile JointProfile::flat(double width_m) {
  JointProfile p;
  p.width_m_ = width_m;
  return p;
}

JointProfile JointProfile::sines(double width_m, SineParams s) {
  if (s.amplitudes_m.size() != s.wavelengths_m.size() || s.phases_rad.size() != s.wavelengths_m.size())
    throw ParamError("a sines profile needs as many amplitudes and phases as wavelengths");
  JointProfile p;
  p.kind_ = ProfileKind::kSines;
  p.width_m_ = width_m;
  p.sines_ = std::move(s);
  return p;
}

// docs/joint_profiles.md#self-affine: amplitude sqrt(P(k)) with P(k) ~ k^-(1+2H)
// on the wavenumbers k = 2 pi m / width between the cut-offs, a uniform random
// phase for each, an inverse real FFT, then scaled to the rms height.
JointProfile JointProfile::self_affine(double width_m, const SelfAffineParams& a) {
  const auto [m_lo, m_hi] = band_indices(width_m, a);
  if (m_lo > m_hi)
    throw ParamError("no wavelength width/m (width " + number_text(width_m) +
                     " m) lies between 'shortest_wavelength_m' = " +
                     number_text(a.shortest_wavelength_m) + " and 'longest_wavelength_m' = " +
                     number_text(a.longest_wavelength_m));
  const std::size_t n = grid_size(m_hi);
  if (n > kMaxProfileSamples)
    throw ParamError("parameter 'shortest_wavelength_m' = " + number_text(a.shortest_wavelength_m) +
                     " needs more than " + std::to_string(kMaxProfileSamples) + " samples");
  std::mt19937_64 rng(a.seed);
  std::vector<std::complex<double>> spectrum(n / 2 + 1, 0.0);
  // one phase per index from m = 1 up, so a mode's phase depends only on the
  // seed and m, not on where the cut-offs are
  for (std::size_t m = 1; m <= m_hi; ++m) {
    const double phase = kTwoPi * uniform01(rng);
    if (m < m_lo) continue;
    const double k = kTwoPi * static_cast<double>(m) / width_m;
    spectrum[m] = std::polar(std::pow(k, -0.5 * (1.0 + 2.0 * a.hurst)), phase);
  }
  JointProfile p;
  p.kind_ = ProfileKind::kSelfAffine;
  p.width_m_ = width_m;
  p.grid_spacing_m_ = width_m / static_cast<double>(n);
  p.z_m_ = inverse_real_fft(std::move(spectrum), n);
  scale_to_rms(p.z_m_, a.rms_height_m);
  return p;
}

JointProfile JointProfile::tabulated(double width_m, std::vector<double> x_m, std::vector<double> z_m) {
  if (x_m.size() < 2 || x_m.size() != z_m.size())
    throw InputError("a tabulated profile needs at least two (x, z) points");
  for (std::size_t k = 1; k < x_m.size(); ++k)
    if (!(x_m[k] > x_m[k - 1]))
      throw InputError("profile point " + std::to_string(k) + ": x = " + number_text(x_m[k]) +
                       " m is not greater than the previous x = " + number_text(x_m[k - 1]) + " m");
  if (x_m.front() > 0.0 || x_m.back() < width_m)
    throw InputError("the profile points cover x in [" + number_text(x_m.front()) + ", " +
                     number_text(x_m.back()) + "] m, not the width [0, " + number_text(width_m) + "] m");
  JointProfile p;
  p.kind_ = ProfileKind::kFile;
  p.width_m_ = width_m;
  p.x_m_ = std::move(x_m);
  p.z_m_ = std::move(z_m);
  return p;
}

double JointProfile::z(double s) const {
  switch (kind_) {
    case ProfileKind::kFlat:
      return 0.0;
    case ProfileKind::kSines: {
      double z = 0.0;
      for (std::size_t i = 0; i < sines_.wavelengths_m.size(); ++i)
        z += sines_.amplitudes_m[i] * std::sin(kTwoPi * s / sines_.wavelengths_m[i] + sines_.phases_rad[i]);
      return z;
    }
    case ProfileKind::kSelfAffine: {
      const double n = static_cast<double>(z_m_.size());
      double u = std::fmod(s / grid_spacing_m_, n);
      if (u < 0.0) u += n;
      const auto k = std::min(static_cast<std::size_t>(u), z_m_.size() - 1);
      const double f = u - static_cast<double>(k);
      return (1.0 - f) * z_m_[k] + f * z_m_[(k + 1) % z_m_.size()];
    }
    case ProfileKind::kFile: {
      if (s <= x_m_.front()) return z_m_.front();
      if (s >= x_m_.back()) return z_m_.back();
      const auto k = static_cast<std::size_t>(std::upper_bound(x_m_.begin(), x_m_.end(), s) - x_m_.begin());
      const double f = (s - x_m_[k - 1]) / (x_m_[k] - x_m_[k - 1]);
      return (1.0 - f) * z_m_[k - 1] + f * z_m_[k];
    }
  }
  return 0.0;
}

SampledProfile sample_profile(const JointProfile& p, std::size_t n, double dx_m) {
  SampledProfile out;
  out.x_m.resize(n);
  out.z_m.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.x_m[k] = static_cast<double>(k) * dx_m;
    out.z_m[k] = p.z(out.x_m[k]);
  }
  return out;
}

}  // namespace bpm
