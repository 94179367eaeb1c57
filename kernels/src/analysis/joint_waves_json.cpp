// The extracted joint waves as JSON, both ways: the artefact that
// extract-waves writes and fit-ddt reads (joint_waves.hpp).
#include <complex>

#include "bpm/joint_waves.hpp"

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

std::vector<std::complex<double>> complex_from(const json& j, const std::string& key) {
  const auto re = j.at(key).at("re").get<std::vector<double>>();
  const auto im = j.at(key).at("im").get<std::vector<double>>();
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
  return {{"mode", "joint"},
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
}

JointWaves joint_waves_from_json(const json& j) {
  if (j.value("mode", std::string()) != "joint")
    throw InputError("the waves file is not an extract-waves result of mode \"joint\"");
  JointWaves w;
  const auto& s = j.at("sections_m");
  w.h_input = s.at("input");
  w.h_reflected = s.at("reflected");
  w.h_transmitted = s.at("transmitted");
  w.h_joint = s.at("joint");
  w.c_p = j.at("c_p_m_s");
  w.input_peak_time = j.at("input_peak_time_s");
  w.t_input = j.at("window_start_s").at("input");
  w.t_reflected = j.at("window_start_s").at("reflected");
  w.t_transmitted = j.at("window_start_s").at("transmitted");
  w.dt = j.at("dt_s");
  w.frequency = j.at("frequency_Hz").get<std::vector<double>>();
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
  w.input_wave = j.at("waves_m_s").at("input").get<std::vector<double>>();
  w.reflected_wave = j.at("waves_m_s").at("reflected").get<std::vector<double>>();
  w.transmitted_wave = j.at("waves_m_s").at("transmitted").get<std::vector<double>>();
  w.diagnostics = j.value("diagnostics", json::object());
  return w;
}

}  // namespace bpm
