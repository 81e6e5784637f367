#include "app/fit_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "fit/contact_fit.hpp"
#include "fit/fit_plot.hpp"
#include "fit/measurement_csv.hpp"
#include "fit/params_yaml.hpp"
#include "output/number_format.hpp"
#include "output/svg_plot.hpp"

namespace stemsim {

CLI::App* add_fit_subcommand(CLI::App& app, FitCommand& cmd) {
  auto* fit =
      app.add_subcommand("fit", "Fit the plastic contact law to a measured compression test (CSV)");
  fit->add_option("measurement", cmd.measurement, "Testing-machine export (CSV)")->required();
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
  return fit;
}

int fit_command(const FitCommand& cmd) {
  if (cmd.diameter > 0.0 && cmd.wall > 0.5 * cmd.diameter)
    throw InputError(
        "command line", 0, "--wall",
        fmt::format("a wall thickness <= D/2 = {} m", exact_number(0.5 * cmd.diameter)),
        exact_number(cmd.wall));
  const Measurement m = read_measurement_csv(
      cmd.measurement, ColumnChoice{cmd.displacement_column, cmd.force_column});
  FitOptions options;
  options.mapping.kind = cmd.kind == "stem-stem" ? TestKind::StemStem : TestKind::Plate;
  options.mapping.sample_length = cmd.length;
  options.outer_diameter = cmd.diameter;
  options.wall_thickness = cmd.wall;
  const ContactFit fit = fit_contact(m, options);

  const FitReportContext context{std::filesystem::absolute(cmd.measurement).string(), options};
  const std::filesystem::path out(cmd.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  write_file_atomically(out, contact_params_yaml(fit, context));
  std::filesystem::path plot = out;
  plot.replace_extension(".svg");
  write_svg(plot,
            svg_line_plot(fit_plot(
                fit, options,
                "stemsim fit: " + std::filesystem::path(cmd.measurement).filename().string())));
  fmt::print("{}", fit_summary_text(fit, context));
  fmt::print("wrote {}\nwrote {}\n", out.string(), plot.string());
  return kExitOk;
}

}  // namespace stemsim
