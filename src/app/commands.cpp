#include "app/commands.hpp"

#include <cmath>
#include <filesystem>
#include <yaml-cpp/yaml.h>
#include <fmt/format.h>

#include "app/run_scenario.hpp"
#include "bulk/bulk_meter.hpp"
#include "core/input_error.hpp"
#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"

namespace stemsim {

namespace fs = std::filesystem;

int run_command(const RunCommand& cmd) {
  const Scenario sc = read_scenario(cmd.scenario, cmd.overrides);
  RunOptions options;
  options.out_dir = cmd.out_dir;
  options.threads = cmd.threads;
  options.quiet = cmd.quiet;
  options.resume = cmd.resume;
  options.from = cmd.from;
  return run_scenario(sc, options).exit_code;
}

int check_command(const CheckCommand& cmd) {
  const Scenario sc = read_scenario(cmd.scenario, cmd.overrides);
  const BuiltScenario built = build_scenario(sc);
  const Model& m = *built.model;
  fmt::print("scenario '{}' ({}) is valid\n", sc.name, sc.file);
  fmt::print("  stems: {} ({} segments, {} joints and supports, {} point loads)\n", m.stems.size(),
             m.segments.size(), m.joints.size(), m.loads.size());
  fmt::print("  materials: {}\n", m.materials.size());
  if (m.machine) {
    fmt::print("  machine: {} ({} links, {} joints)\n", sc.machine_file,
               m.machine->description.links.size(), m.machine->description.joints.size());
    for (const MotionSpec& mo : sc.motion) {
      const int j = m.machine->description.find_joint(mo.joint);
      if (j >= 0 && m.machine->load_driven(j)) {
        fmt::print("    joint '{}' follows the load ({} kg{})\n", mo.joint,
                   m.machine->joint_load[j]->inertia,
                   m.machine->description.joints[j].type == JointType::Revolute ? " m^2" : "");
      } else {
        fmt::print("    motion on joint '{}'\n", mo.joint);
      }
    }
  }
  if (m.adaptive_time_step)
    fmt::print("  time step: adaptive, each step from the stiffness in use{}, duration {:.4g} s\n",
               std::isfinite(m.time_step_limit)
                   ? fmt::format(" (auto would use {:.4g} s, from every law at its stiffest)", m.time_step)
                   : std::string(),
               m.duration);
  else
    fmt::print("  time step: {:.4g} s (stable limit {:.4g} s{}), duration {:.4g} s, {} steps\n",
               m.time_step, m.time_step_limit, sc.simulation.auto_time_step ? ", auto" : "",
               m.duration, static_cast<long long>(std::ceil(m.duration / m.time_step)));
  for (const PhaseSpec& p : sc.phases) {
    if (p.has_until)
      fmt::print("  phase '{}': until kinetic/elastic < {:.3g} (at most {:.4g} s), motions {}\n",
                 p.name, p.until_kinetic_to_elastic, p.max_time, p.motions_run ? "run" : "hold");
    else
      fmt::print("  phase '{}': {:.4g} s, motions {}\n", p.name, p.duration,
                 p.motions_run ? "run" : "hold");
  }
  if (sc.bulk) {
    // Validates the link as the run does (InputError naming bulk.link).
    const BulkMeter meter(*sc.bulk, m, built.state,
                          m.machine->description.link_poses(built.state.machine_position));
    fmt::print("  bulk: link '{}', area {:.4g} m^2, height at position 0 {:.4g} m\n", sc.bulk->link,
               sc.bulk->area, sc.bulk->height_at_zero);
  }
  fmt::print("  output every {:.4g} s, vtk {}", m.output_every, sc.output.vtk ? "on" : "off");
  if (sc.output.checkpoint_every > 0.0)
    fmt::print(", checkpoint every {:.4g} s", sc.output.checkpoint_every);
  fmt::print("\n");
  for (const ExpectSpec& x : sc.expect) {
    switch (x.kind) {
      case ExpectSpec::Kind::Value:
        fmt::print("  expect {} = {} (rel_tol {}, abs_tol {})\n", x.metric, x.value, x.rel_tol,
                   x.abs_tol);
        break;
      case ExpectSpec::Kind::Range:
        fmt::print("  expect {} in [{}, {}]\n", x.metric, x.min ? fmt::format("{}", *x.min) : "-inf",
                   x.max ? fmt::format("{}", *x.max) : "inf");
        break;
      case ExpectSpec::Kind::Curve:
        fmt::print("  expect curve {} vs {} like {}{} (rms_tol {}, max_tol {})\n", x.curve, x.x,
                   x.reference, fs::exists(x.reference) ? "" : " (missing: regress --update writes it)",
                   x.rms_tol, x.max_tol);
        break;
    }
  }
  return 0;
}

}  // namespace stemsim
