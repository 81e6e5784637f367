#pragma once
// `stemsim fit --validate`: the fitted law run in the simulator against the measured curve.
// The plate-press scenario (machines/plate-press/single-stem-plate.yaml, or --scenario) is
// read with overrides (the same `--set` paths a user would type, printed for a rerun):
//   stems.0.length = L (the sample length), stems.0.count = 1, stems.0.segments = 1 (a straight
//     stem between flat plates has one deformation along its axis: one segment gives the same
//     plate force as many, without the axial joint springs that limit the time step),
//     stems.0.placement.start moved so the stem keeps its centre; with the sample's D and t
//     (--diameter/--wall) stems.0.outer_diameter/wall_thickness too, the stem moved up by
//     (D - D_scenario)/2 along z so it still lies on the fixed plate,
//   every contact of the stem's material = {params: the fitted file}, keeping the scenario's
//     damping of that contact (a single stem has no stem–stem contact; its law is replaced
//     only so its stiffness does not set the time step),
//   motion.0.profile = a `table` of the measured history: position = (D - D_scenario) - Delta
//     (the joint closes the gap with a negative position and, at 0, touches the scenario's
//     stem, as the shipped press), time = path / plate_speed,
//   simulation.gravity = 0 (a testing machine tares the sample's weight), simulation.duration
//     = the end of the table, output.vtk = false. Mass scaling and time step stay the
//     scenario's (shipped: mass_scaling 100, time_step auto; quasi-static at 5 mm/s).
// The simulated force is the stems' force on the driven link along its joint axis, sampled at
// each measured point's time (linear between steps).
#include <filesystem>
#include <string>
#include <vector>

#include "fit/contact_fit.hpp"
#include "output/svg_plot.hpp"

namespace stemsim {

struct ValidationOptions {
  std::filesystem::path scenario;  // plate-press scenario
  std::filesystem::path params;    // the fitted parameter file
  std::filesystem::path work_dir;  // stroke.csv goes here
  double sample_length = 0.0;      // m, L of the test (the stem length simulated)
  double outer_diameter = 0.0;     // m, D of the sample (0 = keep the scenario's stem)
  double wall_thickness = 0.0;     // m, t of the sample (with outer_diameter)
  double tolerance = 0.05;         // largest RMS error / peak measured force
  double plate_speed = 0.005;      // m/s of gap change in the simulation
};

struct ValidationReport {
  std::vector<double> simulated_force;  // N at each measured point
  FitQuality overall;                   // N, simulated vs measured
  double peak_force = 0.0;              // N, largest measured |F|
  double rms_relative = 0.0;            // overall.rmse / peak_force
  std::vector<BranchQuality> branches;  // as ContactFit::branch_quality, simulated vs measured
  bool passed = false;                  // rms_relative <= tolerance
  std::vector<std::string> overrides;   // the --set arguments used
  std::vector<std::string> warnings;    // the simulator's (energy release, ...)
  double simulated_time = 0.0, time_step = 0.0, wall_seconds = 0.0;  // s
  long long steps = 0;
};

/// The shipped scenario machines/plate-press/single-stem-plate.yaml, looked for in the folders
/// above the running program (build/src/app/stemsim in a checkout), then above the current
/// folder. Throws InputError (key --scenario) when not found.
std::filesystem::path default_validation_scenario();

/// Runs the simulation (throws InputError for a scenario that cannot take the overrides,
/// SimulationUnstable when it blows up).
ValidationReport validate_fit(const ContactFit& fit, const ValidationOptions& options);

/// Measured and simulated force vs gap reduction (mm) with the fit's replayed law.
PlotSpec validation_plot(const ContactFit& fit, const ValidationReport& report,
                         const std::string& title);

/// "validation: RMS error 1.0 % of the peak (tolerance 5 %), R^2 = ..." and a line per branch.
std::string validation_summary_text(const ValidationReport& report, double tolerance);

}  // namespace stemsim
