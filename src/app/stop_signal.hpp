#pragma once
// SIGINT and SIGTERM during a run: the handler only raises a flag; the run loop finishes its
// step, writes everything and a checkpoint, and ends with kExitStopped (core/input_error.hpp).
#include <csignal>

namespace stemsim {

/// Installs the handlers for its lifetime and restores the previous ones after.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal received (SIGINT or SIGTERM), 0 if none.
  static int received();

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace stemsim
