#pragma once
// The error a run stops with when it became unstable or unphysical (exit code 3).
#include <stdexcept>
#include <string>

namespace stemsim {

/// The run became unstable (NaN, energy blow-up) or a stem went through a machine part:
/// exit code 3. `segment` is the segment where it was found (-1: not one segment).
class SimulationUnstable : public std::runtime_error {
 public:
  SimulationUnstable(double time, int segment, const std::string& what)
      : std::runtime_error(what), time_(time), segment_(segment) {}
  double time() const { return time_; }
  int segment() const { return segment_; }

 private:
  double time_;
  int segment_;
};

}  // namespace stemsim
