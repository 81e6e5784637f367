#pragma once
// A small square baler for the feed tests (the shipped machines/square-baler URDF): `count`
// wheat straws of 80 mm in `segments` segments per charge, the crank at `rpm`, phase `phase`.
#include <string>

#include <fmt/format.h>

#include "repo_paths.hpp"
#include "wheat_material.hpp"

namespace stemsim::test {

struct BalerCase {
  int count = 8;
  int segments = 2;
  double rpm = 93.0;
  double phase = 3.141592653589793;  // rad: starts retracted
  double duration = 1.3;             // s
  double checkpoint_every = 0.0;     // s, 0 = none
  double mass_scaling = 1.0e3;
  std::string machine;               // URDF path; "" = the shipped square baler
};

inline std::string baler_scenario(const BalerCase& c) {
  const std::string machines = source_path("machines").string();
  const std::string urdf = c.machine.empty() ? machines + "/square-baler/square-baler.urdf" : c.machine;
  return fmt::format(R"(name: feed-test
machine: {8}
motion:
  - joint: plunger_crank
    profile: {{type: crank, radius: 0.0875, rod: 0.3, rpm: {1}, phase: {2}}}
{0}stems:
  - material: wheat
    count: 0
    length: 0.08
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: {3}
feed:
  joint: plunger_crank
  stems: {{group: 0, count: {4}}}
  region: {{box: [[0.004, -0.044, 0.002], [0.17, 0.044, 0.03]]}}
bulk: {{link: plunger, area: 0.01035, height_at_zero: 0.575}}
simulation:
  duration: {5}
  mass_scaling: {6}
  gravity: [0, 0, -0.0981]
  history_stations: 8
  seed: 3
output:
  every: 0.005
  vtk: false
  plots: true
  checkpoint_every: {7}
)",
                     wheat_materials_yaml(), c.rpm, c.phase, c.segments, c.count, c.duration, c.mass_scaling,
                     c.checkpoint_every, urdf);
}

}  // namespace stemsim::test
