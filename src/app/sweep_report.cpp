#include "app/sweep_report.hpp"

#include <fmt/format.h>

#include <charconv>
#include <map>
#include <set>

namespace stemsim {
namespace {

using nlohmann::json;

// Numeric positions of an axis' values: the numbers themselves, or 0, 1, 2, ... if any value
// is not a number (the axis label then lists them).
std::vector<double> positions(const GridAxis& axis, bool& numeric) {
  std::vector<double> out;
  numeric = true;
  for (const std::string& v : axis.values) {
    double x = 0.0;
    const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc() || p != v.data() + v.size()) numeric = false;
    out.push_back(x);
  }
  if (!numeric)
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<double>(i);
  return out;
}

std::string status_class(const std::string& status) {
  return status == "done" ? "pass" : status == "expectation failed" ? "fail" : "error";
}

}  // namespace

json sweep_report_data(const std::string& scenario, const std::vector<GridAxis>& axes,
                       const std::vector<SweepRow>& rows) {
  std::set<std::string> metric_keys;
  for (const SweepRow& r : rows)
    for (const auto& [k, v] : r.metrics) metric_keys.insert(k);
  // The table: grid values, status and the metrics that differ between combinations.
  std::vector<std::string> varying;
  for (const std::string& k : metric_keys) {
    std::set<double> seen;
    for (const SweepRow& r : rows)
      if (const auto it = r.metrics.find(k); it != r.metrics.end()) seen.insert(it->second);
    if (seen.size() > 1 && k.rfind("stage_time", 0) != 0 && k != "wall_time" &&
        k != "segment_steps_per_second")
      varying.push_back(k);
  }
  json columns = json::array({"index"});
  for (const GridAxis& a : axes) columns.push_back(a.key);
  columns.push_back("status");
  for (const std::string& k : varying) columns.push_back(k);
  json table_rows = json::array();
  for (const SweepRow& r : rows) {
    json cells = json::array({std::to_string(r.combination.index)});
    for (const auto& kv : r.combination.values) cells.push_back(kv.second);
    cells.push_back(r.status);
    for (const std::string& k : varying) {
      const auto it = r.metrics.find(k);
      cells.push_back(it == r.metrics.end() ? "" : fmt::format("{:.6g}", it->second));
    }
    table_rows.push_back({{"cells", cells}, {"status", status_class(r.status)}});
  }
  json sections = json::array();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    bool numeric = true;
    const std::vector<double> x_of = positions(axes[a], numeric);
    std::map<std::string, double> x_by_value;
    for (std::size_t i = 0; i < axes[a].values.size(); ++i) x_by_value[axes[a].values[i]] = x_of[i];
    std::string x_label = axes[a].key;
    if (!numeric) {
      x_label += " (";
      for (std::size_t i = 0; i < axes[a].values.size(); ++i)
        x_label += fmt::format("{}{}={}", i ? ", " : "", i, axes[a].values[i]);
      x_label += ")";
    }
    json plots = json::array();
    for (const std::string& metric : metric_keys) {
      // One series per combination of the other axes' values, in row order.
      std::map<std::string, json> by_rest;
      std::vector<std::string> order;
      for (const SweepRow& r : rows) {
        const auto it = r.metrics.find(metric);
        if (it == r.metrics.end()) continue;
        std::string rest;
        for (std::size_t b = 0; b < r.combination.values.size(); ++b) {
          if (b == a) continue;
          rest += (rest.empty() ? "" : " ") + r.combination.values[b].first + "=" +
                  r.combination.values[b].second;
        }
        if (!by_rest.count(rest)) {
          by_rest[rest] = {{"name", rest.empty() ? metric : rest}, {"x", json::array()},
                           {"y", json::array()}, {"points", true}};
          order.push_back(rest);
        }
        by_rest[rest]["x"].push_back(x_by_value[r.combination.values[a].second]);
        by_rest[rest]["y"].push_back(it->second);
      }
      json series = json::array();
      for (const std::string& k : order) series.push_back(by_rest[k]);
      plots.push_back({{"title", metric + " vs " + axes[a].key},
                       {"x_label", x_label},
                       {"y_label", metric},
                       {"series", series}});
    }
    sections.push_back({{"title", "every metric against " + axes[a].key}, {"plots", plots}});
  }
  return json{{"title", "stemsim sweep: " + scenario},
              {"subtitle", fmt::format("{} combinations (stemsim {})", rows.size(), STEMSIM_VERSION)},
              {"table", {{"columns", columns}, {"rows", table_rows}, {"status_column", axes.size() + 1}}},
              {"sections", sections}};
}

}  // namespace stemsim
