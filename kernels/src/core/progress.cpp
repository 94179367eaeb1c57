#include "bpm/core/progress.hpp"

#include <cmath>
#include <cstdio>

namespace bpm {

Progress::Progress(std::string label, long total_steps, double interval_s)
    : label_(std::move(label)), total_(total_steps), interval_(interval_s),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::maybe_print(long step, double sim_time) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  print(step, sim_time);
}

void Progress::print(long step, double sim_time) {
  const double el = elapsed_s();
  const double rate = el > 0.0 ? step / el : 0.0;
  const double eta = rate > 0.0 ? (total_ - step) / rate : 0.0;
  if (!std::isnan(sim_time))  // a dynamic run: its simulated time
    std::fprintf(stderr, "[%s] step %ld/%ld  t = %.4e s  %.0f steps/s  ETA %.1f s\n",
                 label_.c_str(), step, total_, sim_time, rate, eta);
  else  // static: the steps are not time; the ETA is that of the step limit
    std::fprintf(stderr, "[%s] step %ld/%ld (static)  %.0f steps/s  ETA %.1f s at most\n",
                 label_.c_str(), step, total_, rate, eta);
}

void Progress::finish(long step, double sim_time) {
  print(step, sim_time);
}

}  // namespace bpm
