// Joint surface profiles z(s): the height (m) of the joint line above its
// mean level at a distance s (m) from the specimen's left edge, over the
// specimen width. Generators and their parameters: docs/joint_profiles.md.
//   flat         z = 0, the straight cut of Resende et al. (2010), Sect. 2.5;
//   sines        a sum of sines (Cundall 2000), several orders of roughness;
//   self_affine  a random self-affine line of Hurst exponent H, synthesised
//                from its power spectrum with FFTW;
//   file         (x, z) points read from a file, linearly interpolated.
// Every generator is deterministic: the same parameters (and seed) give the
// same samples bit for bit on the same build.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bpm/core/params.hpp"

namespace bpm {

enum class ProfileKind { kFlat, kSines, kSelfAffine, kFile };
// "flat", "sines", "self_affine", "file": the JSON "kind".
const char* profile_kind_name(ProfileKind k);

struct SineParams {
  std::vector<double> wavelengths_m, amplitudes_m, phases_rad;
};

struct SelfAffineParams {
  double hurst;                  // 1, in (0, 1)
  double rms_height_m;           // m, rms of the synthesised grid about its mean
  double longest_wavelength_m;   // m, the low-wavenumber cut-off, at most the width
  double shortest_wavelength_m;  // m, the high-wavenumber cut-off
  std::uint64_t seed;            // of the random phases
};

// One profile sampled at points x_m (m, increasing).
struct SampledProfile {
  std::vector<double> x_m, z_m;
};

class JointProfile {
 public:
  static JointProfile flat(double width_m);
  static JointProfile sines(double width_m, SineParams p);
  static JointProfile self_affine(double width_m, const SelfAffineParams& p);
  // Tabulated points; x_m must be strictly increasing and cover [0, width_m].
  static JointProfile tabulated(double width_m, std::vector<double> x_m, std::vector<double> z_m);
  // {"kind": "flat" | "sines" | "self_affine" | "file", ...}: the keys of
  // each kind in docs/joint_profiles.md; one-line InputError naming the key.
  static JointProfile from_json(const json& j, double width_m);

  // m, height at s m from the left edge. Sines and self-affine profiles are
  // defined for every s (the self-affine one is periodic over the width);
  // a tabulated profile keeps its end values beyond its first and last x.
  double z(double s) const;
  double width() const { return width_m_; }
  ProfileKind kind() const { return kind_; }

 private:
  ProfileKind kind_ = ProfileKind::kFlat;
  double width_m_ = 0.0;
  SineParams sines_;
  // self_affine: a uniform periodic grid of spacing width / n; file: the points
  std::vector<double> x_m_, z_m_;
  double grid_spacing_m_ = 0.0;
};

// The self-affine synthesis grid has this many samples per shortest
// wavelength, so that linear interpolation between nodes keeps the slopes
// of the shortest wavelength to within 1 - sinc(pi / 16) = 0.6 %.
inline constexpr int kSamplesPerShortestWavelength = 16;
// The largest synthesis grid (2^22 doubles, 32 MB).
inline constexpr std::size_t kMaxProfileSamples = std::size_t{1} << 22;

// z at s = k dx_m for k = 0 .. n-1.
SampledProfile sample_profile(const JointProfile& p, std::size_t n, double dx_m);

// Reads a two-column (x_m z_m) profile file; blank lines and lines starting
// with '#' are skipped. The InputError names the file and the line.
SampledProfile read_profile_file(const std::string& path);

}  // namespace bpm
