// Progress of a long run on stderr: step, simulated time, steps per second, ETA.
// A static stage (density-scaled, dt = 1 in scaled units) has no simulated
// time: it calls update(step), and its line leaves the time out.
#pragma once
#include <chrono>
#include <limits>
#include <string>

namespace bpm {

class Progress {
 public:
  Progress(std::string label, long total_steps, double interval_s = 2.0);
  // Cheap to call every step; prints at most once per interval.
  void update(long step, double sim_time) {
    if ((step & 255) == 0) maybe_print(step, sim_time);
  }
  void update(long step) { update(step, std::numeric_limits<double>::quiet_NaN()); }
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
