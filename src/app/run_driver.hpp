#pragma once
// The run loop of `stemsim run`, as stages: start (fresh, --resume or --from), step, record
// (a sensors.csv row and a VTK frame, written as they come), checkpoint (the whole state and a
// partial summary.json), stop on SIGINT/SIGTERM, finish (the final outputs).
//
// Phases (settle, compress) hook in at `advance()`: the driver's own state is RunDriverState
// (checkpoint.hpp), saved in every checkpoint.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run_scenario.hpp"
#include "app/thread_choice.hpp"
#include "checkpoint/checkpoint.hpp"
#include "feed/fed_charge.hpp"
#include "feed/feed_schedule.hpp"
#include "feed/stroke_log.hpp"
#include "output/sensors_csv.hpp"
#include "output/vtk_series.hpp"
#include "sim/simulation.hpp"

namespace stemsim {

class PhasedRun;

class RunDriver {
 public:
  /// Builds the model and the start state; reads and checks a --resume/--from checkpoint.
  /// Throws InputError (exit 2) before anything is written.
  RunDriver(const Scenario& scenario, const RunOptions& options);
  ~RunDriver();

  /// Runs to the end (or to a stop signal, or instability) and writes the final outputs.
  RunOutcome run();

 private:
  void open_outputs(const std::optional<RunProgress>& resumed);
  void copy_earlier_frames(const RunProgress& resumed) const;
  /// Steps until the end, a stop signal or instability (SimulationUnstable escapes).
  void advance();
  void record();
  /// A baler's charges due by now (feed:), each placed among the stems there and the run
  /// continued on the grown model. Throws InputError when a charge finds no room.
  void feed_due_charges();
  /// The progress line's label: the phase and the stroke.
  std::string progress_label() const;
  /// Writes checkpoints/checkpoint-NNNNNN.ckpt and a partial summary.json.
  void write_checkpoint();
  RunProgress progress() const;
  nlohmann::json summary_document(double wall_seconds) const;
  double wall_seconds() const;
  RunOutcome finish(int exit_code, const std::string& failure);

  const Scenario& sc_;
  RunOptions options_;
  int threads_ = 1;
  ThreadChoice thread_choice_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<PhasedRun> phased_;  // phases, bulk measurement, quasi-static watch
  std::optional<FeedSchedule> feed_;     // a baler's feed (null without feed:)
  std::vector<FedCharge> charges_;       // the charges fed so far, in order
  std::unique_ptr<StrokeLog> strokes_;   // per-stroke results (with feed:)
  int most_charges_ = 0;                 // charges the run can get
  std::string feed_failure_;             // a charge that found no room (the run ends, exit 2)
  std::unique_ptr<SensorLog> log_;
  std::optional<SensorCsvFile> sensors_;
  std::optional<VtkSeries> vtk_;
  std::vector<Vec3> probe_start_;  // m
  double next_record_ = 0.0;       // s
  double next_checkpoint_ = 0.0;   // s (unused without output.checkpoint_every)
  std::int64_t checkpoints_written_ = 0;
  std::int64_t last_checkpoint_step_ = -1;
  RunDriverState driver_;
  int stop_signal_ = 0;            // SIGINT/SIGTERM received, 0 none
  double wall_before_ = 0.0;       // s, wall time of the run before a resume
  std::chrono::steady_clock::time_point start_;
  std::optional<RunProgress> resumed_;  // the run's outputs so far (--resume)
};

}  // namespace stemsim
