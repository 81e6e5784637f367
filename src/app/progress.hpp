#pragma once
// Progress line on a terminal: simulated time, steps/s, ETA (interface.md).
#include <chrono>
#include <cstdint>

namespace stemsim {

class ProgressLine {
 public:
  /// Shown only when `enabled` and stdout is a terminal.
  ProgressLine(bool enabled, double duration);
  void update(double time, std::int64_t steps);
  void finish();

 private:
  bool enabled_;
  double duration_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace stemsim
