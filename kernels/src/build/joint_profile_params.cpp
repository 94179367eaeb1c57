// Profile parameters from JSON and profile files (docs/joint_profiles.md#parameters).
#include <cmath>
#include <fstream>
#include <sstream>

#include "bpm/build/joint_profile.hpp"
#include "bpm/core/state.hpp"  // kTwoPi

namespace bpm {

namespace {

// A non-empty list of numbers in (0, hi]; the message names key[k].
std::vector<double> positive_list(const json& j, const std::string& key, double hi) {
  const auto values = require_number_list(j, key, -kInf, kInf);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const std::string name = key + "[" + std::to_string(k) + "]";
    require_positive(json{{name, values[k]}}, name, hi);
  }
  return values;
}

void require_same_length(const std::vector<double>& v, const std::string& key, std::size_t n) {
  if (v.size() != n)
    throw ParamError("parameter '" + key + "' has " + std::to_string(v.size()) +
                     " values; 'wavelengths_m' has " + std::to_string(n));
}

JointProfile sines_from_json(const json& j, double width_m) {
  reject_unknown_keys(j, {"kind", "wavelengths_m", "amplitudes_m", "phases_rad"}, "sines profile");
  SineParams s;
  // a wavelength longer than the width is a tilt, not a roughness
  s.wavelengths_m = positive_list(j, "wavelengths_m", width_m);
  s.amplitudes_m = require_number_list(j, "amplitudes_m", 0.0, width_m);
  s.phases_rad = require_number_list(j, "phases_rad", -kTwoPi, kTwoPi);
  require_same_length(s.amplitudes_m, "amplitudes_m", s.wavelengths_m.size());
  require_same_length(s.phases_rad, "phases_rad", s.wavelengths_m.size());
  return JointProfile::sines(width_m, std::move(s));
}

JointProfile self_affine_from_json(const json& j, double width_m) {
  reject_unknown_keys(j, {"kind", "hurst", "rms_height_m", "longest_wavelength_m",
                          "shortest_wavelength_m", "seed"},
                      "self_affine profile");
  SelfAffineParams a;
  a.hurst = require_open(j, "hurst", 0.0, 1.0);
  a.rms_height_m = require_positive(j, "rms_height_m", width_m);
  a.longest_wavelength_m = require_positive(j, "longest_wavelength_m", width_m);
  // the grid resolves the shortest wavelength with kSamplesPerShortestWavelength nodes
  const double finest = width_m * kSamplesPerShortestWavelength / static_cast<double>(kMaxProfileSamples);
  a.shortest_wavelength_m = require_number(j, "shortest_wavelength_m", finest, a.longest_wavelength_m);
  // JSON numbers are doubles: integers are exact up to 2^53
  a.seed = static_cast<std::uint64_t>(require_integer(j, "seed", 0, 9007199254740992LL));
  return JointProfile::self_affine(width_m, a);
}

JointProfile file_from_json(const json& j, double width_m) {
  reject_unknown_keys(j, {"kind", "path"}, "file profile");
  const std::string path = require_string(j, "path");
  auto points = read_profile_file(path);
  try {
    return JointProfile::tabulated(width_m, std::move(points.x_m), std::move(points.z_m));
  } catch (const InputError& e) {
    throw ParamError("parameter 'path' = \"" + path + "\": " + e.what());
  }
}

}  // namespace

JointProfile JointProfile::from_json(const json& j, double width_m) {
  if (!j.is_object()) throw ParamError("the joint profile parameters must be a JSON object");
  const std::string kind = require_string(j, "kind");
  if (kind == "flat") {
    reject_unknown_keys(j, {"kind"}, "flat profile");
    return flat(width_m);
  }
  if (kind == "sines") return sines_from_json(j, width_m);
  if (kind == "self_affine") return self_affine_from_json(j, width_m);
  if (kind == "file") return file_from_json(j, width_m);
  throw ParamError("parameter 'kind' = \"" + kind + "\" is not one of flat, sines, self_affine, file");
}

SampledProfile read_profile_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open the profile file '" + path + "'");
  SampledProfile out;
  std::string line;
  std::size_t previous_line = 0;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double x, z;
    std::string rest;
    if (!(fields >> x >> z) || (fields >> rest) || !std::isfinite(x) || !std::isfinite(z))
      throw InputError("profile file '" + path + "' line " + std::to_string(number) +
                       ": not two numbers (x_m z_m)");
    if (!out.x_m.empty() && !(x > out.x_m.back()))
      throw InputError("profile file '" + path + "' line " + std::to_string(number) + ": x = " +
                       number_text(x) + " m is not greater than x = " + number_text(out.x_m.back()) +
                       " m on line " + std::to_string(previous_line));
    out.x_m.push_back(x);
    out.z_m.push_back(z);
    previous_line = number;
  }
  if (out.x_m.size() < 2)
    throw InputError("profile file '" + path + "' holds fewer than two (x_m z_m) points");
  return out;
}

}  // namespace bpm
