// URDF <mimic> joints (machines/README.md, README "Machines"): a mimic joint follows its
// source, q = multiplier q_source + offset, through chains of mimics, with the velocity
// multiplier v_source, and the link it carries is a load cell like any moving link.
// data/mimic-press.urdf: top_plate_slide on a ramp of +2 mm/s; side_plate_slide mimics it
// (multiplier -2, offset 1 mm, axis given as 0 0 2), far_plate_slide mimics side_plate_slide
// (multiplier 0.5, offset 0.5 mm).
#include <gtest/gtest.h>

#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

constexpr double kVelocity = 0.002;  // m/s, top_plate_slide's ramp
double side_position(double t) { return -2.0 * kVelocity * t + 0.001; }       // m
double far_position(double t) { return 0.5 * side_position(t) + 0.0005; }     // m

TEST(MimicJoint, FollowersMoveAsMultiplierTimesTheSourcePlusOffsetThroughAChain) {
  const Scenario sc = read_scenario(data_dir() / "mimic-ramp.yaml");
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
  const MachineModel& machine = *sim.model().machine;
  const int top = machine.description.find_link("top_plate");
  const int side = machine.description.find_link("side_plate");
  const int far = machine.description.find_link("far_plate");
  const int side_joint = machine.description.find_joint("side_plate_slide");
  const int far_joint = machine.description.find_joint("far_plate_slide");
  ASSERT_GE(side_joint, 0);
  ASSERT_GE(far_joint, 0);
  for (int k = 0; k <= 400; ++k) {
    const double t = sim.state().time;
    const auto& poses = sim.link_poses();
    ASSERT_NEAR(poses.at(top).translation().z(), 0.0035 + kVelocity * t, 1e-15) << "t = " << t;
    ASSERT_NEAR(poses.at(side).translation().z(), side_position(t), 1e-15) << "t = " << t;
    ASSERT_NEAR(poses.at(far).translation().z(), far_position(t), 1e-15) << "t = " << t;
    EXPECT_DOUBLE_EQ(poses.at(side).translation().x(), 0.3);
    EXPECT_DOUBLE_EQ(poses.at(far).translation().x(), -0.3);
    ASSERT_DOUBLE_EQ(sim.state().machine_velocity[side_joint], -2.0 * kVelocity);
    ASSERT_DOUBLE_EQ(sim.state().machine_velocity[far_joint], -kVelocity);
    sim.step();
  }
}

TEST(MimicJoint, LinksCarriedByMimicsAreLoadCellsInSensorsCsv) {
  TempDir out("mimic");
  const CsvTable sensors = run_for_sensors(read_scenario(data_dir() / "mimic-ramp.yaml"), out.path());
  const std::vector<double> time = sensors.column("time");
  const std::vector<double> side = sensors.column("side_plate.position");
  const std::vector<double> far = sensors.column("far_plate.position");
  ASSERT_GE(time.size(), 40u);
  ASSERT_EQ(side.size(), time.size());
  ASSERT_EQ(far.size(), time.size());
  for (std::size_t i = 0; i < time.size(); ++i) {
    EXPECT_NEAR(side[i], side_position(time[i]), 1e-12) << "t = " << time[i];
    EXPECT_NEAR(far[i], far_position(time[i]), 1e-12) << "t = " << time[i];
  }
}

}  // namespace
}  // namespace stemsim::test
