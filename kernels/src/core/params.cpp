#include "bpm/core/params.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace bpm {

static std::string range_text(double lo, double hi, bool open_lo) {
  return (open_lo ? "(" : "[") + exact_number_text(lo) + ", " + exact_number_text(hi) +
         (std::isinf(hi) ? ")" : "]");
}

static double number_of(const json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key))
    throw ParamError("missing parameter '" + key + "'");
  const auto& v = j.at(key);
  if (!v.is_number())
    throw ParamError("parameter '" + key + "' = " + v.dump() + " is not a number");
  return v.get<double>();
}

double require_number(const json& j, const std::string& key, double lo, double hi) {
  const double v = number_of(j, key);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "parameter '" << key << "' = " << exact_number_text(v) << " is out of range "
      << range_text(lo, hi, false);
    throw ParamError(s.str());
  }
  return v;
}

double require_positive(const json& j, const std::string& key, double hi) {
  const double v = number_of(j, key);
  if (!(v > 0.0 && v <= hi)) {
    std::ostringstream s;
    s << "parameter '" << key << "' = " << exact_number_text(v) << " is out of range "
      << range_text(0.0, hi, true);
    throw ParamError(s.str());
  }
  return v;
}

double require_open(const json& j, const std::string& key, double lo, double hi) {
  const double v = number_of(j, key);
  if (!(v > lo && v < hi)) {
    std::ostringstream s;
    s << "parameter '" << key << "' = " << exact_number_text(v) << " is out of range ("
      << exact_number_text(lo) << ", " << exact_number_text(hi) << ")";
    throw ParamError(s.str());
  }
  return v;
}

long long require_integer(const json& j, const std::string& key, long long lo, long long hi) {
  const double v = number_of(j, key);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    std::ostringstream s;
    s << "parameter '" << key << "' = " << exact_number_text(v) << " must be an integer in [" << lo
      << ", " << hi << "]";
    throw ParamError(s.str());
  }
  return static_cast<long long>(v);
}

WaveSpeed require_wave_speed(const json& j) {
  const bool p = j.contains("c_p_m_s"), s = j.contains("c_s_m_s");
  if (p == s)
    throw ParamError("give exactly one of 'c_p_m_s' (a P wave) and 'c_s_m_s' (an S wave), the "
                     "speed of the wave analysed (m/s, in (0, 100000])");
  return {require_positive(j, p ? "c_p_m_s" : "c_s_m_s", 1e5), s};
}

std::string require_string(const json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) throw ParamError("missing parameter '" + key + "'");
  if (!j.at(key).is_string())
    throw ParamError("parameter '" + key + "' = " + j.at(key).dump() + " is not a string");
  return j.at(key).get<std::string>();
}

bool optional_bool(const json& j, const std::string& key, bool fallback) {
  if (!j.is_object() || !j.contains(key)) return fallback;
  if (!j.at(key).is_boolean())
    throw ParamError("parameter '" + key + "' = " + j.at(key).dump() + " is not true or false");
  return j.at(key).get<bool>();
}

std::vector<double> require_number_list(const json& j, const std::string& key, double lo,
                                        double hi) {
  if (!j.is_object() || !j.contains(key)) throw ParamError("missing parameter '" + key + "'");
  const auto& v = j.at(key);
  if (!v.is_array() || v.empty())
    throw ParamError("parameter '" + key + "' = " + v.dump() + " is not a non-empty list");
  std::vector<double> out;
  for (std::size_t k = 0; k < v.size(); ++k)
    out.push_back(require_number(json{{key + "[" + std::to_string(k) + "]", v[k]}},
                                 key + "[" + std::to_string(k) + "]", lo, hi));
  return out;
}

void reject_unknown_keys(const json& j, const std::vector<std::string>& known,
                         const std::string& where) {
  if (!j.is_object()) throw ParamError("the " + where + " parameters must be a JSON object");
  std::set<std::string> k(known.begin(), known.end());
  for (const auto& item : j.items())
    if (!k.count(item.key())) {
      std::string allowed;
      for (const auto& name : k) allowed += (allowed.empty() ? "" : ", ") + name;
      throw ParamError("unknown parameter '" + item.key() + "' in the " + where +
                       " parameters (allowed: " + allowed + ")");
    }
}

json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open '" + path + "'");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number such as 1e999 that no double holds
    throw InputError("'" + path + "' is not valid JSON: " + e.what());
  }
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string exact_number_text(double v) {
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (!std::isfinite(v) || std::strtod(text, nullptr) == v) break;
  }
  return text;
}

}  // namespace bpm
