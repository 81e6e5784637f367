#pragma once
// What `stemsim run` reports from a simulation: sensor samples of the moving links, the
// summary document, probe positions and force plots (interface.md "Outputs").
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/sensors_csv.hpp"
#include "output/summary_json.hpp"
#include "scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace stemsim {

/// Names of the moving machine links (the load cells), in MachineModel::moving_links order.
std::vector<std::string> moving_link_names(const Model& model);

/// Position, force and torque of every moving link now.
SensorSample sensor_sample(const Simulation& sim);

/// The summary of the run so far (wall_seconds: this process's wall time).
Summary make_summary(const Scenario& sc, const Simulation& sim, const SensorLog& log,
                     double wall_seconds, int threads);

/// One SVG per moving link: the stems' force against the link's displacement.
void write_force_plots(const std::filesystem::path& out, const Simulation& sim,
                       const SensorLog& log);

/// World position of each probe (a fraction along a stem).
std::vector<Vec3> probe_positions(const Scenario& sc, const Simulation& sim);
/// Throws InputError for a probe on a stem that does not exist.
void check_probes(const Scenario& sc, const Model& m);
/// `probes.<name>.{x,y,z,dx,dy,dz,displacement}` from the start and current positions.
nlohmann::json probes_json(const Scenario& sc, const std::vector<Vec3>& start,
                           const std::vector<Vec3>& end);

}  // namespace stemsim
