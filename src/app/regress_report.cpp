#include "app/regress_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace stemsim {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr std::size_t kMaxPoints = 1500;

std::string status_of(const ExpectationResult& r) {
  return r.error ? "error" : r.passed ? "pass" : "fail";
}

json series(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
            bool dashed = false) {
  return json{{"name", name}, {"x", thin_out(x, kMaxPoints)}, {"y", thin_out(y, kMaxPoints)},
              {"dashed", dashed}};
}

// Force components on each moving link against its position, from sensors.csv.
void force_plots(const CsvTable& sensors, json& plots) {
  for (const std::string& col : sensors.header) {
    const std::string suffix = ".position";
    if (col.size() <= suffix.size() || col.compare(col.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string link = col.substr(0, col.size() - suffix.size());
    std::vector<double> x_mm = sensors.columns[*sensors.find(col)];
    for (double& v : x_mm) v *= 1e3;
    json plot{{"title", link + ": force of the stems vs position"},
              {"x_label", link + ".position (mm)"},
              {"y_label", "force (N)"},
              {"series", json::array()}};
    double peak = 0.0;
    for (const char* c : {"fx", "fy", "fz"}) {
      if (const auto k = sensors.find(link + "." + c))
        for (double v : sensors.columns[*k]) peak = std::max(peak, std::abs(v));
    }
    for (const char* c : {"fx", "fy", "fz"}) {
      const auto k = sensors.find(link + "." + c);
      if (!k) continue;
      double m = 0.0;
      for (double v : sensors.columns[*k]) m = std::max(m, std::abs(v));
      if (m > 1e-3 * peak || (peak == 0.0 && std::string(c) == "fz"))
        plot["series"].push_back(series(link + "." + c, x_mm, sensors.columns[*k]));
    }
    plots.push_back(plot);
  }
}

}  // namespace

std::vector<double> thin_out(const std::vector<double>& v, std::size_t max_points) {
  if (v.size() <= max_points) return v;
  const std::size_t stride = (v.size() + max_points - 1) / max_points;
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
  if ((v.size() - 1) % stride != 0) out.push_back(v.back());
  return out;
}

json regress_report_data(const std::vector<RegressRun>& runs) {
  int passed = 0, failed = 0, errors = 0;
  json rows = json::array();
  json sections = json::array();
  for (const RegressRun& run : runs) {
    std::optional<CsvTable> sensors;
    try {
      if (fs::exists(run.out_dir / "sensors.csv")) sensors = read_csv_table(run.out_dir / "sensors.csv");
    } catch (const std::exception&) {
    }
    std::string scenario_status = "pass";
    json plots = json::array();
    if (sensors) force_plots(*sensors, plots);
    for (std::size_t i = 0; i < run.results.size(); ++i) {
      const ExpectationResult& r = run.results[i];
      const std::string st = status_of(r);
      passed += st == "pass";
      failed += st == "fail";
      errors += st == "error";
      if (st == "error" || (st == "fail" && scenario_status == "pass")) scenario_status = st;
      rows.push_back({{"cells", {run.scenario.name, r.name, r.expected, r.error ? "-" : r.got,
                                 r.tolerance, r.error ? "ERROR" : r.passed ? "PASS" : "FAIL"}},
                      {"status", st}});
      const ExpectSpec& x = run.scenario.expect[i];
      if (x.kind != ExpectSpec::Kind::Curve || r.error) continue;
      try {
        const CurvePair c = load_curves(x, sensors ? &*sensors : nullptr, true);
        plots.push_back({{"title", fmt::format("golden curve {} vs {}: {}", x.curve, x.x, st)},
                         {"x_label", x.x},
                         {"y_label", x.curve},
                         {"series", {series("reference " + r.expected, c.ref_x, c.ref_y, true),
                                     series("this run", c.run_x, c.run_y)}}});
      } catch (const std::exception&) {
      }
    }
    json section{{"title", fmt::format("{} ({}): {}", run.scenario.name, run.file.string(),
                                       scenario_status)},
                 {"status", scenario_status},
                 {"plots", plots}};
    if (!sensors) section["note"] = "No moving machine link: no sensors.csv, no force plot.";
    sections.push_back(section);
  }
  return json{{"title", "stemsim regress"},
              {"subtitle", fmt::format("{} scenarios, {} expectations: {} passed, {} failed, {} "
                                       "errors (stemsim {})",
                                       runs.size(), passed + failed + errors, passed, failed,
                                       errors, STEMSIM_VERSION)},
              {"table", {{"columns", {"scenario", "metric", "expected", "got", "tolerance", "pass"}},
                         {"rows", rows}}},
              {"sections", sections}};
}

}  // namespace stemsim
