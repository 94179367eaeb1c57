#include "bpm/analysis/joint_waves.hpp"

#include <algorithm>
#include <cmath>

#include "bpm/analysis/signal.hpp"
#include "bpm/core/params.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

JointWaveParams JointWaveParams::from_json(const json& j) {
  reject_unknown_keys(j, {"mode", "input_section", "reflected_section", "transmitted_section",
                          "joint_height_m", "c_p_m_s", "c_s_m_s", "window_pre_s",
                          "window_length_s", "taper", "pad_factor", "f_max_Hz",
                          "allow_window_overlap"},
                      "extract-waves (joint mode)");
  JointWaveParams p;
  p.input_section = static_cast<std::size_t>(require_integer(j, "input_section", 0, 1000));
  p.reflected_section = static_cast<std::size_t>(require_integer(j, "reflected_section", 0, 1000));
  p.transmitted_section =
      static_cast<std::size_t>(require_integer(j, "transmitted_section", 0, 1000));
  if (p.input_section == p.reflected_section || p.input_section == p.transmitted_section ||
      p.reflected_section == p.transmitted_section)
    throw ParamError("parameters 'input_section', 'reflected_section', 'transmitted_section' "
                     "must be three different sections");
  p.joint_height = require_positive(j, "joint_height_m", 100.0);
  const auto speed = require_wave_speed(j);
  p.c_p = speed.m_s;
  p.shear = speed.shear;
  p.window_pre = require_positive(j, "window_pre_s", 1.0);
  p.window_length = require_positive(j, "window_length_s", 1.0);
  p.taper = require_number(j, "taper", 0.0, 1.0);
  p.pad_factor = static_cast<int>(require_integer(j, "pad_factor", 1, 64));
  p.f_max = require_positive(j, "f_max_Hz", 1e9);
  p.allow_window_overlap = optional_bool(j, "allow_window_overlap", false);
  return p;
}

namespace {

struct Window {
  std::size_t first = 0, n = 0;
  double t_start = 0.0;
};

Window window_at(const Traces& t, double t_from, double length, const char* what) {
  Window w;
  w.n = static_cast<std::size_t>(std::llround(length / t.dt));
  const long long s = std::llround((t_from - t.t0) / t.dt);
  if (w.n < 8)
    throw ParamError("parameter 'window_length_s' = " + exact_number_text(length) + " s spans " +
                     std::to_string(w.n) + " samples of " + number_text(t.dt) +
                     " s; allowed: at least 8 samples (" + number_text(8 * t.dt) + " s)");
  if (s < 0 || static_cast<std::size_t>(s) + w.n > t.samples())
    throw InputError(std::string("the ") + what + " window [" + number_text(t_from) + ", " +
                     number_text(t_from + length) + "] s (from window_pre_s, window_length_s and "
                     "the wave speed) lies outside the record [" + number_text(t.t0) + ", " +
                     number_text(t.t0 + t.dt * static_cast<double>(t.samples())) + "] s");
  w.first = static_cast<std::size_t>(s);
  w.t_start = t.t0 + t.dt * static_cast<double>(w.first);
  return w;
}

}  // namespace

JointWaves extract_joint_waves(const Traces& joint, const Traces& reference,
                               const JointWaveParams& p) {
  const std::size_t n_sec = section_count(joint);
  const std::pair<const char*, std::size_t> indices[] = {{"input_section", p.input_section},
                                                         {"reflected_section", p.reflected_section},
                                                         {"transmitted_section", p.transmitted_section}};
  for (const auto& [key, k] : indices)
    if (k >= n_sec)
      throw InputError(std::string("parameter '") + key + "' = " + std::to_string(k) +
                       " is out of range [0, " + std::to_string(n_sec - 1) + "]: the traces hold " +
                       std::to_string(n_sec) + " sections");
  if (section_count(reference) != n_sec || reference.dt != joint.dt ||
      reference.t0 != joint.t0 || reference.samples() != joint.samples())
    throw InputError("the reference traces do not have the joint run's sections and sampling");
  for (std::size_t k = 0; k < n_sec; ++k)
    if (std::abs(probe_height(reference, k) - probe_height(joint, k)) > 1e-9)
      throw InputError("the reference run's section " + std::to_string(k) +
                       " is not at the joint run's height");

  JointWaves w;
  w.h_input = probe_height(joint, p.input_section);
  w.h_reflected = probe_height(joint, p.reflected_section);
  w.h_transmitted = probe_height(joint, p.transmitted_section);
  w.h_joint = p.joint_height;
  w.c_p = p.c_p;
  w.dt = joint.dt;
  if (!(w.h_input < w.h_reflected && w.h_reflected < w.h_joint && w.h_joint < w.h_transmitted))
    throw InputError("sections must be ordered input < reflected < joint < transmitted in "
                     "height: input " + number_text(w.h_input) + " m, reflected " +
                     number_text(w.h_reflected) + " m, 'joint_height_m' = " +
                     exact_number_text(w.h_joint) + " m, transmitted " +
                     number_text(w.h_transmitted) + " m");

  // the wave's motion: vy for a P wave, vx for an S wave (the traces' polarization)
  const std::string motion = wave_motion(joint);
  if (wave_motion(reference) != motion)
    throw InputError("the reference traces carry another polarization than the joint run's");
  // the speed times the windows: it must be the recorded wave's
  if ((motion == "vx") != p.shear)
    throw InputError(std::string("the traces record ") + (motion == "vx" ? "an S" : "a P") +
                     " wave, but the parameters give the speed as '" +
                     (p.shear ? "c_s_m_s" : "c_p_m_s") + "': give it as '" +
                     (p.shear ? "c_p_m_s" : "c_s_m_s") + "'");
  w.shear = p.shear;
  const auto in = section_average(joint, p.input_section, motion);
  const auto above = section_average(joint, p.transmitted_section, motion);
  const auto below = section_average(joint, p.reflected_section, motion);
  const auto ref_above = section_average(reference, p.transmitted_section, motion);
  const auto ref_below = section_average(reference, p.reflected_section, motion);
  std::vector<double> scattered(below.size());
  for (std::size_t n = 0; n < below.size(); ++n) scattered[n] = below[n] - ref_below[n];

  // expected arrivals (peak of the pulse) from the input's peak and c_p
  const double c = p.c_p;
  w.input_peak_time = find_peak(in, joint.t0, joint.dt).time;
  const double t_in = w.input_peak_time;
  const double t_T = t_in + (w.h_transmitted - w.h_input) / c;
  const double t_R = t_in + (2.0 * w.h_joint - w.h_input - w.h_reflected) / c;
  const double t_inc_R = t_in + (w.h_reflected - w.h_input) / c;

  const Window win_in = window_at(joint, t_in - p.window_pre, p.window_length, "input");
  const Window win_T = window_at(joint, t_T - p.window_pre, p.window_length, "transmitted");
  const Window win_R = window_at(joint, t_R - p.window_pre, p.window_length, "reflected");
  const Window win_iR = window_at(joint, t_inc_R - p.window_pre, p.window_length, "incident");
  w.t_input = win_in.t_start;
  w.t_transmitted = win_T.t_start;
  w.t_reflected = win_R.t_start;

  const std::size_t n = win_in.n;
  std::size_t n_fft = 1;
  while (n_fft < static_cast<std::size_t>(p.pad_factor) * n) n_fft <<= 1;
  const auto taper = tukey_window(n, p.taper);
  const double df = 1.0 / (static_cast<double>(n_fft) * joint.dt);
  const std::size_t bins = std::min(n_fft / 2, static_cast<std::size_t>(p.f_max / df)) + 1;
  for (std::size_t k = 0; k < bins; ++k) w.frequency.push_back(df * static_cast<double>(k));

  auto cut = [&](const std::vector<double>& v, const Window& win) {
    std::vector<double> out(n);
    for (std::size_t q = 0; q < n; ++q) out[q] = v[win.first + q] * taper[q];
    return out;
  };
  auto spectrum = [&](const std::vector<double>& series, const Window& win) {
    std::vector<double> padded(n_fft, 0.0);
    std::copy(series.begin(), series.end(), padded.begin());
    const auto full = real_fft(padded);
    std::vector<std::complex<double>> s(bins);
    for (std::size_t k = 0; k < bins; ++k) {
      const double omega = 2.0 * kPi * w.frequency[k];
      // refer the phase to t = 0: a delay tau shows as exp(-i omega tau)
      s[k] = full[k] * std::polar(1.0, -omega * win.t_start) * joint.dt;
    }
    return s;
  };
  w.input_wave = cut(in, win_in);
  w.transmitted_wave = cut(above, win_T);
  w.reflected_wave = cut(scattered, win_R);
  w.input = spectrum(w.input_wave, win_in);
  w.transmitted = spectrum(w.transmitted_wave, win_T);
  w.reflected = spectrum(w.reflected_wave, win_R);
  w.reference_transmitted = spectrum(cut(ref_above, win_T), win_T);
  w.incident_at_reflected = spectrum(cut(ref_below, win_iR), win_iR);

  // Next arrivals at each section: the reflection coming back to the input
  // section; the reflection's echo off the bottom strip (a held boundary for
  // the scattered field) at the reflected section; at the transmitted
  // section, that echo transmitted across the joint, and the top echo.
  const double y_bottom = joint.meta.value("mean_radius_m", 0.0);  // bottom strip centres
  json next = {
      {"input_s", t_in + 2.0 * (w.h_joint - w.h_input) / c},
      {"reflected_s", t_R + 2.0 * (w.h_reflected - y_bottom) / c},
      {"transmitted_s", t_T + 2.0 * (w.h_joint - y_bottom) / c}};
  json margins = json::object(), warnings = json::array(), notes = json::array();
  if (joint.meta.contains("specimen_height_m")) {
    // The top strip absorbs: its echo is weak (the linear-interface test
    // passes with it inside the window), so it is a note, not a warning.
    const double top = joint.meta["specimen_height_m"].get<double>() - y_bottom;
    const double echo = t_T + 2.0 * (top - w.h_transmitted) / c;
    next["top_echo_at_transmitted_s"] = echo;
    const double reach = win_T.t_start + joint.dt * static_cast<double>(n) - (echo - p.window_pre);
    if (reach > 0.0)
      notes.push_back("the transmitted window holds the absorbing top strip's echo for the last " +
                      std::to_string(reach * 1e6) + " us");
  }
  const std::pair<const char*, const Window*> wins[] = {
      {"input", &win_in}, {"reflected", &win_R}, {"transmitted", &win_T}};
  for (const auto& [name, win] : wins) {
    // the next pulse starts window_pre before its peak
    const double end = win->t_start + joint.dt * static_cast<double>(n);
    const double margin = next[std::string(name) + "_s"].get<double>() - p.window_pre - end;
    margins[std::string(name) + "_s"] = margin;
    if (margin >= 0.0) continue;
    const std::string overlap = std::string("the ") + name + " window reaches the next arrival by " +
                                std::to_string(-margin * 1e6) + " us";
    // the next pulse inside the window changes the spectrum the DDT fits
    // (docs/build.md#what-a-run-refuses-to-report)
    if (!p.allow_window_overlap)
      throw SimulationError(overlap + " (window " + number_text(win->t_start) + " to " +
                            number_text(end) + " s, next arrival " +
                            number_text(next[std::string(name) + "_s"].get<double>()) +
                            " s); allowed: a window that ends window_pre_s before it. Raise the "
                            "frequency, move the joint and the sections away from the held bottom, "
                            "or set allow_window_overlap to keep the run as a warning");
    warnings.push_back(overlap);
  }
  w.diagnostics = {{"expected_peak_s", {{"input", t_in}, {"reflected", t_R},
                                        {"transmitted", t_T}, {"incident_at_reflected", t_inc_R}}},
                   {"next_arrival_s", next},
                   {"window_margin_s", margins},
                   {"warnings", warnings},
                   {"notes", notes},
                   {"fft_length", n_fft},
                   {"window_samples", n}};
  return w;
}

double interface_specific_stiffness(double k_joint, double k_rock, double spacing) {
  return 1.0 / ((1.0 / k_joint - 1.0 / k_rock) * spacing * kThickness);
}

double joint_spring_for_stiffness(double K, double k_rock, double spacing) {
  return 1.0 / (1.0 / (K * spacing * kThickness) + 1.0 / k_rock);
}

Model build_linear_interface_lattice(const LatticeParams& lp, double k_joint,
                                     double joint_height, LinearInterface* info) {
  if (lp.kind != "rectangular")
    throw ParamError("the linear interface needs a rectangular lattice, not " + lp.kind);
  if (!(k_joint > 0.0 && k_joint < lp.rock.kn))
    throw ParamError("k_joint must lie in (0, kn) for a softer interface");
  Model m = build_lattice(lp);
  auto& p = m.particles;
  const Box b = bounding_box(p);
  const double row = 2.0 * lp.radius;
  // row boundaries sit at ymin + k * 2r; take the one nearest joint_height
  const double rows_below = std::round(joint_height / row);
  const double rows_total = std::round(b.height() / row);
  if (rows_below < 1.0 || rows_below > rows_total - 1.0)
    throw InputError("joint_height " + std::to_string(joint_height) +
                     " m leaves no row on one side of the interface");
  const double y_joint = b.ymin + rows_below * row;
  const GroupMask above = m.groups.add("above"), below = m.groups.add("below");
  for (std::size_t i = 0; i < p.size(); ++i) p.groups[i] |= (p.y[i] > y_joint ? above : below);

  const double ks_joint = lp.rock.ks * k_joint / lp.rock.kn;
  LinearBondedLaw::Params joint_law = lp.rock;  // the rock's friction and strengths
  joint_law.kn = k_joint;
  joint_law.ks = ks_joint;
  m.laws.push_back(LinearBondedLaw{joint_law});
  m.pair_rules.push_back({above, below, 1});
  std::size_t replaced = 0;
  auto& c = m.edit_contacts();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const bool ai = p.groups[c.i[k]] & above, aj = p.groups[c.j[k]] & above;
    if (ai != aj) {
      c.law[k] = 1;
      ++replaced;
    }
  }
  LinearInterface li;
  li.joint_height = y_joint - b.ymin;
  li.k_joint = k_joint;
  li.K = interface_specific_stiffness(k_joint, lp.rock.kn, row);
  li.K_issue = k_joint / (row * kThickness);
  li.contacts = replaced;
  m.meta["joint"] = {{"kind", "linear_interface"},
                     {"joint_height_m", li.joint_height},
                     {"k_joint_N_per_m", k_joint},
                     {"K_Pa_per_m", li.K},
                     {"K_issue_formula_Pa_per_m", li.K_issue},
                     {"replaced_springs", replaced}};
  if (info) *info = li;
  return m;
}

}  // namespace bpm
