// Progress of a long run on stderr: step, simulated time, steps per second, ETA.
#pragma once
#include <chrono>
#include <string>

namespace bpm {

class Progress {
 public:
  Progress(std::string label, long total_steps, double interval_s = 2.0);
  // Cheap to call every step; prints at most once per interval.
  void update(long step, double sim_time) {
    if ((step & 255) == 0) maybe_print(step, sim_time);
  }
  void finish(long step, double sim_time);
  double elapsed_s() const;

 private:
  void maybe_print(long step, double sim_time);
  void print(long step, double sim_time);
  std::string label_;
  long total_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace bpm
