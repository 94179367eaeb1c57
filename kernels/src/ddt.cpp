#include "bpm/ddt.hpp"

#include <algorithm>
#include <cmath>
#include <eigen3/Eigen/Dense>
#include <eigen3/unsupported/Eigen/LevenbergMarquardt>

#include "bpm/joint_waves.hpp"
#include "bpm/state.hpp"

namespace bpm::ddt {

double transmission(double omega, double K, double Z) {
  const double x = omega * Z / (2.0 * K);
  return 1.0 / std::sqrt(1.0 + x * x);
}

double reflection(double omega, double K, double Z) {
  const double x = omega * Z / (2.0 * K);
  return x / std::sqrt(1.0 + x * x);
}

double group_delay(double omega, double K, double Z) {
  const double a = 2.0 * K / Z;
  return a / (a * a + omega * omega);
}

Band energy_band(const std::vector<double>& frequency, const std::vector<double>& amplitude,
                 double fraction) {
  if (amplitude.size() != frequency.size() || amplitude.size() < 3)
    throw InputError("energy band: need at least three spectrum bins");
  std::size_t peak = 1;  // bin 0 (DC) is never the band's centre
  for (std::size_t k = 1; k < amplitude.size(); ++k)
    if (amplitude[k] > amplitude[peak]) peak = k;
  const double level = fraction * amplitude[peak];
  Band b;
  b.fraction = fraction;
  b.first = b.last = peak;
  while (b.first > 1 && amplitude[b.first - 1] > level) --b.first;
  while (b.last + 1 < amplitude.size() && amplitude[b.last + 1] > level) ++b.last;
  b.f_lo = frequency[b.first];
  b.f_hi = frequency[b.last];
  return b;
}

namespace {

// Residuals model(w_i; K = exp(p)) - y_i and their derivatives in p = ln K,
// in the functor form Eigen's LevenbergMarquardt expects.
struct DdtResiduals {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;  // one entry, ln K
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  using QRSolver = Eigen::ColPivHouseholderQR<JacobianType>;

  const std::vector<double>& a;  // omega Z / 2
  const std::vector<double>& y;
  Coefficient which;

  int inputs() const { return 1; }
  int values() const { return static_cast<int>(y.size()); }
  int operator()(const InputType& p, ValueType& r) const {
    const double inv_k = std::exp(-p(0));
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double x = a[i] * inv_k, s = 1.0 / std::sqrt(1.0 + x * x);
      r(static_cast<Eigen::Index>(i)) = (which == Coefficient::kTransmission ? s : x * s) - y[i];
    }
    return 0;
  }
  int df(const InputType& p, JacobianType& jac) const {
    const double inv_k = std::exp(-p(0));
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double x = a[i] * inv_k, s3 = std::pow(1.0 + x * x, -1.5);
      // dx/dp = -x;  dT/dx = -x s^3;  dR/dx = s^3
      jac(static_cast<Eigen::Index>(i), 0) =
          which == Coefficient::kTransmission ? x * x * s3 : -x * s3;
    }
    return 0;
  }
};

}  // namespace

Fit fit_stiffness(const std::vector<double>& omega, const std::vector<double>& ratio, double Z,
                  Coefficient which) {
  if (omega.size() != ratio.size() || omega.empty())
    throw InputError("DDT fit: need as many ratios as frequencies, and at least one");
  std::vector<double> a(omega.size());
  for (std::size_t i = 0; i < omega.size(); ++i) a[i] = 0.5 * omega[i] * Z;
  // Linearised start: g(y) = a^2 u with u = 1/K^2, where g = 1/T^2 - 1 for
  // transmission and R^2 / (1 - R^2) for reflection; least squares in u.
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double y = ratio[i];
    if (!(y > 0.0 && y < 1.0)) continue;
    const double g = which == Coefficient::kTransmission ? 1.0 / (y * y) - 1.0
                                                         : y * y / (1.0 - y * y);
    num += a[i] * a[i] * g;
    den += std::pow(a[i], 4);
  }
  Fit f;
  // no usable point (all ratios at or beyond 0 or 1): start from wZ/2 at the middle
  f.K_linearised = (num > 0.0 && den > 0.0) ? std::sqrt(den / num) : a[a.size() / 2];
  DdtResiduals fun{a, ratio, which};
  Eigen::LevenbergMarquardt<DdtResiduals> lm(fun);
  lm.setXtol(1e-12);
  lm.setFtol(1e-14);
  Eigen::VectorXd p(1);
  p(0) = std::log(f.K_linearised);
  lm.minimize(p);
  f.iterations = static_cast<int>(lm.iterations());
  f.K = std::exp(p(0));
  f.K_literal_eq1 = literal_eq1_stiffness(f.K);
  Eigen::VectorXd r(a.size());
  fun(p, r);
  f.residuals.assign(r.data(), r.data() + r.size());
  f.rms_residual = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  f.max_abs_residual = r.cwiseAbs().maxCoeff();
  return f;
}

std::vector<double> phase_delay(const std::vector<double>& omega,
                                const std::vector<std::complex<double>>& h) {
  const std::size_t n = h.size();
  if (n < 2 || omega.size() != n) throw InputError("phase delay: need two or more samples");
  std::vector<double> phi(n);
  phi[0] = std::arg(h[0]);
  for (std::size_t k = 1; k < n; ++k) {
    double d = std::arg(h[k]) - std::arg(h[k - 1]);
    d -= 2.0 * kPi * std::round(d / (2.0 * kPi));
    phi[k] = phi[k - 1] + d;
  }
  std::vector<double> tau(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = k + 1 == n ? k : k + 1;
    tau[k] = -(phi[hi] - phi[lo]) / (omega[hi] - omega[lo]);
  }
  return tau;
}

AnalysisParams AnalysisParams::from_json(const json& j) {
  reject_unknown_keys(j, {"rho_kg_m3", "c_p_m_s", "band_fraction"}, "fit-ddt");
  AnalysisParams p;
  p.rho = require_positive(j, "rho_kg_m3", 1e5);
  p.c_p = require_positive(j, "c_p_m_s", 1e5);
  p.band_fraction = require_number(j, "band_fraction", 1e-4, 0.99);
  return p;
}

namespace {

std::vector<double> abs_of(const std::vector<std::complex<double>>& s) {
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

}  // namespace

json analyse(const JointWaves& w, const AnalysisParams& p) {
  const double Z = p.rho * p.c_p;
  const std::size_t n = w.frequency.size();
  std::vector<double> omega(n);
  for (std::size_t k = 0; k < n; ++k) omega[k] = 2.0 * kPi * w.frequency[k];
  const auto I = abs_of(w.input), T = abs_of(w.transmitted), R = abs_of(w.reflected);
  const auto T_ref = abs_of(w.reference_transmitted), I_R = abs_of(w.incident_at_reflected);
  const Band band = energy_band(w.frequency, I, p.band_fraction);

  std::vector<double> t_ratio(n), r_ratio(n), t_ref_ratio(n), r_ref_ratio(n), energy(n);
  for (std::size_t k = 0; k < n; ++k) {
    t_ratio[k] = T[k] / I[k];
    r_ratio[k] = R[k] / I[k];
    t_ref_ratio[k] = T[k] / T_ref[k];
    r_ref_ratio[k] = R[k] / I_R[k];
    energy[k] = t_ratio[k] * t_ratio[k] + r_ratio[k] * r_ratio[k];
  }
  const auto om = slice(omega, band);
  const Fit fT = fit_stiffness(om, slice(t_ratio, band), Z, Coefficient::kTransmission);
  const Fit fR = fit_stiffness(om, slice(r_ratio, band), Z, Coefficient::kReflection);
  const Fit fT_ref = fit_stiffness(om, slice(t_ref_ratio, band), Z, Coefficient::kTransmission);
  const Fit fR_ref = fit_stiffness(om, slice(r_ref_ratio, band), Z, Coefficient::kReflection);

  std::size_t peak = band.first;
  for (std::size_t k = band.first; k <= band.last; ++k)
    if (I[k] > I[peak]) peak = k;
  const double f_peak = w.frequency[peak], w_peak = omega[peak];

  // band energy coefficients: sqrt(sum |X|^2 / sum |I|^2) over the band
  double eI = 0.0, eT = 0.0, eR = 0.0, max_energy_error = 0.0, max_norm_error = 0.0;
  for (std::size_t k = band.first; k <= band.last; ++k) {
    eI += I[k] * I[k];
    eT += T[k] * T[k];
    eR += R[k] * R[k];
    max_energy_error = std::max(max_energy_error, std::abs(energy[k] - 1.0));
    max_norm_error = std::max(max_norm_error, std::abs(std::sqrt(energy[k]) - 1.0));
  }
  const double T_band = std::sqrt(eT / eI), R_band = std::sqrt(eR / eI);
  const double T_time = max_abs(w.transmitted_wave) / max_abs(w.input_wave);
  const double R_time = max_abs(w.reflected_wave) / max_abs(w.input_wave);

  // group delays: T/I less the travel time between the sections, and T over
  // the reference run's record at the same section (no travel time needed)
  std::vector<std::complex<double>> h_travel(n), h_ref(n);
  for (std::size_t k = 0; k < n; ++k) {
    h_travel[k] = w.transmitted[k] / w.input[k];
    h_ref[k] = w.transmitted[k] / w.reference_transmitted[k];
  }
  const double travel = (w.h_transmitted - w.h_input) / w.c_p;
  auto tg_travel = phase_delay(omega, h_travel);
  for (double& t : tg_travel) t -= travel;
  const auto tg_ref = phase_delay(omega, h_ref);
  std::vector<double> tg_pred(n), tg_pred_R(n);
  for (std::size_t k = 0; k < n; ++k) {
    tg_pred[k] = group_delay(omega[k], fT.K, Z);
    tg_pred_R[k] = group_delay(omega[k], fR.K, Z);
  }
  auto rms_diff = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (std::size_t k = band.first; k <= band.last; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
    return std::sqrt(s / static_cast<double>(band.last - band.first + 1));
  };

  json metrics = json::array({
      {{"name", "K_T"}, {"value", fT.K}, {"unit", "Pa/m"}},
      {{"name", "K_R"}, {"value", fR.K}, {"unit", "Pa/m"}},
      {{"name", "K_T_literal_eq1"}, {"value", fT.K_literal_eq1}, {"unit", "Pa/m"}},
      {{"name", "K_R_literal_eq1"}, {"value", fR.K_literal_eq1}, {"unit", "Pa/m"}},
      {{"name", "K_T_reference"}, {"value", fT_ref.K}, {"unit", "Pa/m"}},
      {{"name", "K_R_reference"}, {"value", fR_ref.K}, {"unit", "Pa/m"}},
      {{"name", "T_peak"}, {"value", t_ratio[peak]}, {"unit", "1"}},
      {{"name", "R_peak"}, {"value", r_ratio[peak]}, {"unit", "1"}},
      {{"name", "energy_norm_peak"}, {"value", std::sqrt(energy[peak])}, {"unit", "1"}},
      {{"name", "T_band"}, {"value", T_band}, {"unit", "1"}},
      {{"name", "R_band"}, {"value", R_band}, {"unit", "1"}},
      {{"name", "energy_norm_band"}, {"value", std::hypot(T_band, R_band)}, {"unit", "1"}},
      {{"name", "max_energy_error_band"}, {"value", max_energy_error}, {"unit", "1"}},
      {{"name", "residual_rms_T"}, {"value", fT.rms_residual}, {"unit", "1"}},
      {{"name", "residual_rms_R"}, {"value", fR.rms_residual}, {"unit", "1"}},
      {{"name", "band_f_lo"}, {"value", band.f_lo}, {"unit", "Hz"}},
      {{"name", "band_f_hi"}, {"value", band.f_hi}, {"unit", "Hz"}},
      {{"name", "group_delay_peak_travel"}, {"value", tg_travel[peak]}, {"unit", "s"}},
      {{"name", "group_delay_peak_reference"}, {"value", tg_ref[peak]}, {"unit", "s"}},
      {{"name", "group_delay_peak_predicted"}, {"value", tg_pred[peak]}, {"unit", "s"}},
  });
  return {
      {"Z_Pa_s_per_m", Z},
      {"rho_kg_m3", p.rho},
      {"c_p_m_s", p.c_p},
      {"band", {{"fraction", band.fraction}, {"f_lo_Hz", band.f_lo}, {"f_hi_Hz", band.f_hi},
                {"first_bin", band.first}, {"last_bin", band.last},
                {"definition", "contiguous bins around the input's spectral peak with |I| > "
                               "fraction * max|I|"}}},
      {"peak_frequency_Hz", f_peak},
      {"fit_T", fit_json(fT)},
      {"fit_R", fit_json(fR)},
      {"fit_T_reference", fit_json(fT_ref)},
      {"fit_R_reference", fit_json(fR_ref)},
      {"K_T_Pa_per_m", fT.K},
      {"K_R_Pa_per_m", fR.K},
      {"K_T_literal_eq1_Pa_per_m", fT.K_literal_eq1},
      {"K_R_literal_eq1_Pa_per_m", fR.K_literal_eq1},
      {"specific_stiffness_T_at_peak", fT.K / (w_peak * Z)},
      {"specific_stiffness_R_at_peak", fR.K / (w_peak * Z)},
      {"literal_eq1_note", "the printed Eq. 1, |T| = [4 (wZ/K)^2 + 1]^(-1/2), fits the same data "
                           "with K_lit = 4 K of the standard form [1 + (wZ/2K)^2]^(-1/2)"},
      {"coefficients",
       {{"at_peak", {{"T", t_ratio[peak]}, {"R", r_ratio[peak]},
                     {"norm", std::sqrt(energy[peak])}}},
        {"band_energy", {{"T", T_band}, {"R", R_band}, {"norm", std::hypot(T_band, R_band)}}},
        {"time_peak", {{"T", T_time}, {"R", R_time}, {"norm", std::hypot(T_time, R_time)}}}}},
      {"max_energy_error_band", max_energy_error},
      {"max_norm_error_band", max_norm_error},
      {"band_frequency_Hz", slice(w.frequency, band)},
      {"T_ratio", slice(t_ratio, band)},
      {"R_ratio", slice(r_ratio, band)},
      {"T_ratio_reference", slice(t_ref_ratio, band)},
      {"R_ratio_reference", slice(r_ref_ratio, band)},
      {"energy_R2_plus_T2", slice(energy, band)},
      {"group_delay_s",
       {{"measured_travel_time", slice(tg_travel, band)},
        {"measured_reference", slice(tg_ref, band)},
        {"predicted_K_T", slice(tg_pred, band)},
        {"predicted_K_R", slice(tg_pred_R, band)},
        {"rms_travel_minus_predicted", rms_diff(tg_travel, tg_pred)},
        {"rms_reference_minus_predicted", rms_diff(tg_ref, tg_pred)},
        {"at_peak", {{"measured_travel_time", tg_travel[peak]},
                     {"measured_reference", tg_ref[peak]},
                     {"predicted_K_T", tg_pred[peak]}}}}},
      {"metrics", metrics}};
}

}  // namespace bpm::ddt
