#pragma once
// `stemsim sweep` (interface.md "Regression, sweeps, reports"): a grid of independent runs of
// one scenario, one folder per combination, DIR/sweep.csv over the grid, resumable.
#include <string>
#include <vector>

namespace stemsim {

struct SweepCommand {
  std::string scenario;
  std::vector<std::string> grid;  // "key=v1,v2,..." per axis
  std::string out_dir;
  int jobs = 1;
  int threads = 0;     // per run; 0 = the cores shared out over the jobs
  bool list = false;   // print the combinations, run nothing
  int index = -1;      // run only this combination (a job array task)
  std::string report;  // HTML report file ("" = none)
  bool quiet = false;
};

/// Exit 0 when every combination finished (failed expectations are recorded, not errors),
/// 3 when a run became unstable, 2 on bad input (a bad key or value in any combination is
/// found before anything runs).
int sweep_command(const SweepCommand& cmd);

}  // namespace stemsim
