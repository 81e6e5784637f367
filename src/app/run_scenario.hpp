#pragma once
// `stemsim run`: one scenario from build to outputs (interface.md "Outputs").
#include <filesystem>

#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"

namespace stemsim {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  int threads = 0;        // 0 = OpenMP default
  bool quiet = false;     // no progress line
};

struct RunOutcome {
  int exit_code = 0;      // 0, 1 (an expectation failed) or 3 (unstable)
  nlohmann::json summary;
};

/// Builds, runs and writes summary.json, stems.csv, sensors.csv, plots and the VTK series.
/// Throws InputError for bad input (exit code 2) before anything is written.
RunOutcome run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace stemsim
