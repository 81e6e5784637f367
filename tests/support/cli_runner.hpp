#pragma once
// Runs the built stemsim binary (or any shell command) and captures its exit code and output.
#include <string>
#include <vector>

namespace stemsim::test {

struct CliResult {
  int exit_code = -1;  // -1 if the command did not exit normally
  std::string output;  // stdout; with run_stemsim, stdout and stderr interleaved
  std::string err;     // stderr with run_stemsim_args; empty with run_stemsim
};

/// The path of the built stemsim binary.
std::string stemsim_binary();

/// Runs `command` through the shell; `output` gets its stdout.
CliResult run_command(const std::string& command);

/// Runs `stemsim <args>`: `args` is split by the shell, stderr goes into `output` (2>&1).
CliResult run_stemsim(const std::string& args);

/// Runs `stemsim` with each of `args` quoted as one word; stdout and stderr kept apart.
CliResult run_stemsim_args(const std::vector<std::string>& args);

}  // namespace stemsim::test
