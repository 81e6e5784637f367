#include "app/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "app/output_records.hpp"
#include "core/input_error.hpp"
#include "model/machine_model.hpp"
#include "output/svg_plot.hpp"
#include "stems/stem_builder.hpp"

namespace stemsim {

namespace {

/// World direction of the driven joint that carries each moving link.
Vec3 link_axis_world(const Simulation& sim, std::size_t k) {
  const MachineModel& machine = *sim.model().machine;
  const MachineJoint& joint = machine.description.joints[machine.moving_link_joint[k]];
  const auto& poses = sim.link_poses();
  const Eigen::Isometry3d world_T_joint = poses[joint.parent_link] * joint.parent_T_joint;
  return world_T_joint.linear() * joint.axis;
}

}  // namespace

std::vector<std::string> moving_link_names(const Model& m) {
  std::vector<std::string> names;
  if (!m.machine) return names;
  for (int l : m.machine->moving_links) names.push_back(m.machine->description.links[l].name);
  return names;
}

SensorSample sensor_sample(const Simulation& sim) {
  SensorSample s;
  s.time = sim.state().time;
  const auto& loads = sim.link_loads();
  const Model& m = sim.model();
  if (!m.machine) return s;
  for (std::size_t k = 0; k < m.machine->moving_links.size(); ++k) {
    s.position.push_back(sim.state().machine_position[m.machine->moving_link_joint[k]]);
    s.force.push_back(loads[k].force);
    s.torque.push_back(loads[k].torque);
  }
  return s;
}

void write_force_plots(const std::filesystem::path& out, const Simulation& sim, const SensorLog& log) {
  for (std::size_t k = 0; k < log.link_names().size(); ++k) {
    const Vec3 axis = link_axis_world(sim, k).normalized();
    // Signs so that the main stroke is a positive displacement and a force resisting it is
    // positive: a press closing along -z plots as compression > 0, force > 0.
    double stroke = 0.0;
    for (const SensorSample& s : log.samples()) {
      if (std::abs(s.position[k]) > std::abs(stroke)) stroke = s.position[k];
    }
    const double sign = stroke < 0.0 ? -1.0 : 1.0;
    PlotSeries series;
    series.name = log.link_names()[k];
    for (const SensorSample& s : log.samples()) {
      series.x.push_back(1e3 * sign * s.position[k]);
      series.y.push_back(-sign * s.force[k].dot(axis));
    }
    PlotSpec spec;
    spec.title = fmt::format("{}: force of the stems vs displacement", log.link_names()[k]);
    spec.x_label = "displacement along the stroke (mm)";
    spec.y_label = "force against the stroke (N)";
    spec.series.push_back(std::move(series));
    write_svg(out / fmt::format("force_{}.svg", log.link_names()[k]), svg_line_plot(spec));
  }
}

Summary make_summary(const Scenario& sc, const Simulation& sim, const SensorLog& log,
                     double wall_seconds, int threads) {
  const Model& m = sim.model();
  const State& s = sim.state();
  Summary out;
  out.scenario = sc.name;
  out.time_step = m.adaptive_time_step && s.step > 0 ? s.time / static_cast<double>(s.step) : m.time_step;
  out.time_step_limit = m.time_step_limit;
  out.time_step_mode = m.adaptive_time_step ? "adaptive" : (sc.simulation.auto_time_step ? "auto" : "fixed");
  out.time_step_min = s.shortest_step;
  out.time_step_max = s.longest_step;
  out.steps = s.step;
  out.simulated_time = s.time;
  out.wall_time = wall_seconds;
  out.segments = static_cast<long long>(m.segments.size());
  out.threads = threads;
  const EnergyLedger& e = s.energy;
  out.energy.kinetic = e.kinetic;
  out.energy.elastic = e.elastic();
  out.energy.damping = e.dissipated_damping;
  out.energy.friction = e.dissipated_friction();
  out.energy.plastic = e.dissipated_plastic;
  out.energy.fracture = e.dissipated_fracture;
  out.energy.external_work = e.external_work;
  const double scale = std::max({std::abs(e.external_work), e.kinetic + e.elastic() + e.dissipated(),
                                 std::abs(e.initial_total), 1e-300});
  out.energy.balance_error = std::abs(e.imbalance()) / scale;
  for (std::size_t k = 0; k < log.link_names().size(); ++k) {
    out.peak_force[log.link_names()[k]] = log.peak_axial_force(k, link_axis_world(sim, k));
  }
  for (int st = 0; st < static_cast<int>(Stage::Count); ++st) {
    out.stage_time[std::string(kStageNames[st])] = sim.timer().seconds(static_cast<Stage>(st));
  }
  if (m.machine) {
    // README "Load-driven joints": where each joint that follows a load ended.
    const MachineModel& machine = *m.machine;
    for (std::size_t j = 0; j < machine.joint_load.size(); ++j) {
      if (!machine.joint_load[j]) continue;
      out.extra["load_driven_joints"][machine.description.joints[j].name] = {
          {"final_position", s.machine_position[j]}, {"final_velocity", s.machine_velocity[j]}};
    }
  }
  out.damaged_length_fraction = damaged_length_fraction(m, s);
  out.mass_scaling = m.mass_scaling;
  out.kinetic_to_elastic_ratio = e.elastic() > 0.0 ? e.kinetic / e.elastic() : 0.0;
  return out;
}

std::vector<Vec3> probe_positions(const Scenario& sc, const Simulation& sim) {
  std::vector<Vec3> out;
  for (const ProbeSpec& p : sc.output.probes) {
    const auto [segment, local] = stem_point_at(sim.model(), p.stem, p.at);
    out.push_back(sim.state().position[segment] + sim.state().orientation[segment] * local);
  }
  return out;
}

void check_probes(const Scenario& sc, const Model& m) {
  for (std::size_t i = 0; i < sc.output.probes.size(); ++i) {
    const ProbeSpec& p = sc.output.probes[i];
    if (p.stem >= static_cast<int>(m.stems.size())) {
      throw InputError(p.source.file, p.source.line, p.source.key + ".stem",
                       "a stem index below " + std::to_string(m.stems.size()),
                       std::to_string(p.stem));
    }
  }
}

nlohmann::json probes_json(const Scenario& sc, const std::vector<Vec3>& start,
                           const std::vector<Vec3>& end) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < sc.output.probes.size(); ++i) {
    const Vec3 d = end[i] - start[i];
    out[sc.output.probes[i].name] = {{"x", end[i].x()},  {"y", end[i].y()},  {"z", end[i].z()},
                                     {"dx", d.x()},      {"dy", d.y()},      {"dz", d.z()},
                                     {"displacement", d.norm()}};
  }
  return out;
}

}  // namespace stemsim
