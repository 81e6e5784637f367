#pragma once
// Tiny scenarios for the regress / sweep / report tests (sub-second runs, also under ASan):
// a 4-segment straw pressed 0.2 mm by the shipped plate press with the linear law, and a
// 4-segment cantilever without a machine.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "repo_paths.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {

/// The plate scenario named `name`, followed by `expect` (a YAML `expect:` block or "").
inline std::string tiny_plate(const std::string& name, const std::string& expect) {
  return "name: " + name + "\nmachine: " +
         source_path("machines/plate-press/plate-press.urdf").string() + R"(
motion:
  - joint: top_plate_slide
    profile: {type: ramp, velocity: -0.05}   # 0.2 mm in 4 ms
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    contact:
      steel: {model: linear, k: 1.0e5, damping: {restitution: 0.5}}
stems:
  - material: wheat
    count: 1
    length: 0.02
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement: {type: line, start: [-0.01, 0, 0.00175], direction: [1, 0, 0]}
simulation: {duration: 0.004, mass_scaling: 100}
output: {every: 0.0002, vtk: false}
)" + expect;
}

inline std::string tiny_cantilever(const std::string& name, const std::string& expect) {
  return "name: " + name + R"(
materials:
  wheat: {wall_density: 1500, youngs_modulus: 5.0e9, shear_modulus: 4.0e8}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement: {type: line, start: [0, 0, 0], direction: [1, 0, 0]}
    supports: [{at: start, type: clamped}]
    loads: [{at: end, force: [0, 0, -0.01]}]
simulation: {duration: 0.002, global_damping: 5522}
output: {every: 0.0005, vtk: false, probes: [{name: tip, stem: 0, at: 1.0}]}
)" + expect;
}

/// `python3 tests/app/<script> <args>` with its output; exit code as the script's.
inline CliResult run_script(const std::string& script, const std::string& args) {
  return run_command("python3 " + source_path("tests/app/" + script).string() + " " + args +
                     " 2>&1");
}

}  // namespace stemsim::test
