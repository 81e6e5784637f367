#include "plate_rig.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

namespace stemsim::test {

namespace {

constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="flat-plate">
  <link name="frame"/>
  <link name="plate">
    <collision><geometry><mesh filename="plate.obj"/></geometry></collision>
  </link>
  <joint name="plate_mount" type="prismatic">
    <parent link="frame"/>
    <child link="plate"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";

}  // namespace

std::string flat_plate_scenario_head(const std::string& name) {
  return fmt::format(R"(name: {}
machine: flat-plate.urdf
motion:
  - joint: plate_mount
    profile: {{type: hold}}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
)", name);
}

std::string one_segment_plate_scenario(const std::string& name, const std::string& law,
                                       const Vec3& start, const Vec3& direction,
                                       const std::string& material_extra, const std::string& simulation) {
  return flat_plate_scenario_head(name) + fmt::format(
      R"(    contact: {{steel: {law}}}
{material_extra}stems:
  - material: wheat
    length: {length}
    outer_diameter: {diameter}
    wall_thickness: 0.0005
    segments: 1
    placement: {{type: line, start: [{sx:.17g}, {sy:.17g}, {sz:.17g}],
                direction: [{dx:.17g}, {dy:.17g}, {dz:.17g}]}}
simulation:
{simulation}output:
  vtk: false
)",
      fmt::arg("law", law), fmt::arg("material_extra", material_extra), fmt::arg("length", kStemLength),
      fmt::arg("diameter", kStemDiameter), fmt::arg("sx", start.x()), fmt::arg("sy", start.y()),
      fmt::arg("sz", start.z()), fmt::arg("dx", direction.x()), fmt::arg("dy", direction.y()),
      fmt::arg("dz", direction.z()), fmt::arg("simulation", simulation));
}

void write_flat_plate_rig(const std::filesystem::path& dir, double size, int nx, int ny) {
  write_plate_obj(dir / "plate.obj", size, nx, ny);
  write_text(dir / "flat-plate.urdf", kUrdf);
}

PlateContact plate_contact(const std::string& law, int nx, int ny, const Vec3& centre,
                           const Vec3& direction) {
  TempDir dir("plate");
  write_flat_plate_rig(dir.path(), kPlateSize, nx, ny);
  const Vec3 start = centre - 0.5 * kStemLength * direction;
  write_text(dir / "scenario.yaml",
             one_segment_plate_scenario("plate-contact", law, start, direction, "",
                                        "  duration: 0.001\n  gravity: [0, 0, 0]\n"));
  const Scenario sc = read_scenario(dir / "scenario.yaml");
  BuiltScenario built = build_scenario(sc);
  EXPECT_EQ(
      built.model->machine->link_mesh[built.model->machine->moving_links.at(0)]->triangle_count(),
      2 * nx * ny);
  // The constructor evaluates the forces at t = 0, at rest: no damping, no friction.
  Simulation sim(built.model, std::move(built.state));
  PlateContact out;
  out.on_plate = sim.link_loads().at(0).force;
  out.on_stem = sim.state().force.at(0);
  return out;
}

}  // namespace stemsim::test
