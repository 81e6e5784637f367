#pragma once
// The run loop's part of phases, bulk measurement and the quasi-static watch (README "Phases",
// "Bulk compression", "Quasi-static control"): which phase runs, the extra sensors.csv
// columns, and what summary.json and the plots get at the end. run_scenario.cpp drives it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulk/bulk_meter.hpp"
#include "bulk/bulk_report.hpp"
#include "phases/phase_controller.hpp"
#include "phases/quasi_static_watch.hpp"
#include "sim/simulation.hpp"

namespace stemsim {

class PhasedRun {
 public:
  /// Before the Simulation exists: whether the motions run in the first phase.
  static bool first_phase_runs(const Scenario& scenario);
  /// Before the Simulation exists: the first phase's added global damping (1/s).
  static double first_phase_damping(const Scenario& scenario);

  /// Throws InputError for a bad `bulk.link`.
  PhasedRun(const Scenario& scenario, const Simulation& sim);

  /// sensors.csv columns after the link columns (none without phases, bulk or a bound).
  const std::vector<std::string>& extra_columns() const { return columns_; }
  /// Their values now (and the bulk series for the report); `phase` is the phase of the last
  /// step, so the record at a phase's end belongs to that phase.
  std::vector<double> record(const Simulation& sim);

  /// After each step: quasi-static watch, phase ends, motions on or off. False: the run is over.
  bool after_step(Simulation& sim);

  /// For the progress line: "settle 1/3" (empty without phases) and the latest end time (s).
  std::string progress_label() const;
  double latest_end() const { return phases_.latest_end(); }
  std::size_t phase_index() const { return phases_.phase_index(); }

  /// Warnings for the log and summary.json `extra.warnings`.
  std::vector<std::string> warnings(double mass_scaling) const;
  /// Adds `phases`, `quasi_static`, `bulk_density`, `faborode`, `relaxation`, `bulk` to doc.
  void summarize(nlohmann::json& doc) const;
  void write_plots(const std::filesystem::path& out_dir) const;

  /// The bulk meter of the `bulk:` block (null without one).
  const BulkMeter* bulk_meter() const { return bulk_ ? &*bulk_ : nullptr; }

  /// While the run goes on (the loop's condition; false at once for a finished run resumed).
  bool running(const Simulation& sim) const { return phases_.running(sim.state()); }
  /// Everything above for a checkpoint (RunDriverState::extra), and back.
  nlohmann::json save() const;
  void restore(const nlohmann::json& saved);

 private:
  bool has_phases_;
  PhaseController phases_;
  QuasiStaticWatch watch_;
  std::optional<BulkMeter> bulk_;
  BulkSeries series_;
  std::vector<std::string> columns_;
  std::vector<std::string> phase_names_;
  // Phase of the last step (a record at a phase's end belongs to the phase that ended).
  std::size_t step_phase_ = 0;
  bool step_running_ = true;
  int bulk_stems_behind_ = 0;
  double bulk_mass_total_ = 0.0, bulk_mass_ahead_ = 0.0;
};

}  // namespace stemsim
