#pragma once
// `stemsim fit MEASUREMENT.csv --kind plate|stem-stem --length L [--diameter D --wall T]
//  [--out params.yaml] [--displacement-column NAME] [--force-column NAME]` (interface.md).
#include <string>

namespace CLI {
class App;
}

namespace stemsim {

struct FitCommand {
  std::string measurement;          // CSV file
  std::string kind = "plate";       // plate | stem-stem
  double length = 0.0;              // m, sample (contact) length
  double diameter = 0.0;            // m, outer diameter (0 = not given)
  double wall = 0.0;                // m, wall thickness (0 = not given)
  std::string out = "params.yaml";  // the plot goes next to it, extension .svg
  std::string displacement_column, force_column;
};

/// Registers the subcommand and its options on `app`, filling `cmd` when parsed.
CLI::App* add_fit_subcommand(CLI::App& app, FitCommand& cmd);

/// Reads, fits, writes `out` and the plot, prints the fit quality; exit 0. Throws InputError
/// (exit 2) for a bad CSV or inconsistent options.
int fit_command(const FitCommand& cmd);

}  // namespace stemsim
