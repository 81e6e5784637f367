#include "app/regress_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace stemsim {

std::string format_regress_table(const std::vector<RegressRun>& runs) {
  using Row = std::array<std::string, 6>;
  std::vector<Row> rows{{"scenario", "metric", "expected", "got", "tolerance", "pass"}};
  for (const RegressRun& run : runs) {
    for (const ExpectationResult& r : run.results) {
      rows.push_back({run.scenario.name, r.name, r.expected, r.error ? "-" : r.got, r.tolerance,
                      r.error ? "ERROR" : r.passed ? "PASS" : "FAIL"});
    }
  }
  std::array<std::size_t, 6> width{};
  for (const Row& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const Row& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += c + 1 < row.size() ? fmt::format("{:<{}}  ", row[c], width[c]) : row[c];
    }
    out += line + "\n";
  }
  for (const RegressRun& run : runs) {
    for (const ExpectationResult& r : run.results) {
      if (r.passed) continue;
      out += fmt::format("{} {}: {}\n", r.error ? "ERROR" : "FAIL", run.scenario.name, r.message);
    }
  }
  return out;
}

}  // namespace stemsim
