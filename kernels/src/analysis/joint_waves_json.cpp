// The extracted joint waves as JSON, both ways: the artefact that
// extract-waves writes and fit-ddt reads (joint_waves.hpp).
#include <complex>

#include "bpm/analysis/joint_waves.hpp"

namespace bpm {

namespace {

json complex_json(const std::vector<std::complex<double>>& s) {
  std::vector<double> re, im, amp;
  for (const auto& z : s) {
    re.push_back(z.real());
    im.push_back(z.imag());
    amp.push_back(std::abs(z));
  }
  return {{"re", re}, {"im", im}, {"amplitude", amp}};
}

// Fields of the waves file, read so that a missing key or a null (a NaN as
// JSON writes it) is refused with the key's name.
double number_at(const json& j, const std::string& key, const std::string& where = "") {
  if (!j.is_object() || !j.contains(key)) throw InputError("missing field '" + where + key + "'");
  const auto& v = j[key];
  if (!v.is_number())
    throw InputError("field '" + where + key + "' = " + v.dump() + " is not a number");
  return v.get<double>();
}

std::vector<double> numbers_at(const json& j, const std::string& key,
                               const std::string& where = "") {
  if (!j.is_object() || !j.contains(key)) throw InputError("missing field '" + where + key + "'");
  const auto& v = j[key];
  if (!v.is_array()) throw InputError("field '" + where + key + "' is not a list");
  std::vector<double> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_number())
      throw InputError("field '" + where + key + "[" + std::to_string(k) + "]' = " +
                       v[k].dump() + " is not a number");
    out.push_back(v[k].get<double>());
  }
  return out;
}

std::vector<std::complex<double>> complex_from(const json& j, const std::string& key) {
  const auto re = numbers_at(j.at(key), "re", "spectra." + key + ".");
  const auto im = numbers_at(j.at(key), "im", "spectra." + key + ".");
  if (re.size() != im.size()) throw InputError("spectrum '" + key + "' has re/im of unequal size");
  std::vector<std::complex<double>> s(re.size());
  for (std::size_t k = 0; k < re.size(); ++k) s[k] = {re[k], im[k]};
  return s;
}

}  // namespace

json to_json(const JointWaves& w) {
  const double peak = [&] {
    std::size_t best = 0;
    for (std::size_t k = 0; k < w.input.size(); ++k)
      if (std::abs(w.input[k]) > std::abs(w.input[best])) best = k;
    return w.frequency.empty() ? 0.0 : w.frequency[best];
  }();
  auto amp_max = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
  };
  json j = {{"mode", "joint"},
          {"sections_m", {{"input", w.h_input}, {"reflected", w.h_reflected},
                          {"transmitted", w.h_transmitted}, {"joint", w.h_joint}}},
          {"c_p_m_s", w.c_p},
          {"input_peak_time_s", w.input_peak_time},
          {"window_start_s", {{"input", w.t_input}, {"reflected", w.t_reflected},
                              {"transmitted", w.t_transmitted}}},
          {"dt_s", w.dt},
          {"frequency_Hz", w.frequency},
          {"spectra", {{"input", complex_json(w.input)},
                       {"reflected", complex_json(w.reflected)},
                       {"transmitted", complex_json(w.transmitted)},
                       {"reference_transmitted", complex_json(w.reference_transmitted)},
                       {"incident_at_reflected", complex_json(w.incident_at_reflected)}}},
          {"waves_m_s", {{"input", w.input_wave}, {"reflected", w.reflected_wave},
                         {"transmitted", w.transmitted_wave}}},
          {"diagnostics", w.diagnostics},
          {"metrics",
           {{{"name", "input_spectral_peak"}, {"value", peak}, {"unit", "Hz"}},
            {{"name", "input_peak_velocity"}, {"value", amp_max(w.input_wave)}, {"unit", "m/s"}},
            {{"name", "reflected_peak_velocity"}, {"value", amp_max(w.reflected_wave)},
             {"unit", "m/s"}},
            {{"name", "transmitted_peak_velocity"}, {"value", amp_max(w.transmitted_wave)},
             {"unit", "m/s"}}}}};
  if (w.shear) j["polarization"] = "S";  // P waves keep their bytes
  return j;
}

namespace {

// A missing object (sections_m, spectra, ...) throws a json::exception
// naming it; joint_waves_from_json turns it into bad input.
JointWaves read_joint_waves(const json& j) {
  JointWaves w;
  const auto& s = j.at("sections_m");
  w.h_input = number_at(s, "input", "sections_m.");
  w.h_reflected = number_at(s, "reflected", "sections_m.");
  w.h_transmitted = number_at(s, "transmitted", "sections_m.");
  w.h_joint = number_at(s, "joint", "sections_m.");
  w.c_p = number_at(j, "c_p_m_s");
  w.shear = j.contains("polarization") && j.at("polarization") == "S";
  w.input_peak_time = number_at(j, "input_peak_time_s");
  const auto& starts = j.at("window_start_s");
  w.t_input = number_at(starts, "input", "window_start_s.");
  w.t_reflected = number_at(starts, "reflected", "window_start_s.");
  w.t_transmitted = number_at(starts, "transmitted", "window_start_s.");
  w.dt = number_at(j, "dt_s");
  w.frequency = numbers_at(j, "frequency_Hz");
  const auto& sp = j.at("spectra");
  w.input = complex_from(sp, "input");
  w.reflected = complex_from(sp, "reflected");
  w.transmitted = complex_from(sp, "transmitted");
  w.reference_transmitted = complex_from(sp, "reference_transmitted");
  w.incident_at_reflected = complex_from(sp, "incident_at_reflected");
  for (const auto* v : {&w.input, &w.reflected, &w.transmitted, &w.reference_transmitted,
                        &w.incident_at_reflected})
    if (v->size() != w.frequency.size())
      throw InputError("a spectrum in the waves file does not match 'frequency_Hz'");
  const auto& waves = j.at("waves_m_s");
  w.input_wave = numbers_at(waves, "input", "waves_m_s.");
  w.reflected_wave = numbers_at(waves, "reflected", "waves_m_s.");
  w.transmitted_wave = numbers_at(waves, "transmitted", "waves_m_s.");
  w.diagnostics = j.value("diagnostics", json::object());
  return w;
}

}  // namespace

JointWaves joint_waves_from_json(const json& j) {
  if (!j.is_object() || !j.contains("mode") || j["mode"] != "joint")
    throw InputError("the waves file is not an extract-waves result of mode \"joint\"");
  try {
    return read_joint_waves(j);
  } catch (const json::exception& e) {
    throw InputError(std::string("the waves file has a missing or malformed field: ") + e.what());
  }
}

}  // namespace bpm
