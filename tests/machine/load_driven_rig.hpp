#pragma once
// The load-driven joint tests' rig: the shipped plate press (machines/plate-press: base plate
// fixed, top plate on the prismatic joint top_plate_slide along +z, its face 3.5 mm above the
// base plate's at q = 0) written with an <inertial> on the top plate, and scenarios whose
// motion gives that joint a load-driven profile.
#include <fmt/format.h>

#include <string>

#include "repo_paths.hpp"
#include "wheat_material.hpp"

namespace stemsim::test {

struct LoadDrivenRig {
  std::string inertial = "<inertial><mass value=\"0.5\"/>"
                         "<inertia ixx=\"1e-3\" iyy=\"1e-3\" izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
                         "</inertial>";             // of the top plate; "" for none
  std::string limit = "<limit lower=\"-0.0035\" upper=\"0.05\" effort=\"1e4\" velocity=\"1\"/>";
  std::string joint = "top_plate_slide";
  std::string profile = "{type: force, force: 2.0}";  // of `joint`
  std::string gravity = "[0, 0, 0]";
  std::string time_step = "1.0e-5";                   // or auto
  double duration = 0.02;                             // s
  double every = 0.001;                               // s, sensors.csv records
  std::string output_extra;                           // more `output:` lines
  // Straws lying on the base plate (a bed under the top plate), else one far below it.
  bool bed = false;
  // Of the straws: 1e3 keeps their weight (2.8 N each) on the floor elastic and settles the
  // bed within 0.04 s.
  double mass_scaling = 1.0e3;
};

inline std::string load_driven_urdf(const LoadDrivenRig& r) {
  const std::string plate = source_path("meshes/plate.stl").string();
  return fmt::format(R"(<?xml version="1.0"?>
<robot name="spring-press">
  <link name="base_plate">
    <collision>
      <geometry><mesh filename="{0}" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="top_plate">
    {1}
    <collision>
      <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
      <geometry><mesh filename="{0}" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="top_plate_slide" type="prismatic">
    <parent link="base_plate"/>
    <child link="top_plate"/>
    <origin xyz="0 0 0.0035" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    {2}
  </joint>
</robot>
)",
                     plate, r.inertial, r.limit);
}

/// The scenario text; the URDF is `urdf` (written by the caller from load_driven_urdf).
inline std::string load_driven_scenario(const LoadDrivenRig& r, const std::string& urdf) {
  // Three straws of 40 mm (8 segments) on the base plate, 10 mm apart, touching the top plate's
  // face at q = 0; or one short straw 0.5 m below everything (no contact in the run).
  const std::string stems =
      r.bed ? "  - material: wheat\n    count: 3\n    length: 0.04\n    outer_diameter: 0.0035\n"
              "    wall_thickness: 0.0005\n    segments: 8\n"
              "    placement: {type: line, start: [-0.02, -0.01, 0.00175], direction: [1, 0, 0], "
              "spacing: 0.01, offset_direction: [0, 1, 0]}\n"
            : "  - material: wheat\n    count: 1\n    length: 0.01\n    outer_diameter: 0.0035\n"
              "    wall_thickness: 0.0005\n    segments: 1\n"
              "    placement: {type: line, start: [0, 0, -0.5], direction: [1, 0, 0]}\n";
  return fmt::format(R"(name: load-driven-press
machine: {}
motion:
  - joint: {}
    profile: {}
{}stems:
{}simulation:
  duration: {}
  time_step: {}
  mass_scaling: {}
  gravity: {}
  seed: 1
output:
  every: {}
  vtk: false
{})",
                     urdf, r.joint, r.profile, wheat_materials_yaml(), stems, r.duration, r.time_step, r.mass_scaling,
                     r.gravity, r.every, r.output_extra);
}

}  // namespace stemsim::test
