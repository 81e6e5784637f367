#pragma once
// The data of the regress HTML report: the result table, and per scenario the force plots of
// its moving links and an overlay of each golden curve on its reference.
#include <nlohmann/json.hpp>
#include <vector>

#include "app/regress_run.hpp"

namespace stemsim {

nlohmann::json regress_report_data(const std::vector<RegressRun>& runs);

/// Every `stride`-th sample (and the last), at most `max_points` of them.
std::vector<double> thin_out(const std::vector<double>& v, std::size_t max_points);

}  // namespace stemsim
