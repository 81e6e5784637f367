#pragma once
// Checks one `expect:` entry of a scenario against a finished run: its summary document and
// (for golden curves) its sensors.csv. Shared by `run` and `regress`.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/csv_table.hpp"
#include "app/golden_curve.hpp"
#include "core/input_error.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

struct ExpectationResult {
  std::string name;       // the metric, or "<curve> vs <x>"
  std::string expected;   // as text: "30.5", "[0, 0.02]", "golden.csv"
  std::string got;        // as text: "30.2", "rms 0.3 %, max 0.8 %"
  std::string tolerance;  // as text: "rel 0.02", "abs 1e-06", "rms 0.01, max 0.03"
  bool passed = false;
  std::string message;    // why it failed ("expected ..., got ..."); empty when passed
  bool error = false;     // could not be checked (bad input, run failed): message says why
  std::optional<double> value;            // Value, Range: the metric
  std::optional<CurveComparison> curve;   // Curve
};

/// The two curves of a golden-curve expectation: the run's and the reference's.
struct CurvePair {
  std::vector<double> run_x, run_y, ref_x, ref_y;
};

/// Reads the run's columns from `sensors` and the reference CSV. Throws InputError (exit 2)
/// naming the scenario line and the column when a column or the reference does not exist.
/// With `reference_optional`, a missing reference file gives empty ref_x/ref_y.
CurvePair load_curves(const ExpectSpec& spec, const CsvTable* sensors, bool reference_optional);

/// Throws InputError naming the scenario file, line and key when the metric or a column does
/// not exist (never a pass).
ExpectationResult check_expectation(const ExpectSpec& spec, const nlohmann::json& summary,
                                    const CsvTable* sensors);

/// The run's number for a Value/Range metric; throws InputError as above when missing.
double metric_value(const ExpectSpec& spec, const nlohmann::json& summary);

struct ExpectationOutcome {
  std::vector<ExpectationResult> results;  // those that could be checked, in order
  nlohmann::json json = nlohmann::json::array();  // summary.json `expect` (errors included)
  bool all_passed = true;
  std::optional<InputError> error;  // the first missing metric / column, if any
};

/// Checks every expectation of `scenario` against the summary document and out_dir/sensors.csv.
ExpectationOutcome check_run_expectations(const Scenario& scenario, const nlohmann::json& summary,
                                          const std::filesystem::path& out_dir);

/// The result as it goes into summary.json `expect` and the report.
nlohmann::json to_json(const ExpectSpec& spec, const ExpectationResult& r);

/// A number as the tables print it (6 significant digits).
std::string format_number(double x);

}  // namespace stemsim
