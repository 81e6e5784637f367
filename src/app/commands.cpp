#include "app/commands.hpp"

#include <filesystem>
#include <yaml-cpp/yaml.h>
#include <fmt/format.h>

#include "app/run_scenario.hpp"
#include "core/input_error.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/machine_model.hpp"
#include "sim/model_builder.hpp"

namespace stemsim {

namespace fs = std::filesystem;

int run_command(const RunCommand& cmd) {
  const Scenario sc = read_scenario(cmd.scenario, cmd.overrides);
  RunOptions options;
  options.out_dir = cmd.out_dir;
  options.threads = cmd.threads;
  options.quiet = cmd.quiet;
  return run_scenario(sc, options).exit_code;
}

int check_command(const CheckCommand& cmd) {
  const Scenario sc = read_scenario(cmd.scenario, cmd.overrides);
  const BuiltScenario built = build_scenario(sc);
  const Model& m = *built.model;
  fmt::print("scenario '{}' ({}) is valid\n", sc.name, sc.file);
  fmt::print("  stems: {} ({} segments, {} joints and supports, {} point loads)\n", m.stems.size(),
             m.segments.size(), m.joints.size(), m.loads.size());
  fmt::print("  materials: {}\n", m.materials.size());
  if (m.machine) {
    fmt::print("  machine: {} ({} links, {} joints)\n", sc.machine_file,
               m.machine->description.links.size(), m.machine->description.joints.size());
    for (const MotionSpec& mo : sc.motion) fmt::print("    motion on joint '{}'\n", mo.joint);
  }
  fmt::print("  time step: {:.4g} s (stable limit {:.4g} s{}), duration {:.4g} s, {} steps\n",
             m.time_step, m.time_step_limit, sc.simulation.auto_time_step ? ", auto" : "",
             m.duration, static_cast<long long>(std::ceil(m.duration / m.time_step)));
  fmt::print("  output every {:.4g} s, vtk {}\n", m.output_every, sc.output.vtk ? "on" : "off");
  for (const ExpectSpec& x : sc.expect) {
    fmt::print("  expect {} = {} (rel_tol {}, abs_tol {})\n", x.metric, x.value, x.rel_tol,
               x.abs_tol);
  }
  return 0;
}

namespace {
/// A folder holds scenarios and their parameter files: a scenario is a YAML map with `stems`.
bool looks_like_scenario(const fs::path& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    return root.IsMap() && root["stems"];
  } catch (const YAML::Exception&) {
    return true;  // let the scenario reader report the syntax error properly
  }
}

void collect_scenarios(const fs::path& p, std::vector<fs::path>& out) {
  if (fs::is_directory(p)) {
    std::vector<fs::path> found;
    for (const auto& e : fs::recursive_directory_iterator(p)) {
      if (e.is_regular_file() &&
          (e.path().extension() == ".yaml" || e.path().extension() == ".yml") &&
          looks_like_scenario(e.path())) {
        found.push_back(e.path());
      }
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  } else {
    out.push_back(p);
  }
}
}  // namespace

int regress_command(const RegressCommand& cmd) {
  std::vector<fs::path> files;
  for (const auto& p : cmd.paths) {
    if (!fs::exists(p)) throw InputError(p, 0, "", "an existing scenario file or folder");
    collect_scenarios(p, files);
  }
  int failed = 0, passed = 0, skipped = 0;
  for (const fs::path& f : files) {
    const Scenario sc = read_scenario(f);
    if (sc.expect.empty()) {
      ++skipped;
      continue;
    }
    RunOptions options;
    options.out_dir = fs::path(cmd.out_dir) / f.stem();
    options.threads = cmd.threads;
    options.quiet = true;
    const RunOutcome outcome = run_scenario(sc, options);
    for (const auto& r : outcome.summary["expect"]) {
      const bool ok = r.value("passed", false);
      fmt::print("{} {}: {} = {} (expected {}, rel_tol {}, abs_tol {})\n", ok ? "PASS" : "FAIL",
                 sc.name, r.value("metric", ""), r.contains("value") ? r["value"].dump() : "missing",
                 r.value("expected", 0.0), r.value("rel_tol", 0.0), r.value("abs_tol", 0.0));
    }
    if (outcome.exit_code == 0) {
      ++passed;
    } else {
      ++failed;
    }
  }
  fmt::print("regress: {} passed, {} failed, {} skipped (no expect: block)\n", passed, failed,
             skipped);
  return failed > 0 ? kExitExpectationFailed : kExitOk;
}

}  // namespace stemsim
