#pragma once
// `stemsim fit MEASUREMENT.csv... --kind plate|stem-stem --length L [--diameter D --wall T]
//  [--out params.yaml] [--displacement-column NAME] [--force-column NAME] [--distributions]
//  [--validate [--scenario S.yaml] [--tolerance 0.05] [--plate-speed 0.005]]` (interface.md;
// README "Fitting measured compression tests").
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace stemsim {

struct FitCommand {
  std::vector<std::string> measurements;  // CSV files, one sample each
  std::string kind = "plate";             // plate | stem-stem
  double length = 0.0;                    // m, sample (contact) length
  double diameter = 0.0;                  // m, outer diameter (0 = not given)
  double wall = 0.0;                      // m, wall thickness (0 = not given)
  std::string out = "params.yaml";        // the plot goes next to it, extension .svg
  std::string displacement_column, force_column;
  bool distributions = false;  // several samples: also <out>.distributions.yaml
  bool validate = false;       // run the fitted law in the simulator
  std::string scenario;        // for --validate; empty = the shipped plate press
  double tolerance = 0.05;     // --validate: largest RMS error / peak force
  double plate_speed = 0.005;  // --validate: m/s of gap change in the simulation
};

/// Registers the subcommand and its options on `app`, filling `cmd` when parsed.
CLI::App* add_fit_subcommand(CLI::App& app, FitCommand& cmd);

/// Reads and fits every sample, writes the parameter files and plots, prints the fit quality;
/// with several samples the table, correlations and the mean file (and distributions).
/// Exit 0, or 1 when --validate finds an RMS error above the tolerance. Throws InputError
/// (exit 2) for a bad CSV or inconsistent options, SimulationUnstable (exit 3).
int fit_command(const FitCommand& cmd);

}  // namespace stemsim
