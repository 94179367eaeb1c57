// Displacement Discontinuity Theory (DDT) at normal incidence, and the fit of
// a joint's specific stiffness K to measured transmission and reflection
// spectra (Resende et al. 2010, Sect. 1, Eq. 1-3; docs/ddt.md).
//
// Two identical half-spaces of impedance Z = rho c_p (Pa s/m) joined by a
// spring layer of specific stiffness K (Pa/m) (Schoenberg 1980; Pyrak-Nolte
// et al. 1990). With x = omega Z / (2K):
//   |T| = [1 + x^2]^(-1/2),   |R| = x |T|,   |R|^2 + |T|^2 = 1,
//   t_g = (2K/Z) / ((2K/Z)^2 + omega^2)                        (Eq. 3)
// t_g is d/d(omega) of the phase atan(x) of T = 2K / (2K - i omega Z).
//
// The printed Eq. 1 reads |T| = [4 (omega Z / K_lit)^2 + 1]^(-1/2). Equating
// it with the standard form, 4 (omega Z/K_lit)^2 = (omega Z / 2K)^2, gives
// 2/K_lit = 1/(2K), i.e. K_lit = 4 K: a stiffness read with the literal Eq. 1
// is four times the standard one for the same data. Only the standard form
// is consistent with Eq. 3 and with the linear-interface verification.
#pragma once
#include <complex>
#include <vector>

#include "bpm/core/params.hpp"

namespace bpm {

struct JointWaves;  // joint_waves.hpp

namespace ddt {

double transmission(double omega, double K, double Z);  // |T|
double reflection(double omega, double K, double Z);    // |R|
double group_delay(double omega, double K, double Z);   // s, Eq. 3
inline double literal_eq1_stiffness(double K_standard) { return 4.0 * K_standard; }

// The DDT inverted at one frequency (docs/ddt.md, "One frequency at a time"):
//   from |T|: x^2 = 1/|T|^2 - 1;  from |R|: x^2 = |R|^2 / (1 - |R|^2);  K = w Z / (2x),
// and how a measurement error carries into K:
//   d ln K / d|T| = 1 / (|T|^3 x^2),   d ln K / d|R| = -1 / (|R| (1 - |R|^2)).
// A ratio outside (0, 1) fits no finite K: NaN, which the caller leaves out.
struct OneFrequency {
  double K;            // Pa/m
  double sensitivity;  // d ln K / d(ratio), 1
};
OneFrequency stiffness_from_transmission(double omega, double T, double Z);
OneFrequency stiffness_from_reflection(double omega, double R, double Z);

// The band where the input carries energy: the contiguous run of bins around
// the spectral maximum where |I| > fraction * max|I|.
struct Band {
  std::size_t first = 0, last = 0;  // bin indices, inclusive
  double f_lo = 0.0, f_hi = 0.0;    // Hz
  double fraction = 0.0;
};
Band energy_band(const std::vector<double>& frequency, const std::vector<double>& amplitude,
                 double fraction);

enum class Coefficient { kTransmission, kReflection };

// Least-squares fit of K to measured ratios y_i = |T(w_i)|/|I(w_i)| (or the
// reflection ratios): minimises sum_i (model(w_i; K) - y_i)^2 with Eigen's
// Levenberg-Marquardt on ln K, started from the closed-form solution of the
// linearised problem (1/|T|^2 - 1 = (wZ/2)^2 / K^2).
struct Fit {
  double K = 0.0;                 // Pa/m, standard form
  double K_literal_eq1 = 0.0;     // Pa/m, = 4 K
  double K_linearised = 0.0;      // Pa/m, the starting value
  double rms_residual = 0.0;      // 1, sqrt(mean residual^2)
  double max_abs_residual = 0.0;  // 1
  std::vector<double> residuals;  // model - data, per band bin
  int iterations = 0;
};
Fit fit_stiffness(const std::vector<double>& omega, const std::vector<double>& ratio, double Z,
                  Coefficient which);

// Phase derivative -d(arg H)/d(omega) of a complex transfer function
// sampled at equally spaced omega (unwrapped, central differences).
std::vector<double> phase_delay(const std::vector<double>& omega,
                                const std::vector<std::complex<double>>& h);

// The whole analysis of fit-ddt (ddt_analysis.cpp): ratios over the band,
// K_T and K_R, the coefficients, energy balance and group delays, as JSON
// with "metrics". The headline basis is corrected for the rock's own path
// loss (each joint record over the intact run's record at the same
// section); the paper's basis (over the input section) is the second
// column, its metrics named *_input_section (docs/ddt.md).
struct AnalysisParams {
  double rho;            // kg/m^3, continuum density
  double c_p;            // m/s, the analysed wave's speed (c_s for an S wave)
  double band_fraction;  // 1, e.g. 0.1
  bool shear = false;    // the speed was given as "c_s_m_s": the waves must be an S wave's
  static AnalysisParams from_json(const json& j);
};
json analyse(const JointWaves& w, const AnalysisParams& p);

}  // namespace ddt
}  // namespace bpm
