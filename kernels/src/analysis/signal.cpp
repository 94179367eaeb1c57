#include "bpm/analysis/signal.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>

namespace bpm {

std::string wave_motion(const Traces& t) {
  return t.meta.value("polarization", std::string("P")) == "S" ? "vx" : "vy";
}

std::size_t section_count(const Traces& t) {
  if (!t.meta.contains("sections") || !t.meta["sections"].is_array())
    throw InputError("the trace file's metadata has no 'sections' list");
  return t.meta["sections"].size();
}

double section_height(const Traces& t, std::size_t section) {
  return t.meta.at("sections").at(section).at("height_m").get<double>();
}

std::vector<double> section_average(const Traces& t, std::size_t section,
                                    const std::string& component) {
  const std::size_t probes = t.meta.at("sections").at(section).at("ball_ids").size();
  std::vector<double> avg(t.samples(), 0.0);
  for (std::size_t q = 0; q < probes; ++q) {
    const auto& ch = t.channel("s" + std::to_string(section) + "p" + std::to_string(q) + "_" +
                               component);
    for (std::size_t n = 0; n < avg.size(); ++n) avg[n] += ch[n] / static_cast<double>(probes);
  }
  return avg;
}

double probe_height(const Traces& t, std::size_t section) {
  return t.meta.at("sections").at(section).value("probe_height_m", section_height(t, section));
}

BoundaryReflection boundary_reflection(const Traces& run, const Traces& reference,
                                       std::size_t section, const std::string& component) {
  if (section >= section_count(run) || section >= section_count(reference))
    throw InputError("section " + std::to_string(section) + " is not in both trace files");
  if (run.dt != reference.dt || run.t0 != reference.t0)
    throw InputError("the run and the reference are not sampled alike (dt " +
                     std::to_string(run.dt) + " s against " + std::to_string(reference.dt) + " s)");
  if (std::abs(probe_height(run, section) - probe_height(reference, section)) > 1e-9)
    throw InputError("section " + std::to_string(section) +
                     " is not at the same height in the run and the reference");
  const auto v = section_average(run, section, component);
  const auto w = section_average(reference, section, component);
  BoundaryReflection r;
  for (std::size_t n = 0; n < std::min(v.size(), w.size()); ++n) {
    r.incident_peak = std::max(r.incident_peak, std::abs(w[n]));
    r.residual_peak = std::max(r.residual_peak, std::abs(v[n] - w[n]));
  }
  if (r.incident_peak == 0.0) throw InputError("the reference record carries no wave");
  r.reflection = r.residual_peak / r.incident_peak;
  return r;
}

// Vertex of the parabola through (-1, a), (0, b), (1, c): offset and value.
static std::pair<double, double> parabola_vertex(double a, double b, double c) {
  const double den = a - 2.0 * b + c;
  if (den == 0.0) return {0.0, b};
  const double off = 0.5 * (a - c) / den;
  return {off, b - 0.25 * (a - c) * off};
}

Peak find_peak(const std::vector<double>& v, double t0, double dt) {
  if (v.empty()) throw InputError("cannot find the peak of an empty signal");
  const auto k = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  if (k == 0 || k + 1 == v.size()) return {t0 + dt * k, v[k]};
  const auto [off, val] = parabola_vertex(v[k - 1], v[k], v[k + 1]);
  return {t0 + dt * (k + off), val};
}

std::vector<std::complex<double>> real_fft(const std::vector<double>& v) {
  const int n = static_cast<int>(v.size());
  std::vector<double> in(v);
  std::vector<std::complex<double>> out(n / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(n, in.data(), reinterpret_cast<fftw_complex*>(out.data()),
                                        FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  return out;
}

double xcorr_lag(const std::vector<double>& a, const std::vector<double>& b, double dt) {
  const std::size_t n = std::max(a.size(), b.size());
  std::size_t m = 1;
  while (m < 2 * n) m <<= 1;  // zero padding: no circular wrap-around
  std::vector<double> pa(m, 0.0), pb(m, 0.0);
  std::copy(a.begin(), a.end(), pa.begin());
  std::copy(b.begin(), b.end(), pb.begin());
  auto fa = real_fft(pa), fb = real_fft(pb);
  for (std::size_t k = 0; k < fa.size(); ++k) fa[k] = std::conj(fa[k]) * fb[k];
  std::vector<double> r(m);
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(m), reinterpret_cast<fftw_complex*>(fa.data()),
                                        r.data(), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  // r[k] is the correlation at lag k (k < m/2) or k - m (negative lags)
  const auto best = static_cast<std::size_t>(std::max_element(r.begin(), r.end()) - r.begin());
  const double prev = r[(best + m - 1) % m], next = r[(best + 1) % m];
  const double off = parabola_vertex(prev, r[best], next).first;
  const double lag = best < m / 2 ? static_cast<double>(best) : static_cast<double>(best) - m;
  return (lag + off) * dt;
}

std::vector<double> tukey_window(std::size_t n, double taper) {
  std::vector<double> w(n, 1.0);
  if (n < 2 || taper <= 0.0) return w;
  const double edge = 0.5 * taper * (n - 1);  // samples in each tapered end
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::min<double>(k, n - 1 - k);
    if (x < edge) w[k] = 0.5 * (1.0 - std::cos(kPi * x / edge));
  }
  return w;
}

}  // namespace bpm
