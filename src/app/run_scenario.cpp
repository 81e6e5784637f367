#include "app/run_scenario.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "app/energy_release_check.hpp"
#include "app/expectation_check.hpp"
#include "app/output_records.hpp"
#include "app/phased_run.hpp"
#include "app/progress.hpp"
#include "output/sensors_csv.hpp"
#include "output/stems_csv.hpp"
#include "output/summary_json.hpp"
#include "output/svg_plot.hpp"
#include "output/vtk_series.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "stems/stem_builder.hpp"
#include "core/input_error.hpp"

namespace stemsim {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> moving_link_names(const Model& m) {
  std::vector<std::string> names;
  if (!m.machine) return names;
  for (int l : m.machine->moving_links) names.push_back(m.machine->description.links[l].name);
  return names;
}

/// World direction of the driven joint that carries each moving link.
Vec3 link_axis_world(const Simulation& sim, std::size_t k) {
  const MachineModel& machine = *sim.model().machine;
  const MachineJoint& joint = machine.description.joints[machine.moving_link_joint[k]];
  const auto& poses = sim.link_poses();
  const Eigen::Isometry3d world_T_joint = poses[joint.parent_link] * joint.parent_T_joint;
  return world_T_joint.linear() * joint.axis;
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

void write_force_plots(const fs::path& out, const Simulation& sim, const SensorLog& log) {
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
  out.time_step = m.time_step;
  out.time_step_limit = m.time_step_limit;
  out.steps = s.step;
  out.simulated_time = s.time;
  out.wall_time = wall_seconds;
  out.segments = static_cast<long long>(m.segments.size());
  out.threads = threads;
  const EnergyLedger& e = s.energy;
  out.energy.kinetic = e.kinetic;
  out.energy.elastic = e.elastic();
  out.energy.damping = e.dissipated_damping;
  out.energy.friction = e.dissipated_friction;
  out.energy.plastic = e.dissipated_plastic;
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
  out.damaged_length_fraction = damaged_length_fraction(m, s);
  out.mass_scaling = m.mass_scaling;
  out.kinetic_to_elastic_ratio = e.elastic() > 0.0 ? e.kinetic / e.elastic() : 0.0;
  return out;
}

/// World position of each probe (a fraction along a stem).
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

}  // namespace

RunOutcome run_scenario(const Scenario& sc, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();
  BuiltScenario built = build_scenario(sc);  // throws InputError before anything is written
  check_probes(sc, *built.model);
  built.state.motions_running = PhasedRun::first_phase_runs(sc);
  built.state.phase_damping = PhasedRun::first_phase_damping(sc);
  Simulation sim(built.model, std::move(built.state));
  const Model& m = sim.model();
  PhasedRun phased(sc, sim);  // throws InputError for a bad bulk block
  fs::create_directories(options.out_dir);
  const std::vector<Vec3> probes_start = probe_positions(sc, sim);

  SensorLog log(moving_link_names(m), phased.extra_columns());
  std::optional<VtkSeries> vtk;
  if (sc.output.vtk) vtk.emplace(options.out_dir);
  auto record = [&] {
    sim.timer().time(Stage::Output, [&] {
      if (!log.link_names().empty()) {
        SensorSample sample = sensor_sample(sim);
        sample.extra = phased.record(sim);
        log.add(sample);
      }
      if (vtk) vtk->write_frame(sim.state().time, segment_records(sim), surface_records(sim));
    });
  };

  if (!options.quiet) {
    fmt::print("stemsim {}: scenario '{}', {} stems, {} segments, time step {:.4g} s "
               "(stable limit {:.4g} s), {} thread(s)\n",
               STEMSIM_VERSION, sc.name, m.stems.size(), m.segments.size(), m.time_step,
               m.time_step_limit, threads);
  }
  ProgressLine progress(!options.quiet, phased.latest_end());
  const auto start = std::chrono::steady_clock::now();
  record();
  double next_record = m.output_every;
  int exit_code = 0;
  std::string failure;
  try {
    for (bool more = !sc.phases.empty() || m.duration > 0.5 * m.time_step; more;) {
      sim.step();
      const std::size_t phase = phased.phase_index();
      more = phased.after_step(sim);
      if (sim.state().time >= next_record - 0.5 * m.time_step) {
        record();
        next_record += m.output_every;
      } else if (!sc.phases.empty() && (phase != phased.phase_index() || !more)) {
        record();  // every phase's end is in the records
      }
      progress.update(sim.state().time, sim.state().step, phased.progress_label(),
                      phased.latest_end());
    }
  } catch (const SimulationUnstable& e) {
    exit_code = 3;
    failure = e.what();
  }
  progress.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Summary summary = make_summary(sc, sim, log, wall, threads);
  if (exit_code == 3) summary.extra["unstable"] = failure;
  std::vector<std::string> warnings = energy_release_warnings(m, sim.state());
  for (const std::string& w : phased.warnings(m.mass_scaling)) warnings.push_back(w);
  if (!warnings.empty()) summary.extra["warnings"] = warnings;
  const nlohmann::json probes = probes_json(sc, probes_start, probe_positions(sc, sim));
  nlohmann::json doc = summary_to_json(summary);
  if (!probes.empty()) doc["probes"] = probes;
  phased.summarize(doc);

  if (exit_code != 3) write_stems_csv(options.out_dir / "stems.csv", segment_records(sim));
  if (!log.link_names().empty()) {
    log.write(options.out_dir / "sensors.csv");
    if (sc.output.plots) {
      write_force_plots(options.out_dir, sim, log);
      phased.write_plots(options.out_dir);
    }
  }
  // Expectations are evaluated on the summary document and the sensors.csv just written; a
  // metric or column that does not exist is bad input (exit 2) once summary.json is written.
  const ExpectationOutcome checked = check_run_expectations(sc, doc, options.out_dir);
  doc["expect"] = checked.json;
  const bool all_passed = checked.all_passed;
  write_summary(options.out_dir / "summary.json", doc);
  if (checked.error) throw *checked.error;
  if (exit_code == 0 && !all_passed) exit_code = 1;
  if (!options.quiet) {
    fmt::print("done: {} steps in {:.3g} s wall ({:.3g} segment-steps/s), energy balance error "
               "{:.2e}; outputs in {}\n",
               sim.state().step, wall,
               wall > 0 ? static_cast<double>(m.segments.size()) * sim.state().step / wall : 0.0,
               summary.energy.balance_error, options.out_dir.string());
    for (const auto& [link, f] : summary.peak_force) fmt::print("  peak_force.{} = {:.6g} N\n", link, f);
  }
  for (const std::string& w : warnings) fmt::print(stderr, "warning: {}: {}\n", sc.file, w);
  if (!failure.empty()) fmt::print(stderr, "error: {}\n", failure);
  return RunOutcome{exit_code, doc};
}

}  // namespace stemsim
