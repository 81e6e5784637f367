#include "app/fit_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <set>

#include "app/fit_validation.hpp"
#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "fit/contact_fit.hpp"
#include "fit/fit_plot.hpp"
#include "fit/measurement_csv.hpp"
#include "fit/params_yaml.hpp"
#include "fit/sample_statistics.hpp"
#include "fit/samples_report.hpp"
#include "output/number_format.hpp"
#include "output/svg_plot.hpp"

namespace stemsim {

namespace fs = std::filesystem;

CLI::App* add_fit_subcommand(CLI::App& app, FitCommand& cmd) {
  auto* fit = app.add_subcommand(
      "fit", "Fit the plastic contact law to measured compression tests (CSV, one per sample)");
  fit->add_option("measurements", cmd.measurements, "Testing-machine exports (CSV), one a sample")
      ->required();
  fit->add_option("--kind", cmd.kind, "plate (stem between plates) or stem-stem")
      ->required()
      ->check(CLI::IsMember({"plate", "stem-stem"}));
  fit->add_option("--length", cmd.length, "Sample (contact) length L, m")
      ->required()
      ->check(CLI::PositiveNumber);
  auto* diameter =
      fit->add_option("--diameter", cmd.diameter, "Stem outer diameter D, m (bounds d_touch)")
          ->check(CLI::PositiveNumber);
  auto* wall =
      fit->add_option("--wall", cmd.wall, "Stem wall thickness t, m")->check(CLI::PositiveNumber);
  diameter->needs(wall);
  wall->needs(diameter);
  fit->add_option("--out", cmd.out, "Parameter file to write (default: params.yaml)");
  fit->add_option("--displacement-column", cmd.displacement_column,
                  "Header of the displacement column (default: Extension/Displacement)");
  fit->add_option("--force-column", cmd.force_column,
                  "Header of the force column (default: Load/Force)");
  fit->add_flag("--distributions", cmd.distributions,
                "Several samples: also write each parameter's distribution "
                "(<out>.distributions.yaml)");
  auto* validate = fit->add_flag(
      "--validate", cmd.validate,
      "Run the fitted law in the plate-press scenario against the measured curve; exit 1 "
      "above --tolerance");
  fit->add_option("--scenario", cmd.scenario,
                  "Scenario for --validate (default: machines/plate-press/single-stem-plate.yaml)")
      ->needs(validate);
  fit->add_option("--tolerance", cmd.tolerance,
                  "--validate: largest RMS error relative to the peak force (default 0.05)")
      ->check(CLI::PositiveNumber)
      ->needs(validate);
  fit->add_option("--plate-speed", cmd.plate_speed,
                  "--validate: plate speed in the simulation, m/s (default 0.005)")
      ->check(CLI::PositiveNumber)
      ->needs(validate);
  return fit;
}

namespace {

/// Output names of one sample: <out> alone, or <out stem>.<csv stem>.yaml for several.
struct SampleFiles {
  std::string name;  // for the table
  fs::path params, plot, validation_plot, validation_dir;
};

std::vector<SampleFiles> sample_files(const FitCommand& cmd) {
  const fs::path out(cmd.out);
  const bool several = cmd.measurements.size() > 1;
  std::vector<SampleFiles> files;
  std::set<std::string> used;
  for (std::size_t i = 0; i < cmd.measurements.size(); ++i) {
    std::string name = fs::path(cmd.measurements[i]).stem().string();
    if (!used.insert(name).second) name += fmt::format("-{}", i + 1);
    used.insert(name);
    SampleFiles f;
    f.name = name;
    const fs::path base = several ? out.parent_path() / (out.stem().string() + "." + name)
                                  : out.parent_path() / out.stem();
    f.params = several ? fs::path(base.string() + ".yaml") : out;
    f.plot = base.string() + ".svg";
    f.validation_plot = base.string() + ".validate.svg";
    f.validation_dir = base.string() + ".validate";
    files.push_back(f);
  }
  return files;
}

FitOptions fit_options(const FitCommand& cmd) {
  FitOptions options;
  options.mapping.kind = cmd.kind == "stem-stem" ? TestKind::StemStem : TestKind::Plate;
  options.mapping.sample_length = cmd.length;
  options.outer_diameter = cmd.diameter;
  options.wall_thickness = cmd.wall;
  return options;
}

/// --validate for one sample: runs, plots, prints; true when within the tolerance.
bool validate_sample(const FitCommand& cmd, const ContactFit& fit, const SampleFiles& files,
                     const fs::path& scenario) {
  ValidationOptions v;
  v.scenario = scenario;
  v.params = fs::absolute(files.params);
  v.work_dir = files.validation_dir;
  v.sample_length = cmd.length;
  v.outer_diameter = cmd.diameter;
  v.wall_thickness = cmd.wall;
  v.tolerance = cmd.tolerance;
  v.plate_speed = cmd.plate_speed;
  const ValidationReport report = validate_fit(fit, v);
  write_svg(files.validation_plot,
            svg_line_plot(validation_plot(fit, report, "stemsim fit --validate: " + files.name)));
  fmt::print("{}", validation_summary_text(report, cmd.tolerance));
  std::string rerun = "  rerun: stemsim run " + scenario.string();
  for (const std::string& o : report.overrides) rerun += " --set '" + o + "'";
  fmt::print("{}\nwrote {}\n", rerun, files.validation_plot.string());
  return report.passed;
}

}  // namespace

int fit_command(const FitCommand& cmd) {
  if (cmd.diameter > 0.0 && cmd.wall > 0.5 * cmd.diameter)
    throw InputError(
        "command line", 0, "--wall",
        fmt::format("a wall thickness <= D/2 = {} m", exact_number(0.5 * cmd.diameter)),
        exact_number(cmd.wall));
  if (cmd.validate && cmd.kind != "plate")
    throw InputError("command line", 0, "--validate",
                     "--kind plate (the validation runs the plate press)", cmd.kind);
  if (cmd.distributions && cmd.measurements.size() < 2)
    throw InputError("command line", 0, "--distributions",
                     "at least 2 measurement files (one per sample)",
                     fmt::format("{}", cmd.measurements.size()));
  const fs::path scenario = !cmd.validate          ? fs::path()
                            : cmd.scenario.empty() ? default_validation_scenario()
                                                   : fs::path(cmd.scenario);
  if (cmd.validate && !fs::exists(scenario))
    throw InputError("command line", 0, "--scenario", "an existing scenario file",
                     scenario.string());

  // Read every file first: a bad one stops the command before anything is written.
  const FitOptions options = fit_options(cmd);
  std::vector<Measurement> measurements;
  for (const auto& file : cmd.measurements)
    measurements.push_back(
        read_measurement_csv(file, ColumnChoice{cmd.displacement_column, cmd.force_column}));
  std::vector<ContactFit> fits;
  for (const Measurement& m : measurements) fits.push_back(fit_contact(m, options));

  const std::vector<SampleFiles> files = sample_files(cmd);
  const fs::path out(cmd.out);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  std::vector<std::string> absolute_files;
  bool all_passed = true;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const FitReportContext context{fs::absolute(cmd.measurements[i]).string(), options};
    absolute_files.push_back(context.measurement_file);
    write_file_atomically(files[i].params, contact_params_yaml(fits[i], context));
    write_svg(files[i].plot,
              svg_line_plot(fit_plot(fits[i], options, "stemsim fit: " + files[i].name)));
    if (fits.size() > 1) fmt::print("== sample {}: {}\n", files[i].name, cmd.measurements[i]);
    fmt::print("{}", fit_summary_text(fits[i], context));
    fmt::print("wrote {}\nwrote {}\n", files[i].params.string(), files[i].plot.string());
    if (cmd.validate) all_passed = validate_sample(cmd, fits[i], files[i], scenario) && all_passed;
  }

  if (fits.size() > 1) {
    std::vector<std::string> names;
    for (const SampleFiles& f : files) names.push_back(f.name);
    const std::vector<ParameterColumn> columns = parameter_columns(fits);
    const auto r = correlation_matrix(columns);
    const std::string report =
        fmt::format("{} samples, parameters per contact:\n{}\n{}", fits.size(),
                    samples_table_text(names, columns), correlation_text(columns, r));
    fmt::print("\n{}", report);
    write_file_atomically(out, mean_params_yaml(fits, absolute_files, columns, report));
    fmt::print("wrote {} (mean values)\n", out.string());
    if (cmd.distributions) {
      const fs::path dist = out.parent_path() / (out.stem().string() + ".distributions.yaml");
      write_file_atomically(dist, distributions_yaml(absolute_files, columns));
      fmt::print("wrote {} (distributions)\n", dist.string());
    }
  }
  return all_passed ? kExitOk : kExitExpectationFailed;
}

}  // namespace stemsim
