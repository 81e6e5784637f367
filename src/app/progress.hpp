#pragma once
// Progress line on a terminal: simulated time, steps/s, ETA (interface.md).
#include <chrono>
#include <cstdint>
#include <string>

namespace stemsim {

class ProgressLine {
 public:
  /// Shown only when `enabled` and stdout is a terminal.
  /// A resumed run starts at `start_time` (s) and `start_step`: rates and ETA count from there.
  ProgressLine(bool enabled, double duration, double start_time = 0.0, std::int64_t start_step = 0);
  /// `phase`: shown before the time when not empty ("settle 1/3"); `end` (s, > 0): the
  /// latest end of the run now known (phases that end on a criterion count at their max_time).
  void update(double time, std::int64_t steps, const std::string& phase = {}, double end = 0.0);
  void finish();

 private:
  bool enabled_;
  double duration_;
  double start_time_;
  std::int64_t start_step_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace stemsim
