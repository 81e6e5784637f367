#pragma once
// A scenario that uses every section, a params file, a motion table and every kind of
// distribution; shared by the round-trip and override tests.
#include <string>

#include "test_files.hpp"

namespace stemsim::test {

inline const char* kFullScenario = R"(name: full-scenario
machine: machine/press.urdf
packages: {press: machine}
link_materials: {top_plate: steel, belt: rubber}
motion:
  - joint: top_plate_slide
    profile: {type: ramp, velocity: -0.005, start_time: 0.01}
  - joint: cycler
    profile: {type: cycles, velocity: 0.005, amplitudes: [0.001, 0.002]}
  - joint: table_joint
    profile: {type: table, file: stroke.csv}
  - joint: plunger
    profile: {type: crank, radius: 0.35, rod: 1.2, rpm: 90, phase: 0.5}
  - joint: still
    profile: {type: hold}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    yield_stress: 2.0e7
    hoop_modulus: 3.0e9
    joint_damping: 0.1
    critical_moment: 0.02
    buckled_bending_factor: 0.05
    contact:
      steel: {model: plastic, params: params/wheat-steel.yaml}
      wheat:
        model: plastic
        loading:
          table: {deformation: [0, 1.0e-4, 3.0e-4], force_per_length: [0, 900, 1500]}
        plasticity:
          elastic_limit: 2.0e-5
          unload_exponent: 1.5
          table: {d_max: [0, 1.0e-4, 5.0e-4], d_p: [0, 4.0e-5, 3.0e-4]}
        damping: {ratio: 0.2}
      rubber: {model: hertz, k: 1.0e6, damping: {restitution: 0.8}}
    friction: {steel: 0.27, wheat: {mu: 0.23, gamma_t: 5.0}}
  barley:
    wall_density: 1300
    youngs_modulus: 4.0e9
    contact:
      steel: {model: linear, k: 2.0e4}
      wheat:
        model: plastic
        loading: {plate_test: {gap_reduction: [0, 2.0e-4, 6.0e-4], force: [0, 3, 5], sample_length: 0.01}}
        plasticity: {lambda_p: 0.5}
stems:
  - material: wheat
    count: 3
    length: {dist: normal, mean: 0.05, sd: 0.005, min: 0.04, max: 0.06}
    outer_diameter: {dist: lognormal, mean: 0.0035, sd: 0.0003}
    wall_thickness: {dist: uniform, min: 0.0004, max: 0.0006}
    segments: 12
    curvature: {dist: empirical, values: [0, 2, 4], weights: [1, 2, 1]}
    curvature_direction: [0, 0, 2]
    taper: 0.9
    damaged: true
    placement: {type: line, start: [0, 0, 0.00175], direction: [2, 0, 0], spacing: 0.01, offset_direction: [0, 1, 0]}
    supports:
      - {at: start, type: clamped}
      - {at: 0.5, type: pinned}
    loads:
      - {at: end, force: [0, 0, -0.01]}
    initial_velocity: [0.1, 0, 0]
    initial_angular_velocity: [0, 0, 1]
  - material: barley
    count: 20
    length: 0.1
    outer_diameter: 0.004
    wall_thickness: 0.0004
    placement: {type: fill, region: {box: [[0, 0, 0], [0.2, 0.2, 0.1]]}, orientation: aligned, direction: [0, 1, 0]}
simulation:
  duration: 0.4
  time_step: 1.0e-6
  safety_factor: 0.5
  mass_scaling: 100
  gravity: [0, 0, -9.81]
  global_damping: 2
  seed: 42
  history_stations: 8
output:
  every: 0.001
  vtk: false
  plots: true
expect:
  - {metric: peak_force.top_plate, value: 12.3, rel_tol: 0.05}
  - {metric: damaged_fraction, value: 0, abs_tol: 0.01}
)";

inline const char* kWheatSteelParams = R"(model: plastic
loading:
  curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}
plasticity: {elastic_limit: 6.0e-5, lambda_p: 0.6, unload_exponent: 2.0}
damage:
  crack_deformation: 8.0e-4
  bending_factor: 0.1
  damaged:
    loading:
      curve: {k_e: 3.0e6, f_y: 200}
damping: {restitution: 0.5}
)";

inline const char* kStrokeCsv = "time (s),position (m)\n0,0\n0.1,0.002\n0.2,0.001\n";

/// Writes the full scenario (with `scenario` as its text) and its companion files into `dir`.
inline std::filesystem::path write_full_scenario(const TempDir& dir,
                                                 const std::string& scenario = kFullScenario,
                                                 const std::string& params = kWheatSteelParams,
                                                 const std::string& csv = kStrokeCsv) {
  dir.write("machine/press.urdf", "<robot name=\"press\"/>\n");
  dir.write("params/wheat-steel.yaml", params);
  dir.write("stroke.csv", csv);
  return dir.write("scenario.yaml", scenario);
}

}  // namespace stemsim::test
