#include "output/summary_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "core/atomic_file.hpp"

namespace stemsim {
namespace {

using nlohmann::json;

// nlohmann writes NaN/inf as null anyway; doing it here keeps the in-memory document equal to
// what a reader gets back.
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json expect_to_json(const ExpectResult& e) {
  return json{{"metric", e.metric},
              {"value", e.value ? number(*e.value) : json(nullptr)},
              {"expected", number(e.expected)},
              {"rel_tol", number(e.rel_tol)},
              {"abs_tol", number(e.abs_tol)},
              {"passed", e.passed}};
}

json number_map(const std::map<std::string, double>& values) {
  json out = json::object();
  for (const auto& [key, value] : values) out[key] = number(value);
  return out;
}

// The child of an object (by key) or array (by decimal index); nullptr if there is none.
const json* child_of(const json& node, std::string_view key) {
  if (node.is_object()) {
    const auto it = node.find(std::string(key));
    return it != node.end() ? &*it : nullptr;
  }
  if (node.is_array()) {
    std::size_t index = 0;
    const auto [ptr, ec] = std::from_chars(key.data(), key.data() + key.size(), index);
    if (ec == std::errc() && ptr == key.data() + key.size() && index < node.size()) {
      return &node[index];
    }
  }
  return nullptr;
}

// Resolves the dotted `path` below `node`, trying the longest head first so that a key may
// itself contain dots ("peak_force.arm.left" with link "arm.left").
const json* find_dotted(const json& node, std::string_view path) {
  if (path.empty()) return &node;
  if (path.front() == '.' || path.back() == '.') return nullptr;
  std::vector<std::size_t> ends{path.size()};
  for (std::size_t dot = path.rfind('.'); dot != std::string_view::npos && dot > 0;
       dot = path.rfind('.', dot - 1)) {
    ends.push_back(dot);
  }
  for (const std::size_t end : ends) {
    const json* child = child_of(node, path.substr(0, end));
    if (child == nullptr) continue;
    const std::string_view rest = end < path.size() ? path.substr(end + 1) : std::string_view{};
    if (const json* found = find_dotted(*child, rest)) return found;
  }
  return nullptr;
}

}  // namespace

json summary_to_json(const Summary& s) {
  const double segment_steps_per_second =
      s.wall_time > 0.0
          ? static_cast<double>(s.segments) * static_cast<double>(s.steps) / s.wall_time
          : 0.0;
  json energy{{"kinetic", number(s.energy.kinetic)},
              {"elastic", number(s.energy.elastic)},
              {"dissipated",
               {{"damping", number(s.energy.damping)},
                {"friction", number(s.energy.friction)},
                {"plastic", number(s.energy.plastic)},
                {"fracture", number(s.energy.fracture)}}},
              {"external_work", number(s.energy.external_work)},
              {"balance_error", number(s.energy.balance_error)}};
  json expect = json::array();
  for (const ExpectResult& e : s.expect) expect.push_back(expect_to_json(e));
  json out{{"scenario", s.scenario},
           {"version", s.version},
           {"time_step", number(s.time_step)},
           {"time_step_limit", number(s.time_step_limit)},
           {"time_step_mode", s.time_step_mode},
           {"time_step_min", number(s.time_step_min)},
           {"time_step_max", number(s.time_step_max)},
           {"steps", s.steps},
           {"simulated_time", number(s.simulated_time)},
           {"wall_time", number(s.wall_time)},
           {"segments", s.segments},
           {"segment_steps_per_second", number(segment_steps_per_second)},
           {"threads", s.threads},
           {"energy", energy},
           {"peak_force", number_map(s.peak_force)},
           {"stage_time", number_map(s.stage_time)},
           {"damaged_length_fraction", number(s.damaged_length_fraction)},
           {"plastic_work", number(s.energy.plastic)},
           {"mass_scaling", number(s.mass_scaling)},
           {"kinetic_to_elastic_ratio", number(s.kinetic_to_elastic_ratio)},
           {"expect", expect},
           {"extra", s.extra.is_null() ? json::object() : s.extra}};
  if (s.bulk_density) out["bulk_density"] = number(*s.bulk_density);
  return out;
}

void write_summary(const std::filesystem::path& path, const json& summary) {
  write_file_atomically(path, summary.dump(2) + '\n');
}

void write_summary(const std::filesystem::path& path, const Summary& summary) {
  write_summary(path, summary_to_json(summary));
}

std::optional<double> summary_metric(const json& summary, const std::string& dotted) {
  const json* node = find_dotted(summary, dotted);
  if (node == nullptr) return std::nullopt;
  if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
  if (node->is_number()) return node->get<double>();
  return std::nullopt;
}

ExpectResult evaluate_expectation(const json& summary, const std::string& metric, double expected,
                                  double rel_tol, double abs_tol) {
  ExpectResult r;
  r.metric = metric;
  r.value = summary_metric(summary, metric);
  r.expected = expected;
  r.rel_tol = rel_tol;
  r.abs_tol = abs_tol;
  const double tolerance = std::max(abs_tol, rel_tol * std::abs(expected));
  r.passed = r.value && std::isfinite(*r.value) && std::abs(*r.value - expected) <= tolerance;
  return r;
}

}  // namespace stemsim
