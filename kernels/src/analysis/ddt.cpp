#include "bpm/analysis/ddt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <eigen3/Eigen/Dense>
#include <eigen3/unsupported/Eigen/LevenbergMarquardt>

#include "bpm/analysis/fit_status.hpp"
#include "bpm/analysis/joint_waves.hpp"
#include "bpm/core/state.hpp"
#include "bpm/core/stepper.hpp"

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

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

OneFrequency stiffness_from_transmission(double omega, double T, double Z) {
  if (!(T > 0.0 && T < 1.0)) return {kNaN, kNaN};
  const double x2 = 1.0 / (T * T) - 1.0;
  return {omega * Z / (2.0 * std::sqrt(x2)), 1.0 / (T * T * T * x2)};
}

OneFrequency stiffness_from_reflection(double omega, double R, double Z) {
  if (!(R > 0.0 && R < 1.0)) return {kNaN, kNaN};
  const double x2 = R * R / (1.0 - R * R);
  return {omega * Z / (2.0 * std::sqrt(x2)), -1.0 / (R * (1.0 - R * R))};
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
  std::size_t usable = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double y = ratio[i];
    if (!(y > 0.0 && y < 1.0)) continue;
    ++usable;
    const double g = which == Coefficient::kTransmission ? 1.0 / (y * y) - 1.0
                                                         : y * y / (1.0 - y * y);
    num += a[i] * a[i] * g;
    den += std::pow(a[i], 4);
  }
  // |T| = 1 or |R| = 0 in every bin is a joint that is not there (K = inf),
  // e.g. a reference run that is the joint run itself: no K fits it.
  if (usable == 0)
    throw SimulationError(std::string("DDT fit of K_") +
                          (which == Coefficient::kTransmission ? "T" : "R") + ": none of the " +
                          std::to_string(ratio.size()) + " band ratios lies in (0, 1) (first = " +
                          number_text(ratio.front()) +
                          "): the joint is not seen; is the reference the joint run itself?");
  Fit f;
  f.K_linearised = (num > 0.0 && den > 0.0) ? std::sqrt(den / num) : a[a.size() / 2];
  DdtResiduals fun{a, ratio, which};
  Eigen::LevenbergMarquardt<DdtResiduals> lm(fun);
  lm.setXtol(1e-12);
  lm.setFtol(1e-14);
  Eigen::VectorXd p(1);
  p(0) = std::log(f.K_linearised);
  require_fit_converged(lm.minimize(p), static_cast<long>(lm.nfev()),
                        std::string("DDT fit of K_") +
                            (which == Coefficient::kTransmission ? "T" : "R"));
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
  reject_unknown_keys(j, {"rho_kg_m3", "c_p_m_s", "c_s_m_s", "band_fraction"}, "fit-ddt");
  AnalysisParams p;
  p.rho = require_positive(j, "rho_kg_m3", 1e5);
  const auto speed = require_wave_speed(j);
  p.c_p = speed.m_s;
  p.shear = speed.shear;
  p.band_fraction = require_number(j, "band_fraction", 1e-4, 0.99);
  return p;
}

// analyse() is in ddt_analysis.cpp.

}  // namespace bpm::ddt
