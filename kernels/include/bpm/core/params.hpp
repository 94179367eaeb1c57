// Reading parameters from JSON with a clear, one-line error for bad input.
// Every message names the field, the value and the allowed range.
#pragma once
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace bpm {

using json = nlohmann::json;

// Bad user input: the executables print what() on one line and exit 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// A bad value of the parameters file (a missing, unknown, out-of-range or
// inconsistent key): the executables put that file's path in front of the
// message (app_main.hpp), which the readers deep inside a run cannot know.
struct ParamError : InputError {
  using InputError::InputError;
};
// A model that does not suit the run it was given to (a uniaxial test of a
// state without lateral strips, say): the executable that read it from a
// state file puts that file's path in front of the message.
struct StateError : InputError {
  using InputError::InputError;
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Required number in [lo, hi]; the message names `key`.
double require_number(const json& j, const std::string& key, double lo = -kInf,
                      double hi = kInf);
// Required number in the open-left interval (lo, hi].
double require_positive(const json& j, const std::string& key, double hi = kInf);
// Required number in the open interval (lo, hi), for bounds that are
// themselves meaningless (a Hurst exponent of 0 or 1).
double require_open(const json& j, const std::string& key, double lo, double hi);
long long require_integer(const json& j, const std::string& key, long long lo,
                          long long hi);
std::string require_string(const json& j, const std::string& key);
// The speed of the wave an analysis times, m/s in (0, 1e5], given as exactly
// one of "c_p_m_s" (a P wave) and "c_s_m_s" (an S wave, shear = true).
struct WaveSpeed {
  double m_s;
  bool shear;
};
WaveSpeed require_wave_speed(const json& j);
// An optional boolean: `fallback` when the key is absent.
bool optional_bool(const json& j, const std::string& key, bool fallback);
std::vector<double> require_number_list(const json& j, const std::string& key,
                                        double lo, double hi);
// Refuses keys that are not in `known`, so a misspelt key is not ignored.
void reject_unknown_keys(const json& j, const std::vector<std::string>& known,
                         const std::string& where);
// `own` and the keys of a law's Params (Params::kKeys), for reject_unknown_keys.
template <class Keys>
std::vector<std::string> keys_and(std::vector<std::string> own, const Keys& law_keys) {
  own.insert(own.end(), law_keys.begin(), law_keys.end());
  return own;
}
json read_json_file(const std::string& path);
// A number as a message shows it: shortest form, 0.087 not 0.087000.
std::string number_text(double v);
// The shortest %g text that reads back as v (6 to 17 digits): for the value
// and the bounds of a refusal, which must not print 0.9900001 as 0.99 beside
// a bound of 0.99.
std::string exact_number_text(double v);

}  // namespace bpm
