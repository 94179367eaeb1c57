#include "bpm/scenarios/wave_record.hpp"

#include <string>

#include "bpm/core/progress.hpp"

namespace bpm {

void WaveRecord::start(Traces& t, double dt, long n_steps, bool shear) const {
  for (std::size_t k = 0; k < balls.size(); ++k)
    for (std::size_t c = 0; c < balls[k].size(); ++c) {
      // appended, not "s" + ...: GCC 12 warns falsely (-Wrestrict) on that operator+
      std::string base = "s";
      base += std::to_string(k) + "p" + std::to_string(c);
      t.names.push_back(base + "_vy");
      t.names.push_back(base + "_vx");
    }
  t.names.push_back(shear ? "input_vx" : "input_vy");
  t.dt = dt * every;
  t.t0 = 0.5 * dt;
  t.data.assign(t.names.size(), std::vector<double>());
  for (auto& channel : t.data) channel.reserve(n_steps / every + 1);
}

void WaveRecord::take(Traces& t, const Particles& p, double input) const {
  std::size_t c = 0;
  for (const auto& row : balls)
    for (const auto i : row) {
      t.data[c++].push_back(p.vy[i]);
      t.data[c++].push_back(p.vx[i]);
    }
  t.data[c].push_back(input);
}

void WaveRecord::run(Stepper& stepper, Traces& t, const Ricker& input, long n_steps, double dt,
                     double t_on, const std::string& label, bool show_progress,
                     const std::function<void(long, double)>& after_step) const {
  Progress progress(label, n_steps);
  const Particles& p = stepper.model().particles;
  for (long k = 0; k < n_steps; ++k) {
    const double t_half = stepper.time() + 0.5 * dt - t_on;
    stepper.step();
    if (due(k)) take(t, p, input(t_half));
    after_step(k, t_half);
    if (show_progress) progress.update(k, stepper.time());
  }
  if (show_progress) progress.finish(n_steps, stepper.time());
}

}  // namespace bpm
