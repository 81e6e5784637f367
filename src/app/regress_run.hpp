#pragma once
// What `stemsim regress` knows about one scenario: where it ran, how the run ended and the
// result of each of its expectations. Filled by regress_command, read by the table, JUnit and
// report writers.
#include <filesystem>
#include <string>
#include <vector>

#include "app/expectation_check.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

struct RegressRun {
  std::filesystem::path file;     // the scenario file
  Scenario scenario;
  std::filesystem::path out_dir;  // its outputs
  int run_exit = 0;               // exit code of `stemsim run` (0, 1, 2, 3, ...)
  std::string log;                // what the run printed (stdout + stderr)
  double seconds = 0.0;           // wall time of the run
  std::vector<ExpectationResult> results;  // one per `expect` entry, in file order
  bool bad_input = false;         // a metric, column or reference that does not exist
};

inline int count_failed(const RegressRun& r) {
  int n = 0;
  for (const auto& x : r.results) n += (!x.passed && !x.error) ? 1 : 0;
  return n;
}
inline int count_errors(const RegressRun& r) {
  int n = 0;
  for (const auto& x : r.results) n += x.error ? 1 : 0;
  return n;
}

}  // namespace stemsim
