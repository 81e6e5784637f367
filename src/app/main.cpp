// stemsim command line (interface.md): run, check, regress, sweep, fit, --version.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "app/fit_command.hpp"
#include "app/sweep_command.hpp"
#include "core/input_error.hpp"
#include "core/parallel.hpp"
#include "sim/simulation.hpp"

int main(int argc, char** argv) {
  using namespace stemsim;
  CLI::App app{"stemsim: DEM simulation of crop stems pressed by harvesting-machine parts"};
  app.set_version_flag("--version", std::string("stemsim ") + STEMSIM_VERSION);
  app.require_subcommand(1);

  RunCommand run;
  auto* run_cmd = app.add_subcommand("run", "Run a scenario and write its outputs");
  run_cmd->add_option("scenario", run.scenario, "Scenario YAML file")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (default: out)");
  run_cmd->add_option("--set", run.overrides, "Override a scenario value: key.path=value")
      ->take_all();
  run_cmd->add_option("--threads", run.threads, "Threads (default: automatic: 1 below 2048 segments, else all cores)")
      ->check(CLI::Range(0, kMaxThreads));
  run_cmd->add_flag("--quiet", run.quiet, "No progress and no summary lines");
  auto* resume_opt = run_cmd->add_option(
      "--resume", run.resume, "Continue the run of this scenario from a checkpoint (bit-identical)");
  run_cmd->add_option("--from", run.from,
                      "Start from the stems (and their history) of another scenario's checkpoint")
      ->excludes(resume_opt);

  CheckCommand check;
  auto* check_cmd = app.add_subcommand("check", "Validate a scenario and print the plan");
  check_cmd->add_option("scenario", check.scenario, "Scenario YAML file")->required();
  check_cmd->add_option("--set", check.overrides, "Override a scenario value")->take_all();

  RegressCommand regress;
  auto* regress_cmd =
      app.add_subcommand("regress", "Run scenarios with expect: blocks and compare");
  regress_cmd->add_option("paths", regress.paths, "Scenario files or folders")->required();
  regress_cmd->add_option("--out", regress.out_dir, "Output folder (default: regress-out)");
  regress_cmd->add_option("--threads", regress.threads, "Threads per run (default: cores / jobs)")
      ->check(CLI::Range(0, kMaxThreads));
  regress_cmd->add_option("--jobs", regress.jobs, "Scenarios run in parallel (default 1)")
      ->check(CLI::PositiveNumber);
  regress_cmd->add_option("--junit", regress.junit, "Write JUnit XML to this file");
  regress_cmd->add_option("--report", regress.report, "Write a self-contained HTML report");
  regress_cmd->add_flag("--update", regress.update,
                        "Rewrite expected values and reference curves from this run");
  regress_cmd->add_flag("--quiet", regress.quiet, "No per-run progress lines");

  SweepCommand sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "Run a scenario over a grid of --set values");
  sweep_cmd->add_option("scenario", sweep.scenario, "Scenario YAML file")->required();
  sweep_cmd->add_option("--grid", sweep.grid, "key=v1,v2,... (a --set key path and its values)")
      ->required()
      ->take_all();
  sweep_cmd->add_option("--out", sweep.out_dir, "Output folder: one folder per combination");
  sweep_cmd->add_option("--jobs", sweep.jobs, "Runs in parallel (default 1)")
      ->check(CLI::PositiveNumber);
  sweep_cmd->add_option("--threads", sweep.threads, "Threads per run (default: cores / jobs)")
      ->check(CLI::Range(0, kMaxThreads));
  sweep_cmd->add_flag("--list", sweep.list, "Print the combinations, one a line, and exit");
  sweep_cmd->add_option("--index", sweep.index, "Run only combination K (0-based; job arrays)")
      ->check(CLI::NonNegativeNumber);
  sweep_cmd->add_option("--report", sweep.report, "Write a self-contained HTML report");
  sweep_cmd->add_flag("--quiet", sweep.quiet, "No progress lines");

  FitCommand fit;
  auto* fit_cmd = add_fit_subcommand(app, fit);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*run_cmd) return run_command(run);
    if (*check_cmd) return check_command(check);
    if (*regress_cmd) return regress_command(regress);
    if (*sweep_cmd) return sweep_command(sweep);
    if (*fit_cmd) return fit_command(fit);
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const SimulationUnstable& e) {  // `fit --validate` (run keeps its own outputs)
    fmt::print(stderr, "error: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  return 0;
}
