#pragma once
// The phases of a run (README "Phases"): a settle phase that ends on an energy criterion, a
// compression that runs the machine motions for a duration, a hold for relaxation, ... The run
// loop asks after every step whether the current phase is over; the controller then starts the
// next one (motions run or hold) or ends the run. Without `phases:` the run is one phase of
// simulation.duration with the motions running.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/state.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

/// kinetic / elastic energy (J/J); +inf when there is kinetic but no elastic energy, 0 when
/// there is neither.
double kinetic_to_elastic(const EnergyLedger& energy);

/// What happened in one phase, for summary.json `phases`.
struct PhaseRecord {
  std::string name;
  double start = 0.0, end = 0.0;  // s of simulated time
  std::string ended_by;           // "duration", "kinetic_to_elastic", "max_time", "run_end"
  double kinetic_to_elastic = 0.0;  // at the end
  bool motions_run = true;
};

class PhaseController {
 public:
  /// `phases` empty: one phase "run" of `duration`. `duration` (s) caps the whole run;
  /// `time_step` (s) rounds the phase ends to whole steps.
  PhaseController(std::vector<PhaseSpec> phases, double duration, double time_step);

  /// Whether the machine motions run in the current phase.
  bool motions_run() const;
  /// Global damping (1/s) the current phase adds.
  double damping() const;
  /// Checks the current phase's end after a step at `state`; moves to the next phase when it is
  /// over. Returns true while the run goes on.
  bool advance(const State& state);
  bool finished() const { return current_ >= phases_.size(); }
  /// False once the run is over at `state` (finished, or at the run's cap).
  bool running(const State& state) const {
    return !finished() && state.time < duration_ - 0.5 * step_of(state);
  }

  /// The controller's progress (current phase, its start, the records and warnings so far)
  /// for a checkpoint, and back.
  nlohmann::json save() const;
  void restore(const nlohmann::json& saved);

  std::size_t phase_index() const { return current_; }
  std::size_t phase_count() const { return phases_.size(); }
  const std::string& phase_name() const;
  /// Start time (s) of the current phase.
  double phase_start() const { return start_; }
  /// Latest time (s) the run can end: the current phase at its limit plus every later one at
  /// its duration or max_time (for the ETA).
  double latest_end() const;

  const std::vector<PhaseRecord>& records() const { return records_; }
  /// One line per phase that ended by max_time instead of its energy criterion.
  std::vector<std::string> warnings() const { return warnings_; }

 private:
  void end_phase(const State& state, const std::string& why);

  std::vector<PhaseSpec> phases_;
  double duration_, time_step_;
  /// The step the state takes next (adaptive steps vary), else the model's.
  double step_of(const State& state) const { return state.time_step > 0.0 ? state.time_step : time_step_; }
  std::size_t current_ = 0;
  double start_ = 0.0;
  std::vector<PhaseRecord> records_;
  std::vector<std::string> warnings_;
};

}  // namespace stemsim
