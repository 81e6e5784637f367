// Natural shape options of a stem (physics.md §1): curvature and taper.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "stems/tube_section.hpp"
#include "wheat_fixture.hpp"

namespace stemsim {
namespace {

TEST(StemShape, NaturallyCurvedStemIsAtRestInItsOwnShape) {
  const double L = 0.1, kappa = 10.0;  // m, 1/m: a 100 mm straw bent to a 0.1 m radius
  Scenario sc = test::single_stem(L, 20, 0.0);
  sc.stems[0].curvature = Distribution::constant(kappa);
  sc.stems[0].curvature_direction = Vec3::UnitZ();
  BuiltScenario built = build_scenario(sc);
  const State initial = built.state;
  // Joint points of a polygon with equal sides l turning by kappa l lie on a circle of radius
  // l / (2 sin(kappa l / 2)); the chord between the stem ends spans L kappa of arc.
  const int n = 20;
  const double l = L / n;
  const double radius = l / (2.0 * std::sin(0.5 * kappa * l));
  const double chord = 2.0 * radius * std::sin(0.5 * kappa * L);
  const Vec3 start = initial.position[0] - initial.orientation[0] * Vec3(0.5 * l, 0, 0);
  const Vec3 end = initial.position[n - 1] + initial.orientation[n - 1] * Vec3(0.5 * l, 0, 0);
  EXPECT_NEAR((end - start).norm(), chord, 1e-12);
  EXPECT_GT(end.z(), 0.0);  // it curves towards curvature_direction
  Simulation sim(built.model, std::move(built.state));
  EXPECT_NEAR(sim.state().energy.elastic(), 0.0, 1e-18);
  for (int k = 0; k < 2000; ++k) sim.step();
  for (int i = 0; i < n; ++i) {
    EXPECT_LT((sim.state().position[i] - initial.position[i]).norm(), 1e-12);
  }
}

TEST(StemShape, TaperChangesTheSectionLinearlyAlongTheStem) {
  const double L = 0.05, taper = 0.6;
  Scenario sc = test::single_stem(L, 10, 0.0);
  sc.stems[0].taper = Distribution::constant(taper);
  BuiltScenario built = build_scenario(sc);
  const auto& seg = built.model->segments;
  for (int i = 0; i < 10; ++i) {
    const double diameter = test::kDiameter * (1.0 + (taper - 1.0) * (i + 0.5) / 10);
    EXPECT_NEAR(2.0 * seg.radius[i], diameter, 1e-15);
    const TubeSection s{0.5 * diameter, test::kWall};
    EXPECT_NEAR(seg.mass[i], test::kWallDensity * s.area() * L / 10, 1e-15);
  }
  // The joint between the thinner segments is softer in bending: k_b = E I / l.
  EXPECT_LT(built.model->joints.back().k_bend, built.model->joints.front().k_bend);
}

TEST(StemShape, DistributedDiameterIsSampledPerStemWithTheSeed) {
  Scenario sc = test::single_stem(0.05, 4, 0.0);
  sc.stems[0].count = 50;
  sc.stems[0].placement.spacing = 0.01;
  sc.stems[0].outer_diameter.kind = Distribution::Kind::Normal;
  sc.stems[0].outer_diameter.mean = 3.5e-3;
  sc.stems[0].outer_diameter.sd = 0.3e-3;
  sc.stems[0].outer_diameter.truncated = true;
  sc.stems[0].outer_diameter.min = 2.5e-3;
  sc.stems[0].outer_diameter.max = 4.5e-3;
  const BuiltScenario a = build_scenario(sc), b = build_scenario(sc);
  double mean = 0.0, var = 0.0;
  for (int s = 0; s < 50; ++s) {
    const double d = 2.0 * a.model->segments.radius[4 * s];
    EXPECT_EQ(d, 2.0 * b.model->segments.radius[4 * s]);  // same seed, same stems
    mean += d / 50;
  }
  for (int s = 0; s < 50; ++s) var += std::pow(2.0 * a.model->segments.radius[4 * s] - mean, 2) / 49;
  EXPECT_NEAR(mean, 3.5e-3, 4.0 * 0.3e-3 / std::sqrt(50.0));
  EXPECT_NEAR(std::sqrt(var), 0.3e-3, 0.1e-3);
}

}  // namespace
}  // namespace stemsim
