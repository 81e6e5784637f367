#include "app/sweep_table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <set>

namespace stemsim {
namespace {

void flatten(const nlohmann::json& node, const std::string& prefix, std::map<std::string, double>& out) {
  if (node.is_object()) {
    for (const auto& [k, v] : node.items()) {
      if (prefix.empty() && k == "expect") continue;
      flatten(v, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) flatten(node[i], prefix + "." + std::to_string(i), out);
  } else if (node.is_boolean()) {
    out[prefix] = node.get<bool>() ? 1.0 : 0.0;
  } else if (node.is_number()) {
    out[prefix] = node.get<double>();
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::map<std::string, double> summary_numbers(const nlohmann::json& summary) {
  std::map<std::string, double> out;
  flatten(summary, "", out);
  return out;
}

std::string format_sweep_csv(const std::vector<GridAxis>& axes, const std::vector<SweepRow>& rows) {
  std::set<std::string> metric_keys;
  for (const SweepRow& r : rows)
    for (const auto& [k, v] : r.metrics) metric_keys.insert(k);
  std::string out = "index,folder";
  for (const GridAxis& a : axes) out += "," + csv_field(a.key);
  out += ",status";
  for (const std::string& k : metric_keys) out += "," + csv_field(k);
  out += "\n";
  for (const SweepRow& r : rows) {
    out += fmt::format("{},{}", r.combination.index, csv_field(r.combination.folder));
    for (const auto& [k, v] : r.combination.values) out += "," + csv_field(v);
    out += "," + csv_field(r.status);
    for (const std::string& k : metric_keys) {
      const auto it = r.metrics.find(k);
      out += it == r.metrics.end() ? "," : fmt::format(",{}", it->second);
    }
    out += "\n";
  }
  return out;
}

std::optional<nlohmann::json> read_finished_summary(const std::filesystem::path& folder) {
  std::ifstream in(folder / "summary.json");
  if (!in) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object() || !j.contains("scenario") || !j.contains("steps")) return std::nullopt;
    // A partial summary (written at each checkpoint, or by a stopped run) is not finished.
    if (j.contains("complete") && j["complete"] == false) return std::nullopt;
    return j;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace stemsim
