#pragma once
// DIR/sweep.csv of `stemsim sweep`: one row per combination with its grid values, how its run
// ended and every number of its summary.json (dotted keys, as `expect:` names them).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/sweep_grid.hpp"

namespace stemsim {

/// Every number (and boolean, as 0/1) in a summary document by dotted key, except the
/// `expect` results; arrays by index ("strokes.0.peak_force").
std::map<std::string, double> summary_numbers(const nlohmann::json& summary);

struct SweepRow {
  Combination combination;
  std::string status;  // "done", "expectation failed", "unstable", "failed (exit N)", "missing"
  std::map<std::string, double> metrics;
};

/// The CSV text: index, folder, one column per grid key, status, then the union of all metric
/// keys (sorted); a metric a row lacks is empty.
std::string format_sweep_csv(const std::vector<GridAxis>& axes, const std::vector<SweepRow>& rows);

/// The summary.json of a finished combination; nullopt when it is missing or incomplete.
std::optional<nlohmann::json> read_finished_summary(const std::filesystem::path& folder);

}  // namespace stemsim
