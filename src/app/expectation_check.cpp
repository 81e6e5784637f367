#include "app/expectation_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/input_error.hpp"
#include "output/summary_json.hpp"

namespace stemsim {
namespace {

std::string percent(double x) { return fmt::format("{:.3g} %", 100.0 * x); }

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

const std::vector<double>& column(const CsvTable& t, const std::string& name,
                                  const SourceRef& where, const std::string& key) {
  const auto c = t.find(name);
  if (!c) {
    throw InputError(where.file, where.line, where.key + "." + key,
                     fmt::format("a column of {} ({})", t.file, join_names(t.header)),
                     fmt::format("'{}' (no such column)", name));
  }
  return t.columns[*c];
}

ExpectationResult check_value(const ExpectSpec& spec, double v) {
  ExpectationResult r;
  r.name = spec.metric;
  r.value = v;
  r.got = format_number(v);
  r.expected = format_number(spec.value);
  const double tol = std::max(spec.abs_tol, spec.rel_tol * std::abs(spec.value));
  r.tolerance = spec.rel_tol > 0 && spec.abs_tol > 0
                    ? fmt::format("rel {}, abs {}", spec.rel_tol, spec.abs_tol)
                : spec.abs_tol > 0 ? fmt::format("abs {}", spec.abs_tol)
                                   : fmt::format("rel {}", spec.rel_tol);
  r.passed = std::isfinite(v) && std::abs(v - spec.value) <= tol;
  if (!r.passed) {
    r.message = fmt::format("{}: expected {} +- {} ({}), got {}", spec.metric, r.expected,
                            format_number(tol), r.tolerance, r.got);
  }
  return r;
}

ExpectationResult check_range(const ExpectSpec& spec, double v) {
  ExpectationResult r;
  r.name = spec.metric;
  r.value = v;
  r.got = format_number(v);
  r.expected = fmt::format("[{}, {}]", spec.min ? format_number(*spec.min) : "-inf",
                           spec.max ? format_number(*spec.max) : "inf");
  r.tolerance = "range";
  r.passed = std::isfinite(v) && (!spec.min || v >= *spec.min) && (!spec.max || v <= *spec.max);
  if (!r.passed) r.message = fmt::format("{}: expected in {}, got {}", spec.metric, r.expected, r.got);
  return r;
}

std::string tol_text(double tol) { return std::isfinite(tol) ? fmt::format("{}", tol) : "-"; }

ExpectationResult check_curve(const ExpectSpec& spec, const CsvTable* sensors) {
  const CurvePair c = load_curves(spec, sensors, false);
  ExpectationResult r;
  r.name = spec.curve + " vs " + spec.x;
  r.expected = std::filesystem::path(spec.reference).filename().string();
  r.tolerance = fmt::format("rms {}, max {}", tol_text(spec.rms_tol), tol_text(spec.max_tol));
  const CurveComparison cmp = compare_curve(c.run_x, c.run_y, c.ref_x, c.ref_y);
  r.curve = cmp;
  r.got = fmt::format("rms {}, max {}", percent(cmp.rms), percent(cmp.max));
  if (cmp.outside > 0) r.got += fmt::format(", {} samples outside the run", cmp.outside);
  r.passed = cmp.outside == 0 && cmp.compared > 0 && cmp.rms <= spec.rms_tol &&
             cmp.max <= spec.max_tol;
  if (!r.passed) {
    r.message = fmt::format("{}: expected the curve of {} within {} (relative to its peak {}), "
                            "got {}",
                            r.name, spec.reference, r.tolerance, format_number(cmp.peak), r.got);
  }
  return r;
}

}  // namespace

std::string format_number(double x) { return fmt::format("{:.6g}", x); }

double metric_value(const ExpectSpec& spec, const nlohmann::json& summary) {
  const std::optional<double> v = summary_metric(summary, spec.metric);
  if (!v) {
    throw InputError(spec.source.file, spec.source.line, spec.source.key + ".metric",
                     "a number in the run's summary.json (e.g. peak_force.<link>, "
                     "energy.balance_error, probes.<name>.dz)",
                     fmt::format("'{}' (no such metric)", spec.metric));
  }
  return *v;
}

CurvePair load_curves(const ExpectSpec& spec, const CsvTable* sensors, bool reference_optional) {
  if (sensors == nullptr) {
    throw InputError(spec.source.file, spec.source.line, spec.source.key + ".curve",
                     "a scenario with a moving machine link (a golden curve reads sensors.csv)",
                     "no sensors.csv");
  }
  CurvePair c;
  c.run_x = column(*sensors, spec.x, spec.source, "x");
  c.run_y = column(*sensors, spec.curve, spec.source, "curve");
  if (!strictly_monotone(c.run_x)) {
    throw InputError(spec.source.file, spec.source.line, spec.source.key + ".x",
                     "a column that is strictly monotone over the run (e.g. time), to "
                     "interpolate the run on the reference's x",
                     fmt::format("'{}' (not monotone)", spec.x));
  }
  if (reference_optional && !std::filesystem::exists(spec.reference)) return c;
  if (!std::filesystem::exists(spec.reference)) {
    throw InputError(spec.source.file, spec.source.line, spec.source.key + ".reference",
                     "an existing reference CSV (`stemsim regress --update` writes it)",
                     "'" + spec.reference + "' (not found)");
  }
  const CsvTable ref = read_csv_table(spec.reference);
  const SourceRef ref_where{ref.file, 1, ""};
  auto ref_column = [&](const std::string& name) -> const std::vector<double>& {
    const auto k = ref.find(name);
    if (!k) {
      throw InputError(ref.file, 1, name,
                       fmt::format("the header '{},{}' (x column, curve column)", spec.x, spec.curve),
                       fmt::format("'{}'", join_names(ref.header)));
    }
    return ref.columns[*k];
  };
  c.ref_x = ref_column(spec.x);
  c.ref_y = ref_column(spec.curve);
  if (c.ref_x.empty()) throw InputError(ref.file, 2, "", "at least one sample row", "none");
  return c;
}

ExpectationResult check_expectation(const ExpectSpec& spec, const nlohmann::json& summary,
                                    const CsvTable* sensors) {
  switch (spec.kind) {
    case ExpectSpec::Kind::Value: return check_value(spec, metric_value(spec, summary));
    case ExpectSpec::Kind::Range: return check_range(spec, metric_value(spec, summary));
    case ExpectSpec::Kind::Curve: return check_curve(spec, sensors);
  }
  return {};
}

ExpectationOutcome check_run_expectations(const Scenario& sc, const nlohmann::json& summary,
                                          const std::filesystem::path& out_dir) {
  ExpectationOutcome out;
  std::optional<CsvTable> sensors;
  const std::filesystem::path sensors_file = out_dir / "sensors.csv";
  for (const ExpectSpec& x : sc.expect) {
    try {
      if (x.kind == ExpectSpec::Kind::Curve && !sensors && std::filesystem::exists(sensors_file))
        sensors = read_csv_table(sensors_file);
      ExpectationResult r = check_expectation(x, summary, sensors ? &*sensors : nullptr);
      out.all_passed = out.all_passed && r.passed;
      out.json.push_back(to_json(x, r));
      out.results.push_back(std::move(r));
    } catch (const InputError& e) {
      out.all_passed = false;
      out.json.push_back({{"metric", x.kind == ExpectSpec::Kind::Curve ? x.curve : x.metric},
                          {"passed", false},
                          {"error", e.what()}});
      if (!out.error) out.error = e;
    }
  }
  return out;
}

nlohmann::json to_json(const ExpectSpec& spec, const ExpectationResult& r) {
  using nlohmann::json;
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(); };
  json j{{"metric", r.name}, {"passed", r.passed}, {"got", r.got}, {"tolerance", r.tolerance}};
  switch (spec.kind) {
    case ExpectSpec::Kind::Value:
      j["kind"] = "value";
      j["expected"] = num(spec.value);
      j["rel_tol"] = spec.rel_tol;
      j["abs_tol"] = spec.abs_tol;
      break;
    case ExpectSpec::Kind::Range:
      j["kind"] = "range";
      j["min"] = spec.min ? num(*spec.min) : json();
      j["max"] = spec.max ? num(*spec.max) : json();
      break;
    case ExpectSpec::Kind::Curve:
      j["kind"] = "curve";
      j["reference"] = spec.reference;
      j["rms_tol"] = num(spec.rms_tol);
      j["max_tol"] = num(spec.max_tol);
      break;
  }
  if (r.value) j["value"] = num(*r.value);
  if (r.curve) {
    j["rms_error"] = num(r.curve->rms);
    j["max_error"] = num(r.curve->max);
    j["reference_peak"] = num(r.curve->peak);
  }
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

}  // namespace stemsim
