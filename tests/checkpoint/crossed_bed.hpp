#pragma once
// The checkpoint tests' scenario: two crossed layers of six straws (8 segments each) on the
// shipped plate press, pressed, partly released and pressed again by a table motion
// (press.csv next to the scenario: kCrossedBedPressTable), with friction against the plates
// and between the straws. By t = 0.02 s the crossings have plastic history and the friction
// springs hold force.
#include <sstream>
#include <string>

#include "repo_paths.hpp"
#include "wheat_material.hpp"

inline std::string crossed_bed_yaml(double duration, double checkpoint_every) {
  const std::string press = stemsim::test::source_path("machines/plate-press").string();
  std::ostringstream s;
  s << "name: crossed-bed-press\n"
    << "machine: " << press << "/plate-press.urdf\n"
    << R"(motion:
  - joint: top_plate_slide
    profile: {type: table, file: press.csv}
)" << stemsim::test::wheat_materials_yaml()
    << R"(stems:
  - material: wheat
    count: 6
    length: 0.04
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 8
    placement: {type: line, start: [-0.02, -0.0125, 0.00175], direction: [1, 0, 0], spacing: 0.005, offset_direction: [0, 1, 0]}
  - material: wheat
    count: 6
    length: 0.04
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 8
    placement: {type: line, start: [-0.0125, -0.02, 0.00526], direction: [0, 1, 0], spacing: 0.005, offset_direction: [1, 0, 0]}
simulation:
)"
    << "  duration: " << duration << "\n"
    << R"(  time_step: auto
  mass_scaling: 10000
  gravity: [0, 0, -9.81]
  seed: 1
output:
  every: 0.0005
  vtk: true
)"
    << "  checkpoint_every: " << checkpoint_every << "\n";
  return s.str();
}

inline constexpr const char* kCrossedBedPressTable = "time,position\n0,0.004\n0.02,0.0015\n0.03,0.0025\n0.05,0.0012\n";

