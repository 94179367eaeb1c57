// extract-waves: arrival times, peak amplitudes and wave speed from traces
// (mode "speed"), or the input, reflected and transmitted waves across a
// joint and their spectra (mode "joint", see bpm/analysis/joint_waves.hpp), or the
// reflection of the absorbing top against a taller reference column (mode
// "reflection", bpm/analysis/signal.hpp).
#include <algorithm>

#include "app_main.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/analysis/signal.hpp"

namespace {

// A peak on the record's first or last sample, or a section that never moves
// up, is no arrival: the record ends too early (or has too few samples) or
// the wave never came, and a speed from it would be a number without meaning.
void require_arrival(const std::vector<double>& v, std::size_t section, const bpm::Traces& t,
                     const std::string& path, const std::string& motion) {
  const auto top = std::max_element(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(top - v.begin());
  const std::string where = "'" + path + "' section " + std::to_string(section) + ": ";
  if (v.size() < 3)
    throw bpm::SimulationError(where + "the record has " + std::to_string(v.size()) +
                               " samples, an arrival needs at least 3");
  if (!(*top > 0.0))
    throw bpm::SimulationError(where + "no arrival: the peak " + motion + " is " +
                               bpm::number_text(*top) + " m/s, allowed > 0");
  if (k == 0 || k + 1 == v.size())
    throw bpm::SimulationError(where + "the peak of " + motion + " is at the record's " +
                               (k == 0 ? "first" : "last") + " sample (t = " +
                               bpm::number_text(t.t0 + t.dt * static_cast<double>(k)) +
                               " s), allowed inside (0, " + std::to_string(v.size() - 1) +
                               "): the record does not hold the arrival");
}

bpm::json analyse(const bpm::Traces& t, const bpm::json& j, const std::string& path) {
  bpm::reject_unknown_keys(j, {"mode", "speed_sections", "reference_section"}, "extract-waves");
  const std::size_t n = bpm::section_count(t);
  const auto nmax = static_cast<long long>(n) - 1;
  const auto ref = static_cast<std::size_t>(bpm::require_integer(j, "reference_section", 0, nmax));
  if (!j.contains("speed_sections") || !j["speed_sections"].is_array() ||
      j["speed_sections"].size() != 2)
    throw bpm::ParamError("parameter 'speed_sections' = " +
                          (j.contains("speed_sections") ? j["speed_sections"].dump() : "(missing)") +
                          " must be a list of two section indices in [0, " +
                          std::to_string(nmax) + "]");
  const bpm::json pair{{"speed_sections[0]", j["speed_sections"][0]},
                       {"speed_sections[1]", j["speed_sections"][1]}};
  const auto a = static_cast<std::size_t>(bpm::require_integer(pair, "speed_sections[0]", 0, nmax));
  const auto b = static_cast<std::size_t>(bpm::require_integer(pair, "speed_sections[1]", 0, nmax));
  if (a == b)
    throw bpm::ParamError("parameter 'speed_sections' = " + j["speed_sections"].dump() +
                          " needs two different sections");

  std::vector<double> heights, probes, t_peak, t_xcorr, amp, ratio;
  // the wave's motion: vy for a P wave, vx for an S wave (the traces' polarization)
  const std::string motion = bpm::wave_motion(t);
  const std::string c = motion == "vx" ? "c_s" : "c_p";  // the metrics' names
  const auto reference = bpm::section_average(t, ref, motion);
  require_arrival(reference, ref, t, path, motion);
  const auto ref_peak = bpm::find_peak(reference, t.t0, t.dt);
  for (std::size_t k = 0; k < n; ++k) {
    const auto v = bpm::section_average(t, k, motion);
    require_arrival(v, k, t, path, motion);
    const auto pk = bpm::find_peak(v, t.t0, t.dt);
    heights.push_back(bpm::section_height(t, k));
    probes.push_back(bpm::probe_height(t, k));
    t_peak.push_back(pk.time);
    // arrival by cross-correlation, anchored at the reference section's peak
    t_xcorr.push_back(ref_peak.time + bpm::xcorr_lag(reference, v, t.dt));
    amp.push_back(pk.amplitude);
    ratio.push_back(pk.amplitude / ref_peak.amplitude);
  }
  auto speed = [&](const std::vector<double>& arr, std::size_t p, std::size_t q) {
    return (probes[q] - probes[p]) / (arr[q] - arr[p]);  // the probes' distance
  };
  std::vector<double> segment;
  for (std::size_t k = 0; k + 1 < n; ++k) segment.push_back(speed(t_xcorr, k, k + 1));
  const double c_peak = speed(t_peak, a, b), c_xcorr = speed(t_xcorr, a, b);
  const double loss = 1.0 - ratio.back();
  return {{"sections_m", heights},
          {"probe_heights_m", probes},
          {"arrival_peak_s", t_peak},
          {"arrival_xcorr_s", t_xcorr},
          {"peak_amplitude_m_s", amp},
          {"amplitude_ratio", ratio},
          {"segment_speeds_m_s", segment},
          {"speed_peak_m_s", c_peak},
          {"speed_xcorr_m_s", c_xcorr},
          {"frequency_Hz", t.meta.value("frequency_Hz", 0.0)},
          {"mean_radius_m", t.meta.value("mean_radius_m", 0.0)},
          {"metrics",
           {{{"name", c + "_peak"}, {"value", c_peak}, {"unit", "m/s"}},
            {{"name", c + "_xcorr"}, {"value", c_xcorr}, {"unit", "m/s"}},
            {{"name", "amplitude_loss_1_5"}, {"value", loss}, {"unit", "1"}}}}};
}

bpm::json reflection(const bpm::Traces& t, const bpm::Traces& ref, const bpm::json& j) {
  bpm::reject_unknown_keys(j, {"mode", "section"}, "extract-waves (mode reflection)");
  const auto nmax = static_cast<long long>(bpm::section_count(t)) - 1;
  const auto k = static_cast<std::size_t>(bpm::require_integer(j, "section", 0, nmax));
  const auto r = bpm::boundary_reflection(t, ref, k, "vy");
  auto metric = [](const char* name, double v, const char* unit) {
    return bpm::json{{"name", name}, {"value", v}, {"unit", unit}};
  };
  return {{"section_height_m", bpm::section_height(t, k)},
          {"frequency_Hz", t.meta.value("frequency_Hz", 0.0)},
          {"incident_peak_m_s", r.incident_peak},
          {"residual_peak_m_s", r.residual_peak},
          {"reflection", r.reflection},
          {"metrics",
           {metric("absorbing_reflection", r.reflection, "1"),
            metric("absorbing_efficiency", 1.0 - r.reflection, "1")}}};
}

}  // namespace

int main(int argc, char** argv) {
  bpm::CommandLine app{"Extract arrival times and wave speed (mode \"speed\"), or the input, reflected "
               "and transmitted waves across a joint (mode \"joint\"), or a boundary's reflection "
               "(mode \"reflection\"), from wave traces.",
               "extract-waves"};
  std::string params, traces, reference, out;
  app.add_params_option(params, "analysis parameters (JSON, with \"mode\")");
  app.add_option("--traces", traces, "trace file (BPMTRACE)")->required();
  app.add_option("--reference", reference,
                 "joint mode: traces of the same model and load without the joint; reflection "
                 "mode: of the taller reference column (BPMTRACE)");
  app.add_option("--out", out, "result to write (JSON)")->required();
  return bpm::app_main(app, argc, argv, [&] {
    const auto j = bpm::read_json_file(params);
    const std::string mode = bpm::require_string(j, "mode");
    const auto t = bpm::load_traces(traces);
    if (mode == "speed") {
      bpm::write_json_atomically(out, analyse(t, j, traces));
    } else if (mode == "joint") {
      if (reference.empty()) throw bpm::InputError("mode \"joint\" needs --reference");
      const auto ref = bpm::load_traces(reference);
      const auto w = [&] {
        try {
          return bpm::extract_joint_waves(t, ref, bpm::JointWaveParams::from_json(j));
        } catch (const bpm::SimulationError& e) {  // a refusal names the traces it read
          throw bpm::SimulationError("'" + traces + "': " + e.what());
        } catch (const bpm::ParamError&) {
          throw;  // named by the params file (app_main)
        } catch (const bpm::InputError& e) {
          throw bpm::InputError("'" + traces + "': " + e.what());
        }
      }();
      bpm::write_json_atomically(out, bpm::to_json(w));
    } else if (mode == "reflection") {
      if (reference.empty()) throw bpm::InputError("mode \"reflection\" needs --reference");
      bpm::write_json_atomically(out, reflection(t, bpm::load_traces(reference), j));
    } else {
      throw bpm::ParamError("parameter 'mode' = \"" + mode +
                            "\" is not one of speed, joint, reflection");
    }
  });
}
