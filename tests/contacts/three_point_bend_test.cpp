// Issue 3 / physics.md §1: three-point bending of a wheat straw through the shipped rig
// (machines/three-point-bend): the slope of nose force vs nose displacement is 48 E I / L^3.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "app/run_scenario.hpp"
#include "scenario/scenario_reader.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

constexpr double kSpan = 0.08;            // m, machines/README.md
constexpr double kOuterRadius = 1.75e-3;  // m
constexpr double kWall = 0.5e-3;          // m
constexpr double kYoungs = 5.0e9;         // Pa

double beam_stiffness() {  // N/m, 48 E I / L^3 with I = pi/4 (R^4 - Ri^4)
  const double ri = kOuterRadius - kWall;
  const double I = std::numbers::pi / 4.0 * (std::pow(kOuterRadius, 4) - std::pow(ri, 4));
  return 48.0 * kYoungs * I / std::pow(kSpan, 3);
}

/// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

TEST(ThreePointBend, NoseForceSlopeIs48EIOverLCubed) {
  TempDir out("three-point-bend");
  std::vector<std::string> overrides = {"output.vtk=false"};
  // Under the sanitizers (~100x slower) only the first 0.02 mm: too short for the slope.
  if (kSanitized)
    overrides.insert(overrides.end(), {"simulation.duration=0.02", "output.every=0.002"});
  const Scenario sc =
      read_scenario(source_dir() / "machines/three-point-bend/three-point-bend.yaml", overrides);
  RunOptions options;
  options.out_dir = out.path();
  options.quiet = true;
  const RunOutcome outcome = run_scenario(sc, options);
  ASSERT_NE(outcome.exit_code, 3) << "unstable";

  const CsvTable sensors = read_csv(out / "sensors.csv");
  const std::vector<double> position = sensors.column("nose.position");
  const std::vector<double> force = sensors.column("nose.fz");
  ASSERT_GE(position.size(), 3u);
  // Deflection = -position (the nose moves down); fit past the start-up transient.
  double travel = 0.0;
  for (double p : position) travel = std::max(travel, -p);
  std::vector<double> x, y;
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (-position[i] >= 0.3 * travel) {
      x.push_back(-position[i]);
      y.push_back(force[i]);
    }
  }
  const double measured = slope(x, y), analytic = beam_stiffness();
  std::cout << "  nose travel " << travel * 1e3 << " mm, slope " << measured
            << " N/m, 48 EI / L^3 = " << analytic
            << " N/m, ratio - 1 = " << measured / analytic - 1.0 << "\n";
  EXPECT_GT(force.back(), 0.0);
  if (!kSanitized) {
    EXPECT_NEAR(measured / analytic, 1.0, 0.05);
    EXPECT_GT(travel, 1.4e-3);
    // The scenario's own expectations (peak_force.nose, the beam-theory golden curve) hold,
    // as `stemsim regress` checks.
    EXPECT_EQ(outcome.exit_code, 0);
    ASSERT_EQ(outcome.summary["expect"].size(), 2u);
    for (const auto& e : outcome.summary["expect"]) EXPECT_TRUE(e.value("passed", false)) << e.dump();
  }
}

}  // namespace
}  // namespace stemsim::test
