#pragma once
// The subcommands of the stemsim command line.
#include <string>
#include <vector>

namespace stemsim {

struct RunCommand {
  std::string scenario;
  std::string out_dir = "out";
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  std::string resume;  // --resume CHECKPOINT
  std::string from;    // --from CHECKPOINT
};
/// Exit code 0, 1 (expectation failed), 3 (unstable), 4 (stopped by SIGINT/SIGTERM); throws
/// InputError (2).
int run_command(const RunCommand& cmd);

struct CheckCommand {
  std::string scenario;
  std::vector<std::string> overrides;
};
/// Parses, resolves files, builds the model and prints the plan; exit 0 or throws.
int check_command(const CheckCommand& cmd);

struct RegressCommand {
  std::vector<std::string> paths;
  std::string out_dir = "regress-out";
  int threads = 0;      // per run; 0 = the cores shared out over the jobs
  int jobs = 1;         // runs at a time
  std::string junit;    // JUnit XML file ("" = none)
  std::string report;   // HTML report file ("" = none)
  bool update = false;  // rewrite expected values and reference curves from this run
  bool quiet = false;
};
/// Runs every scenario with an expect: block; exit 1 when any expectation fails, 2 on bad
/// input (also a metric, column or reference that does not exist).
int regress_command(const RegressCommand& cmd);

}  // namespace stemsim
