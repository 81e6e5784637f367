#pragma once
// The data of the sweep HTML report: the grid table, and every summary metric against every
// swept key (one line per combination of the other keys' values).
#include <nlohmann/json.hpp>
#include <vector>

#include "app/sweep_table.hpp"

namespace stemsim {

nlohmann::json sweep_report_data(const std::string& scenario, const std::vector<GridAxis>& axes,
                                 const std::vector<SweepRow>& rows);

}  // namespace stemsim
