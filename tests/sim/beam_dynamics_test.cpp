// Dynamic checks of the stem model: first cantilever frequency (physics.md §1), energy
// conservation without damping and angular momentum conservation of a tumbling stem (§5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/integrator.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "stems/stem_builder.hpp"
#include "wheat_fixture.hpp"

namespace stemsim {
namespace {

using test::single_stem;

Vec3 tip(const Simulation& sim) {
  const auto [segment, local] = stem_point_at(sim.model(), 0, 1.0);
  return sim.state().position[segment] + sim.state().orientation[segment] * local;
}

TEST(BeamDynamics, CantileverFirstNaturalFrequency) {
  const double L = 0.05;
  Scenario sc = single_stem(L, 10, 0.0);
  sc.stems[0].supports.push_back({0.0, SupportSpec::Type::Clamped});
  BuiltScenario built = build_scenario(sc);
  // Start from the first-mode shape: transverse velocity ~ the static deflection shape
  // (close to mode 1), released from the straight position.
  State& s = built.state;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const double x = s.position[i].x() / L;
    s.velocity[i] = Vec3(0, 0, 1e-3 * x * x * (3.0 - x));  // m/s
  }
  Simulation sim(built.model, std::move(built.state));
  const double rho_a = test::kWallDensity * test::wheat_section().area();
  const double f1 = 1.8751 * 1.8751 / (2.0 * std::numbers::pi) *
                    std::sqrt(test::wheat_EI() / (rho_a * std::pow(L, 4)));  // Hz
  // Count upward zero crossings of the tip displacement over ~10 periods.
  double previous = tip(sim).z();
  std::vector<double> crossings;
  while (sim.state().time < 10.5 / f1) {
    sim.step();
    const double z = tip(sim).z();
    if (previous < 0.0 && z >= 0.0) {
      // Linear interpolation of the crossing time.
      const double dt = sim.model().time_step;
      crossings.push_back(sim.state().time - dt * z / (z - previous));
    }
    previous = z;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  std::printf("cantilever first frequency / analytic = %.5f\n", (1.0 / period) / f1);
  EXPECT_NEAR((1.0 / period) / f1, 1.0, 0.03);
}

/// A free, undamped stem with a bending vibration and a rigid-body spin.
BuiltScenario free_vibrating_stem(int segments) {
  const double L = 0.05;
  Scenario sc = single_stem(L, segments, 0.0);
  sc.stems[0].initial_angular_velocity = Vec3(3.0, 40.0, -25.0);  // rad/s, oblique tumbling
  BuiltScenario built = build_scenario(sc);
  State& s = built.state;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    const double x = s.position[i].x() / L;
    s.velocity[i] += Vec3(0, 5e-3 * std::cos(2 * std::numbers::pi * x), 1e-2 * std::sin(3 * x));
  }
  return built;
}

Vec3 total_angular_momentum(const Simulation& sim) {
  Vec3 L = Vec3::Zero();
  const auto& s = sim.state();
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    L += s.position[i].cross(sim.model().segments.mass[i] * s.velocity[i]) + s.angular_momentum[i];
  }
  return L;
}

TEST(BeamDynamics, FreeUndampedStemConservesEnergy) {
  BuiltScenario built = free_vibrating_stem(12);
  Simulation sim(built.model, std::move(built.state));
  const auto total = [&] { return sim.state().energy.kinetic + sim.state().energy.elastic(); };
  const double e0 = total();
  ASSERT_GT(e0, 0.0);
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    sim.step();
    worst = std::max(worst, std::abs(total() - e0) / e0);
  }
  std::printf("free stem, 1e5 steps: largest relative energy error %.3e\n", worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(sim.state().energy.elastic(), 0.0);  // the stem really vibrated
}

TEST(BeamDynamics, TumblingStemConservesAngularMomentum) {
  BuiltScenario built = free_vibrating_stem(10);
  Simulation sim(built.model, std::move(built.state));
  const Vec3 L0 = total_angular_momentum(sim);
  const Quat q0 = sim.state().orientation[0];
  for (int k = 0; k < 50000; ++k) sim.step();
  const Vec3 L1 = total_angular_momentum(sim);
  std::printf("tumbling stem: relative angular momentum change %.3e\n",
              (L1 - L0).norm() / L0.norm());
  EXPECT_LT((L1 - L0).norm(), 1e-9 * L0.norm());
  // And the stem did tumble: its first segment turned by more than half a radian.
  EXPECT_GT(q0.angularDistance(sim.state().orientation[0]), 0.5);
}

}  // namespace
}  // namespace stemsim

namespace stemsim {
namespace {

TEST(Stability, TimeStepBeyondTheLimitIsDetectedAsUnstable) {
  Scenario sc = test::single_stem(0.05, 10, 0.0);
  sc.stems[0].supports.push_back({0.0, SupportSpec::Type::Clamped});
  sc.stems[0].loads.push_back({1.0, Vec3(0, 0, -0.01)});
  BuiltScenario built = build_scenario(sc);
  built.model->time_step = 3.0 * built.model->time_step_limit;  // what the builder refuses
  Simulation sim(built.model, std::move(built.state));
  bool thrown = false;
  try {
    for (int k = 0; k < 100000; ++k) sim.step();
  } catch (const SimulationUnstable& e) {
    thrown = true;
    EXPECT_GT(e.time(), 0.0);
    EXPECT_NE(std::string(e.what()).find("unstable at t ="), std::string::npos);
  }
  EXPECT_TRUE(thrown);
}

TEST(Stability, AutoTimeStepIsStableAndBelowTheLimit) {
  Scenario sc = test::single_stem(0.05, 10, 0.0);
  sc.stems[0].supports.push_back({0.0, SupportSpec::Type::Clamped});
  sc.stems[0].loads.push_back({1.0, Vec3(0, 0, -0.01)});
  BuiltScenario built = build_scenario(sc);
  EXPECT_LT(built.model->time_step, built.model->time_step_limit);
  // Just below the estimated limit the scheme still holds: the estimate is not optimistic.
  built.model->time_step = 0.95 * built.model->time_step_limit;
  Simulation sim(built.model, std::move(built.state));
  for (int k = 0; k < 20000; ++k) sim.step();
  EXPECT_TRUE(std::isfinite(sim.state().energy.kinetic));
}

}  // namespace
}  // namespace stemsim
