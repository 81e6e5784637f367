#include "app/sweep_command.hpp"

#include <fmt/format.h>

#include "app/child_runs.hpp"
#include "app/sweep_grid.hpp"
#include "app/sweep_report.hpp"
#include "app/sweep_table.hpp"
#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "report/html_report.hpp"
#include "scenario/scenario_reader.hpp"

namespace stemsim {
namespace {

namespace fs = std::filesystem;

std::string status_of(const nlohmann::json& summary) {
  if (summary.contains("extra") && summary["extra"].contains("unstable")) return "unstable";
  for (const auto& e : summary.value("expect", nlohmann::json::array()))
    if (!e.value("passed", false)) return "expectation failed";
  return "done";
}

std::string describe(const Combination& c) {
  std::string out;
  for (const auto& [k, v] : c.values) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

ChildJob job_for(const SweepCommand& cmd, const Combination& c,
                 const std::vector<std::string>& thread_args) {
  const fs::path folder = fs::path(cmd.out_dir) / c.folder;
  ChildJob job;
  job.args = {"run", cmd.scenario, "--out", folder.string(), "--quiet"};
  job.args.insert(job.args.end(), thread_args.begin(), thread_args.end());
  for (const std::string& o : c.overrides()) {
    job.args.push_back("--set");
    job.args.push_back(o);
  }
  job.log = folder / "run.log";
  return job;
}

}  // namespace

int sweep_command(const SweepCommand& cmd) {
  if (!fs::exists(cmd.scenario)) throw InputError(cmd.scenario, 0, "", "an existing scenario file");
  std::vector<GridAxis> axes;
  for (const std::string& g : cmd.grid) axes.push_back(parse_grid_axis(g));
  const std::vector<Combination> all = grid_combinations(axes);
  if (all.empty()) throw InputError("--grid", 0, "", "at least one --grid key=v1,v2,...");
  if (cmd.list) {
    for (const Combination& c : all) fmt::print("{} {} {}\n", c.index, c.folder, describe(c));
    return kExitOk;
  }
  if (cmd.out_dir.empty()) throw InputError("--out", 0, "", "an output folder (--out DIR)");
  std::vector<Combination> selected = all;
  if (cmd.index >= 0) {
    if (static_cast<std::size_t>(cmd.index) >= all.size()) {
      throw InputError("--index", 0, "", fmt::format("a combination index in [0, {}]", all.size() - 1),
                       std::to_string(cmd.index));
    }
    selected = {all[static_cast<std::size_t>(cmd.index)]};
  }
  // Every combination is read (and refused with exit 2) before anything runs.
  std::string name;
  for (const Combination& c : selected) {
    try {
      name = read_scenario(cmd.scenario, c.overrides()).name;
    } catch (const InputError&) {
      fmt::print(stderr, "sweep: combination {} ({}) is refused, nothing ran:\n", c.index,
                 describe(c));
      throw;
    }
  }
  std::vector<Combination> to_run;
  for (const Combination& c : selected) {
    if (read_finished_summary(fs::path(cmd.out_dir) / c.folder)) continue;  // resumed
    to_run.push_back(c);
  }
  if (!cmd.quiet) {
    fmt::print("sweep: {} combinations, {} to run, {} already finished\n", selected.size(),
               to_run.size(), selected.size() - to_run.size());
  }
  const int jobs = std::max(1, cmd.jobs);
  std::vector<ChildJob> child;
  const std::vector<std::string> thread_args = child_thread_args(cmd.threads, jobs);
  for (const Combination& c : to_run) {
    fs::remove_all(fs::path(cmd.out_dir) / c.folder);  // an unfinished run starts afresh
    child.push_back(job_for(cmd, c, thread_args));
  }
  const std::vector<ChildResult> ended =
      run_children(child, jobs, [&](std::size_t k, const ChildResult& c) {
        if (!cmd.quiet) {
          fmt::print("sweep: ran {} {} in {:.1f} s (exit {})\n", to_run[k].index,
                     to_run[k].folder, c.seconds, c.exit_code);
        }
      });
  std::vector<int> codes;
  for (const ChildResult& c : ended) codes.push_back(c.exit_code);
  int exit_code = kExitOk;
  for (std::size_t k = 0; k < codes.size(); ++k) {
    if (codes[k] == kExitUnstable && exit_code == kExitOk) exit_code = kExitUnstable;
    if (codes[k] != 0 && codes[k] != kExitExpectationFailed && codes[k] != kExitUnstable) {
      fmt::print(stderr, "sweep: combination {} ({}) failed with exit code {}; see {}\n",
                 to_run[k].index, describe(to_run[k]), codes[k], child[k].log.string());
      exit_code = kExitBadInput;
    }
  }
  if (cmd.index >= 0) return exit_code;  // a job array task: the table is made by a final run

  std::vector<SweepRow> rows;
  for (const Combination& c : all) {
    SweepRow row;
    row.combination = c;
    if (const auto summary = read_finished_summary(fs::path(cmd.out_dir) / c.folder)) {
      row.status = status_of(*summary);
      row.metrics = summary_numbers(*summary);
    } else {
      row.status = "missing";
    }
    rows.push_back(std::move(row));
  }
  write_file_atomically(fs::path(cmd.out_dir) / "sweep.csv", format_sweep_csv(axes, rows));
  if (!cmd.report.empty()) write_html_report(cmd.report, sweep_report_data(name, axes, rows));
  if (!cmd.quiet) fmt::print("sweep: table {}\n", (fs::path(cmd.out_dir) / "sweep.csv").string());
  return exit_code;
}

}  // namespace stemsim
