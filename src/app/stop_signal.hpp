#pragma once
// SIGINT and SIGTERM during a run: the handler only raises a flag; the run loop finishes its
// step, writes everything and a checkpoint, and ends with kExitStopped (README "Exit codes").
#include <csignal>

namespace stemsim {

/// Exit code of a run stopped by SIGINT or SIGTERM (outputs complete up to the stop, and a
/// checkpoint to resume from).
constexpr int kExitStopped = 4;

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
