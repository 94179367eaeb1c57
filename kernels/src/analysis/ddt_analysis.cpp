// The analysis of fit-ddt (see ddt.hpp and docs/ddt.md): the joint's
// coefficients in two bases, their stiffness fits, the energy balance and
// the group delays.
//
// Headline basis, corrected for path loss: each joint record is divided by
// the intact run's record at the same section,
//   T = transmitted / intact transmitted,
//   R = (below-joint record - intact record) / intact incident there,
// so the rock's own attenuation and dispersion between the sections cancel.
// The paper's basis divides both by the input at the bottom section; it
// counts the rock's loss along the path as the joint's, and is kept as the
// second column ("input_section").
#include <algorithm>
#include <cmath>

#include "bpm/analysis/ddt.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/core/state.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm::ddt {

namespace {

using Spectrum = std::vector<std::complex<double>>;

std::vector<double> abs_of(const Spectrum& s) {
  std::vector<double> a(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) a[k] = std::abs(s[k]);
  return a;
}

template <class T>
std::vector<T> slice(const std::vector<T>& v, const Band& b) {
  return {v.begin() + static_cast<std::ptrdiff_t>(b.first),
          v.begin() + static_cast<std::ptrdiff_t>(b.last) + 1};
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

json fit_json(const Fit& f) {
  return {{"K_Pa_per_m", f.K}, {"K_literal_eq1_Pa_per_m", f.K_literal_eq1},
          {"K_linearised_Pa_per_m", f.K_linearised}, {"rms_residual", f.rms_residual},
          {"max_abs_residual", f.max_abs_residual}, {"residuals", f.residuals},
          {"iterations", f.iterations}};
}

// One basis: |T| and |R| over their own denominators, bin by bin, their
// fits over the band, and the band-energy coefficients
// sqrt(sum |X|^2 / sum |denominator|^2).
struct Basis {
  std::vector<double> t_ratio, r_ratio, energy;
  Fit fT, fR;
  double T_band = 0.0, R_band = 0.0, max_energy_error = 0.0, max_norm_error = 0.0;
};

Basis make_basis(const std::vector<double>& T, const std::vector<double>& T_den,
                 const std::vector<double>& R, const std::vector<double>& R_den,
                 const std::vector<double>& omega, const Band& band, double Z) {
  const std::size_t n = T.size();
  Basis b;
  b.t_ratio.resize(n);
  b.r_ratio.resize(n);
  b.energy.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    b.t_ratio[k] = T[k] / T_den[k];
    b.r_ratio[k] = R[k] / R_den[k];
    b.energy[k] = b.t_ratio[k] * b.t_ratio[k] + b.r_ratio[k] * b.r_ratio[k];
  }
  const auto om = slice(omega, band);
  b.fT = fit_stiffness(om, slice(b.t_ratio, band), Z, Coefficient::kTransmission);
  b.fR = fit_stiffness(om, slice(b.r_ratio, band), Z, Coefficient::kReflection);
  double eT = 0.0, eTd = 0.0, eR = 0.0, eRd = 0.0;
  for (std::size_t k = band.first; k <= band.last; ++k) {
    eT += T[k] * T[k];
    eTd += T_den[k] * T_den[k];
    eR += R[k] * R[k];
    eRd += R_den[k] * R_den[k];
    b.max_energy_error = std::max(b.max_energy_error, std::abs(b.energy[k] - 1.0));
    b.max_norm_error = std::max(b.max_norm_error, std::abs(std::sqrt(b.energy[k]) - 1.0));
  }
  b.T_band = std::sqrt(eT / eTd);
  b.R_band = std::sqrt(eR / eRd);
  return b;
}

json metric(const std::string& name, double value, const char* unit) {
  return {{"name", name}, {"value", value}, {"unit", unit}};
}

// K from |T| and from |R| at the input's spectral peak alone, and their
// sensitivities to the ratio: where |T| is near 1, a small error in it moves
// the band fit's low-frequency bins far (docs/ddt.md, "One frequency at a time").
void add_peak_inversions(json& m, const Basis& b, std::size_t peak, double w_peak, double Z) {
  const auto t = stiffness_from_transmission(w_peak, b.t_ratio[peak], Z);
  const auto r = stiffness_from_reflection(w_peak, b.r_ratio[peak], Z);
  if (std::isfinite(t.K)) {
    m.push_back(metric("K_T_at_peak", t.K, "Pa/m"));
    m.push_back(metric("K_T_at_peak_sensitivity", t.sensitivity, "1"));
  }
  if (std::isfinite(r.K)) {
    m.push_back(metric("K_R_at_peak", r.K, "Pa/m"));
    m.push_back(metric("K_R_at_peak_sensitivity", r.sensitivity, "1"));
  }
}

// The basis's metrics, names ending in `suffix` ("" for the headline).
void add_basis_metrics(json& m, const Basis& b, std::size_t peak, const std::string& suffix) {
  m.push_back(metric("K_T" + suffix, b.fT.K, "Pa/m"));
  m.push_back(metric("K_R" + suffix, b.fR.K, "Pa/m"));
  m.push_back(metric("K_T_literal_eq1" + suffix, b.fT.K_literal_eq1, "Pa/m"));
  m.push_back(metric("K_R_literal_eq1" + suffix, b.fR.K_literal_eq1, "Pa/m"));
  m.push_back(metric("T_peak" + suffix, b.t_ratio[peak], "1"));
  m.push_back(metric("R_peak" + suffix, b.r_ratio[peak], "1"));
  m.push_back(metric("energy_norm_peak" + suffix, std::sqrt(b.energy[peak]), "1"));
  m.push_back(metric("T_band" + suffix, b.T_band, "1"));
  m.push_back(metric("R_band" + suffix, b.R_band, "1"));
  m.push_back(metric("energy_norm_band" + suffix, std::hypot(b.T_band, b.R_band), "1"));
  m.push_back(metric("max_energy_error_band" + suffix, b.max_energy_error, "1"));
  m.push_back(metric("residual_rms_T" + suffix, b.fT.rms_residual, "1"));
  m.push_back(metric("residual_rms_R" + suffix, b.fR.rms_residual, "1"));
}

json basis_json(const Basis& b, const Band& band, std::size_t peak) {
  return {{"fit_T", fit_json(b.fT)},
          {"fit_R", fit_json(b.fR)},
          {"T_ratio", slice(b.t_ratio, band)},
          {"R_ratio", slice(b.r_ratio, band)},
          {"energy_R2_plus_T2", slice(b.energy, band)},
          {"at_peak", {{"T", b.t_ratio[peak]}, {"R", b.r_ratio[peak]},
                       {"norm", std::sqrt(b.energy[peak])}}},
          {"band_energy", {{"T", b.T_band}, {"R", b.R_band},
                           {"norm", std::hypot(b.T_band, b.R_band)}}},
          {"max_energy_error_band", b.max_energy_error},
          {"max_norm_error_band", b.max_norm_error}};
}

// Group delays: T/I less the travel time between the sections, and T over
// the intact run's record at the same section (no travel time needed).
json group_delays(const JointWaves& w, const std::vector<double>& omega, const Band& band,
                  std::size_t peak, double K_T, double K_R, double Z) {
  const std::size_t n = omega.size();
  Spectrum h_travel(n), h_ref(n);
  for (std::size_t k = 0; k < n; ++k) {
    h_travel[k] = w.transmitted[k] / w.input[k];
    h_ref[k] = w.transmitted[k] / w.reference_transmitted[k];
  }
  const double travel = (w.h_transmitted - w.h_input) / w.c_p;
  auto tg_travel = phase_delay(omega, h_travel);
  for (double& t : tg_travel) t -= travel;
  const auto tg_ref = phase_delay(omega, h_ref);
  std::vector<double> tg_T(n), tg_R(n);
  for (std::size_t k = 0; k < n; ++k) {
    tg_T[k] = group_delay(omega[k], K_T, Z);
    tg_R[k] = group_delay(omega[k], K_R, Z);
  }
  auto rms_diff = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (std::size_t k = band.first; k <= band.last; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
    return std::sqrt(s / static_cast<double>(band.last - band.first + 1));
  };
  return {{"measured_travel_time", slice(tg_travel, band)},
          {"measured_reference", slice(tg_ref, band)},
          {"predicted_K_T", slice(tg_T, band)},
          {"predicted_K_R", slice(tg_R, band)},
          {"rms_travel_minus_predicted", rms_diff(tg_travel, tg_T)},
          {"rms_reference_minus_predicted", rms_diff(tg_ref, tg_T)},
          {"at_peak", {{"measured_travel_time", tg_travel[peak]},
                       {"measured_reference", tg_ref[peak]},
                       {"predicted_K_T", tg_T[peak]}}}};
}

}  // namespace

json analyse(const JointWaves& w, const AnalysisParams& p) {
  // Z = rho c of the wave the records carry
  if (w.shear != p.shear)
    throw InputError(std::string("the waves are ") + (w.shear ? "an S" : "a P") +
                     " wave's, but the parameters give the speed as '" +
                     (p.shear ? "c_s_m_s" : "c_p_m_s") + "': give it as '" +
                     (p.shear ? "c_p_m_s" : "c_s_m_s") + "'");
  const double Z = p.rho * p.c_p;
  const std::size_t n = w.frequency.size();
  std::vector<double> omega(n);
  for (std::size_t k = 0; k < n; ++k) omega[k] = 2.0 * kPi * w.frequency[k];
  const auto I = abs_of(w.input), T = abs_of(w.transmitted), R = abs_of(w.reflected);
  const auto T_ref = abs_of(w.reference_transmitted), I_R = abs_of(w.incident_at_reflected);
  const Band band = energy_band(w.frequency, I, p.band_fraction);
  // One K from one or two bins fits them exactly: a residual of 0 that says nothing.
  if (band.last - band.first + 1 < 3)
    throw SimulationError("DDT fit: the band at band_fraction " + number_text(p.band_fraction) +
                          " of the input's peak holds " +
                          std::to_string(band.last - band.first + 1) +
                          " spectrum bins, too few for a fit with a residual (at least 3): lower "
                          "band_fraction or lengthen the extraction window");
  const Basis c = make_basis(T, T_ref, R, I_R, omega, band, Z);  // corrected (headline)
  const Basis s = make_basis(T, I, R, I, omega, band, Z);        // the paper's input section

  std::size_t peak = band.first;
  for (std::size_t k = band.first; k <= band.last; ++k)
    if (I[k] > I[peak]) peak = k;
  const double w_peak = omega[peak];
  const json delays = group_delays(w, omega, band, peak, c.fT.K, c.fR.K, Z);

  json metrics = json::array();
  add_basis_metrics(metrics, c, peak, "");
  add_basis_metrics(metrics, s, peak, "_input_section");
  add_peak_inversions(metrics, c, peak, w_peak, Z);  // the corrected basis
  for (const auto& [name, value, unit] :
       {std::tuple{"band_f_lo", band.f_lo, "Hz"}, std::tuple{"band_f_hi", band.f_hi, "Hz"},
        std::tuple{"group_delay_peak_travel", delays["at_peak"]["measured_travel_time"].get<double>(), "s"},
        std::tuple{"group_delay_peak_reference", delays["at_peak"]["measured_reference"].get<double>(), "s"},
        std::tuple{"group_delay_peak_predicted", delays["at_peak"]["predicted_K_T"].get<double>(), "s"}})
    metrics.push_back(metric(name, value, unit));

  const double T_time = max_abs(w.transmitted_wave) / max_abs(w.input_wave);
  const double R_time = max_abs(w.reflected_wave) / max_abs(w.input_wave);
  const json corrected = basis_json(c, band, peak), section = basis_json(s, band, peak);
  return {
      {"Z_Pa_s_per_m", Z},
      {"rho_kg_m3", p.rho},
      {"c_p_m_s", p.c_p},
      {"band", {{"fraction", band.fraction}, {"f_lo_Hz", band.f_lo}, {"f_hi_Hz", band.f_hi},
                {"first_bin", band.first}, {"last_bin", band.last},
                {"definition", "contiguous bins around the input's spectral peak with |I| > "
                               "fraction * max|I|"}}},
      {"peak_frequency_Hz", w.frequency[peak]},
      {"bases", {{"corrected", "T over the intact run's transmitted record, R over the intact "
                               "run's incident at the reflected section (headline)"},
                 {"input_section", "T and R over the input at the bottom section (the paper's)"}}},
      // headline: the corrected basis; fit_T_reference and fit_R_reference
      // name the same fits for readers of the earlier layout
      {"corrected", corrected},
      {"input_section", section},
      {"fit_T_reference", corrected["fit_T"]},
      {"fit_R_reference", corrected["fit_R"]},
      {"T_ratio", corrected["T_ratio"]},
      {"R_ratio", corrected["R_ratio"]},
      {"T_ratio_reference", corrected["T_ratio"]},
      {"R_ratio_reference", corrected["R_ratio"]},
      {"energy_R2_plus_T2", corrected["energy_R2_plus_T2"]},
      {"K_T_Pa_per_m", c.fT.K},
      {"K_R_Pa_per_m", c.fR.K},
      {"K_T_literal_eq1_Pa_per_m", c.fT.K_literal_eq1},
      {"K_R_literal_eq1_Pa_per_m", c.fR.K_literal_eq1},
      {"K_T_input_section_Pa_per_m", s.fT.K},
      {"K_R_input_section_Pa_per_m", s.fR.K},
      {"specific_stiffness_T_at_peak", c.fT.K / (w_peak * Z)},
      {"specific_stiffness_R_at_peak", c.fR.K / (w_peak * Z)},
      {"literal_eq1_note", "the printed Eq. 1, |T| = [4 (wZ/K)^2 + 1]^(-1/2), fits the same data "
                           "with K_lit = 4 K of the standard form [1 + (wZ/2K)^2]^(-1/2)"},
      {"coefficients",
       {{"at_peak", corrected["at_peak"]},
        {"band_energy", corrected["band_energy"]},
        {"band_energy_input_section", section["band_energy"]},
        {"time_peak", {{"T", T_time}, {"R", R_time}, {"norm", std::hypot(T_time, R_time)}}}}},
      {"max_energy_error_band", c.max_energy_error},
      {"max_norm_error_band", c.max_norm_error},
      {"band_frequency_Hz", slice(w.frequency, band)},
      {"group_delay_s", delays},
      {"metrics", metrics}};
}

}  // namespace bpm::ddt
