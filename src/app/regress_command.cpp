// `stemsim regress` (interface.md "Regression, sweeps, reports"): every scenario with an
// `expect:` block runs as its own `stemsim run` process (up to --jobs at a time); when all have
// ended, the expectations are checked in scenario order from the files each run wrote, so the
// table, JUnit file and report are the same for any --jobs.
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "app/child_runs.hpp"
#include "app/commands.hpp"
#include "app/regress_junit.hpp"
#include "app/regress_report.hpp"
#include "app/regress_run.hpp"
#include "app/regress_table.hpp"
#include "app/regress_update.hpp"
#include "app/scenario_files.hpp"
#include "core/input_error.hpp"
#include "core/read_whole_file.hpp"
#include "report/html_report.hpp"
#include "scenario/scenario_reader.hpp"

namespace stemsim {
namespace {

namespace fs = std::filesystem;

ExpectationResult error_result(const ExpectSpec& x, const std::string& message) {
  ExpectationResult r;
  r.name = x.kind == ExpectSpec::Kind::Curve ? x.curve + " vs " + x.x : x.metric;
  r.expected = x.kind == ExpectSpec::Kind::Curve ? fs::path(x.reference).filename().string()
               : x.kind == ExpectSpec::Kind::Range ? "range"
                                                   : format_number(x.value);
  r.tolerance = "-";
  r.error = true;
  r.message = message;
  return r;
}

std::string first_error_line(const std::string& log) {
  std::istringstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error:", 0) == 0) return line;
    if (!line.empty()) last = line;
  }
  return last;
}

/// Checks the expectations of a finished run from its files.
void check_run(RegressRun& run, bool reference_may_be_missing) {
  run.results.clear();
  const fs::path summary_file = run.out_dir / "summary.json";
  const bool have_summary = fs::exists(summary_file);
  // A stopped run's summary is partial: its numbers are not the run's results.
  if (run.run_exit == 3 || run.run_exit == kExitStopped || !have_summary) {
    const std::string why =
        run.run_exit == 3
            ? "the run became unstable: " + first_error_line(run.log)
            : run.run_exit == kExitStopped
            ? "the run was stopped by a signal before its end: " + first_error_line(run.log)
            : fmt::format("the run ended with exit code {}: {}", run.run_exit, first_error_line(run.log));
    for (const ExpectSpec& x : run.scenario.expect) run.results.push_back(error_result(x, why));
    if (run.run_exit == kExitBadInput) run.bad_input = true;
    return;
  }
  nlohmann::json summary;
  try {
    std::ifstream in(summary_file);
    summary = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    for (const ExpectSpec& x : run.scenario.expect)
      run.results.push_back(error_result(x, fmt::format("{}: {}", summary_file.string(), e.what())));
    return;
  }
  std::optional<CsvTable> sensors;
  for (const ExpectSpec& x : run.scenario.expect) {
    try {
      if (x.kind == ExpectSpec::Kind::Curve && !sensors && fs::exists(run.out_dir / "sensors.csv"))
        sensors = read_csv_table(run.out_dir / "sensors.csv");
      if (reference_may_be_missing && x.kind == ExpectSpec::Kind::Curve && !fs::exists(x.reference)) {
        run.results.push_back(error_result(x, "no reference yet: " + x.reference));
        continue;
      }
      run.results.push_back(check_expectation(x, summary, sensors ? &*sensors : nullptr));
    } catch (const InputError& e) {
      run.results.push_back(error_result(x, e.what()));
      run.bad_input = true;
    }
  }
}

std::vector<ChildJob> child_jobs(const std::vector<RegressRun>& runs,
                                 const std::vector<std::string>& thread_args) {
  std::vector<ChildJob> jobs;
  for (const RegressRun& r : runs) {
    std::vector<std::string> args = {"run", r.file.string(), "--out", r.out_dir.string(), "--quiet"};
    args.insert(args.end(), thread_args.begin(), thread_args.end());
    jobs.push_back({std::move(args), r.out_dir / "run.log"});
  }
  return jobs;
}

}  // namespace

int regress_command(const RegressCommand& cmd) {
  std::vector<fs::path> files, roots;
  for (const auto& p : cmd.paths) {
    if (!fs::exists(p)) throw InputError(p, 0, "", "an existing scenario file or folder");
    roots.emplace_back(p);
    collect_scenarios(p, files);
  }
  // Every scenario is read (and refused with exit 2) before anything runs.
  std::vector<RegressRun> runs;
  std::vector<fs::path> run_files;
  int skipped = 0;
  for (const fs::path& f : files) {
    Scenario sc = read_scenario(f);
    if (sc.expect.empty()) {
      ++skipped;
      continue;
    }
    RegressRun r;
    r.file = f;
    r.scenario = std::move(sc);
    runs.push_back(std::move(r));
    run_files.push_back(f);
  }
  const std::vector<fs::path> names = run_folder_names(roots, run_files);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].out_dir = fs::path(cmd.out_dir) / names[i];
    fs::remove_all(runs[i].out_dir);  // no stale outputs of an earlier regress
    fs::create_directories(runs[i].out_dir);
  }

  const int jobs = std::max(1, cmd.jobs);
  const std::vector<ChildResult> ended = run_children(
      child_jobs(runs, child_thread_args(cmd.threads, jobs)), jobs,
      [&](std::size_t k, const ChildResult& c) {
        if (!cmd.quiet) {
          fmt::print(stderr, "regress: {} finished in {:.1f} s (exit {})\n", runs[k].scenario.name,
                     c.seconds, c.exit_code);
        }
      });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].run_exit = ended[i].exit_code;
    runs[i].seconds = ended[i].seconds;
    runs[i].log = read_whole_file(runs[i].out_dir / "run.log");
    check_run(runs[i], cmd.update);
  }

  if (cmd.update) {
    for (RegressRun& r : runs) {
      if (r.run_exit != 0 && r.run_exit != 1 && !fs::exists(r.out_dir / "summary.json")) continue;
      if (r.run_exit == 3 || r.run_exit == kExitStopped) continue;
      try {
        for (const std::string& line : update_expectations(r)) fmt::print("update: {}\n", line);
        r.scenario = read_scenario(r.file);
        r.bad_input = false;
        check_run(r, false);
      } catch (const InputError& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        r.bad_input = true;
      }
    }
  }

  fmt::print("{}", format_regress_table(runs));
  int passed = 0, failed = 0, errors = 0;
  bool bad_input = false;
  for (const RegressRun& r : runs) {
    bad_input = bad_input || r.bad_input;
    const int f = count_failed(r), e = count_errors(r);
    failed += f;
    errors += e;
    passed += static_cast<int>(r.results.size()) - f - e;
    if (r.run_exit != 0 && r.run_exit != 1 && !r.log.empty())
      fmt::print(stderr, "{} ({}):\n{}", r.scenario.name, r.out_dir.string() + "/run.log", r.log);
  }
  fmt::print("regress: {} scenarios, {} passed, {} failed, {} errors, {} skipped (no expect: "
             "block)\n",
             runs.size(), passed, failed, errors, skipped);
  if (!cmd.junit.empty()) write_junit(cmd.junit, runs);
  if (!cmd.report.empty()) write_html_report(cmd.report, regress_report_data(runs));
  for (const RegressRun& r : runs) {
    for (const ExpectationResult& x : r.results) {
      if (x.error && r.bad_input) fmt::print(stderr, "error: {}\n", x.message);
    }
  }
  if (bad_input) return kExitBadInput;
  return failed + errors > 0 ? kExitExpectationFailed : kExitOk;
}

}  // namespace stemsim
