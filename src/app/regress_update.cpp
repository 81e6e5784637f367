#include "app/regress_update.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/yaml_inplace_edit.hpp"
#include "core/atomic_file.hpp"
#include "core/read_whole_file.hpp"

namespace stemsim {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_summary(const RegressRun& run) {
  std::ifstream in(run.out_dir / "summary.json");
  return nlohmann::json::parse(in);
}

std::string curve_change(const ExpectSpec& x, const CsvTable* sensors) {
  const CurvePair c = load_curves(x, sensors, true);
  const std::string text = format_two_columns(x.x, c.run_x, x.curve, c.run_y);
  const std::string rel = fs::path(x.reference).filename().string();
  if (fs::exists(x.reference) && read_whole_file(x.reference) == text) return "";
  std::string was = "none";
  if (!c.ref_x.empty()) {
    const CurveComparison cmp = compare_curve(c.run_x, c.run_y, c.ref_x, c.ref_y);
    was = fmt::format("{} samples, rms {:.3g} %, max {:.3g} % off the run", c.ref_x.size(),
                      100 * cmp.rms, 100 * cmp.max);
  }
  fs::create_directories(fs::path(x.reference).parent_path());
  write_file_atomically(x.reference, text);
  return fmt::format("reference {} ({} vs {}): {} -> {} samples of this run", rel, x.curve, x.x,
                     was, c.run_x.size());
}

}  // namespace

std::string update_text(double value, double tolerance) {
  if (!std::isfinite(value)) return fmt::format("{}", value);
  if (tolerance > 0.0) {
    for (int digits = 4; digits <= 17; ++digits) {
      const std::string t = fmt::format("{:.{}g}", value, digits);
      if (std::abs(std::stod(t) - value) <= 0.01 * tolerance) return t;
    }
  }
  return fmt::format("{}", value);
}

std::vector<std::string> update_expectations(const RegressRun& run) {
  const nlohmann::json summary = read_summary(run);
  std::optional<CsvTable> sensors;
  if (fs::exists(run.out_dir / "sensors.csv")) sensors = read_csv_table(run.out_dir / "sensors.csv");
  std::vector<std::string> lines;
  std::vector<ScalarEdit> edits;
  std::vector<std::string> labels;
  const auto& expect = run.scenario.expect;
  for (std::size_t i = 0; i < expect.size(); ++i) {
    const ExpectSpec& x = expect[i];
    if (x.kind == ExpectSpec::Kind::Range) continue;  // bounds are kept
    if (x.kind == ExpectSpec::Kind::Curve) {
      const std::string change = curve_change(x, sensors ? &*sensors : nullptr);
      if (!change.empty()) lines.push_back(fmt::format("{}: {}", run.scenario.name, change));
      continue;
    }
    const double got = metric_value(x, summary);
    const double tol = std::max(x.abs_tol, x.rel_tol * std::abs(got));
    const std::string text = update_text(got, tol);
    if (std::stod(text) == x.value) continue;
    edits.push_back({{"expect", std::to_string(i), "value"}, text});
    labels.push_back(x.metric);
  }
  const std::vector<ScalarChange> changes = edit_yaml_file(run.scenario.file, edits);
  for (std::size_t k = 0; k < changes.size(); ++k) {
    lines.push_back(fmt::format("{}:{}:{}: {}: {} -> {}", run.scenario.file, changes[k].line,
                                changes[k].column, labels[k], changes[k].old_text,
                                edits[k].new_text));
  }
  return lines;
}

}  // namespace stemsim
