#pragma once
// `stemsim regress --update`: rewrites each scenario's expected values and reference curves
// from its finished run. Values are edited in place in the YAML file (comments and layout
// kept); reference CSVs are rewritten from the run's sensors.csv columns. Ranges (min/max) are
// bounds, not recordings: they are kept.
#include <string>
#include <vector>

#include "app/regress_run.hpp"

namespace stemsim {

/// Applies the updates for one finished run and returns one line per change ("old -> new").
/// Throws InputError when a metric or column does not exist.
std::vector<std::string> update_expectations(const RegressRun& run);

/// The shortest decimal text of `value` (4 to 17 significant digits) that stays within 1 % of
/// `tolerance` of it; the exact round-trip text when the tolerance is 0.
std::string update_text(double value, double tolerance);

}  // namespace stemsim
