// Issue 3 / physics.md §4: ramp and slider-crank profiles move the link to the analytic
// position through a whole run: the sensors.csv `<link>.position` column at every record, and
// the link's world pose and joint velocity at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "scenario/scenario_reader.hpp"
#include "model/machine_model.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

constexpr double kGapAtZero = 0.0035;  // m, top plate bottom surface height at position 0

struct Analytic {
  std::function<double(double)> position;  // m at t (s)
  std::function<double(double)> velocity;  // m/s at t
};

// Ramp: x = v t.
constexpr double kRampVelocity = 0.002;  // m/s, data/ramp-motion.yaml
const Analytic kRamp = {[](double t) { return kRampVelocity * t; },
                        [](double) { return kRampVelocity; }};

// Slider-crank from top dead centre: x(theta) = r cos theta + sqrt(l^2 - r^2 sin^2 theta),
// position = x(theta) - (r + l), theta = 2 pi rpm / 60 t (data/crank-motion.yaml).
constexpr double kCrankRadius = 0.001, kRod = 0.003, kRpm = 600;  // m, m, rev/min
constexpr double kOmega = 2.0 * std::numbers::pi * kRpm / 60.0;   // rad/s
const Analytic kCrank = {
    [](double t) {
      const double th = kOmega * t, r = kCrankRadius, l = kRod;
      return r * std::cos(th) + std::sqrt(l * l - r * r * std::sin(th) * std::sin(th)) - (r + l);
    },
    [](double t) {
      const double th = kOmega * t, r = kCrankRadius, l = kRod, s = std::sin(th);
      return kOmega * (-r * s - r * r * s * std::cos(th) / std::sqrt(l * l - r * r * s * s));
    }};

/// Returns the recorded positions.
std::vector<double> expect_sensor_positions(const std::string& scenario, const Analytic& analytic,
                                            double travel) {
  TempDir out("motion");
  const Scenario sc = read_scenario(data_dir() / scenario);
  const CsvTable sensors = run_for_sensors(sc, out.path());
  const std::vector<double> time = sensors.column("time");
  const std::vector<double> position = sensors.column("top_plate.position");
  EXPECT_GE(time.size(), 100u);
  EXPECT_NEAR(time.back(), sc.simulation.duration, 1e-4);
  for (std::size_t i = 0; i < time.size(); ++i) {
    EXPECT_NEAR(position[i], analytic.position(time[i]), 1e-12 * travel) << "t = " << time[i];
  }
  // The load cell reads nothing: the stem is far away.
  for (double f : sensors.column("top_plate.fz")) EXPECT_EQ(f, 0.0);
  return position;
}

void expect_link_poses(const std::string& scenario, const Analytic& analytic, double travel) {
  const Scenario sc = read_scenario(data_dir() / scenario);
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
  const MachineModel& machine = *sim.model().machine;
  const int link = machine.description.find_link("top_plate");
  const int steps =
      kSanitized ? 500 : static_cast<int>(sc.simulation.duration / sim.model().time_step);
  for (int k = 0; k <= steps; ++k) {
    const double t = sim.state().time;
    const Eigen::Isometry3d& pose = sim.link_poses().at(link);
    ASSERT_NEAR(pose.translation().z(), kGapAtZero + analytic.position(t), 1e-12 * travel)
        << "t = " << t;
    ASSERT_NEAR(pose.translation().head<2>().norm(), 0.0, 1e-15);
    ASSERT_NEAR(sim.state().machine_position.at(0), analytic.position(t), 1e-12 * travel);
    ASSERT_NEAR(sim.state().machine_velocity.at(0), analytic.velocity(t), 1e-9 * travel * kOmega)
        << "t = " << t;
    sim.step();
  }
}

TEST(MotionProfileRun, RampMovesTheLinkToVTimes) {
  const std::vector<double> x = expect_sensor_positions("ramp-motion.yaml", kRamp, 2e-4);
  ASSERT_FALSE(x.empty());
  EXPECT_NEAR(x.back(), kRampVelocity * 0.1, 1e-4 * kRampVelocity);  // v t at t = 0.1 s
  expect_link_poses("ramp-motion.yaml", kRamp, 2e-4);
}

TEST(MotionProfileRun, CrankMovesTheLinkOnTheSliderCrankLaw) {
  const std::vector<double> x =
      expect_sensor_positions("crank-motion.yaml", kCrank, 2.0 * kCrankRadius);
  ASSERT_FALSE(x.empty());
  // Bottom dead centre (half a turn, t = 0.05 s, recorded within half a step): -2 r; after a
  // whole turn back at top dead centre.
  EXPECT_NEAR(*std::min_element(x.begin(), x.end()), -2.0 * kCrankRadius, 1e-8);
  EXPECT_NEAR(x.back(), 0.0, 1e-8);
  expect_link_poses("crank-motion.yaml", kCrank, 2.0 * kCrankRadius);
}

}  // namespace
}  // namespace stemsim::test
