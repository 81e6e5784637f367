#pragma once
// `stemsim run`: one scenario from build to outputs (interface.md "Outputs"; README
// "Checkpoints and restart").
#include <filesystem>

#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"

namespace stemsim {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  int threads = 0;        // 0 = OpenMP default
  bool quiet = false;     // no progress line
  std::filesystem::path resume;  // a checkpoint of this scenario to continue ("" = none)
  std::filesystem::path from;    // a checkpoint whose stems this run starts from ("" = none)
};

struct RunOutcome {
  int exit_code = 0;      // 0, 1 (an expectation failed), 3 (unstable) or 4 (stopped by a signal)
  nlohmann::json summary;
};

/// Builds, runs and writes summary.json, stems.csv, sensors.csv, plots, the VTK series and
/// checkpoints. Throws InputError for bad input (exit code 2, also a checkpoint that does not
/// fit) before anything is written.
RunOutcome run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace stemsim
