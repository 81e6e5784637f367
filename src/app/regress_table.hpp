#pragma once
// The regress result table on stdout: scenario, metric, expected, got, tolerance, pass.
#include <string>
#include <vector>

#include "app/regress_run.hpp"

namespace stemsim {

/// Aligned plain-text table, one row per expectation, then the failure messages.
std::string format_regress_table(const std::vector<RegressRun>& runs);

}  // namespace stemsim
