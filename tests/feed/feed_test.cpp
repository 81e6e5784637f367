// The feed of a baler (README "Square baler"): when charges arrive (the slider-crank formula,
// computed here), that they overlap nothing already there (exact segment distances), that a
// charge's stems do not depend on what it had to avoid, and the grown state.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "baler_scenario.hpp"
#include "feed/fed_charge.hpp"
#include "feed/feed_schedule.hpp"
#include "feed/grown_state.hpp"
#include "geometry/segment_segment.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

Scenario read_case(const TempDir& dir, const BalerCase& c, const std::vector<std::string>& overrides = {}) {
  return read_scenario(dir.write("baler.yaml", baler_scenario(c)), overrides);
}

/// Slider position of MotionProfile's crank, from the formula (physics.md §4).
double slider(double t, double r, double l, double rpm, double phase) {
  const auto x = [&](double theta) {
    return r * std::cos(theta) + std::sqrt(l * l - r * r * std::sin(theta) * std::sin(theta));
  };
  return x(phase + 2.0 * std::numbers::pi * rpm / 60.0 * t) - x(phase);
}

TEST(FeedSchedule, ChargesArriveWhenTheSliderIsNearestTheCrankAxleEveryRevolution) {
  TempDir dir("feed-schedule");
  // A plunger whose joint allows the slider's whole range from any start phase.
  const auto urdf = dir.write("plunger.urdf", R"(<?xml version="1.0"?>
<robot name="plunger">
  <link name="floor"><collision><origin xyz="0 0 -0.005"/><geometry><box size="1 0.2 0.01"/></geometry></collision></link>
  <link name="plunger"><collision><geometry><box size="0.01 0.088 0.11"/></geometry></collision></link>
  <joint name="plunger_crank" type="prismatic">
    <parent link="floor"/><child link="plunger"/><origin xyz="0 0 0.06"/><axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.2" effort="1" velocity="10"/>
  </joint>
</robot>
)");
  for (const double phase : {std::numbers::pi, 0.0, 0.7, 5.9}) {
    BalerCase c;
    c.phase = phase;
    c.machine = urdf.string();
    const Scenario sc = read_case(dir, c);
    const BuiltScenario built = build_scenario(sc);
    const FeedSchedule schedule(sc, *built.model);
    const double period = 60.0 / c.rpm;
    // The slider's lowest position over a revolution, by sampling the formula finely.
    double lowest = 1e9;
    for (int k = 0; k <= 200000; ++k)
      lowest = std::min(lowest, slider(period * k / 200000.0, 0.0875, 0.3, c.rpm, phase));
    for (int n = 0; n < 4; ++n) {
      const double t = schedule.charge_time(n);
      EXPECT_GE(t, 0.0);
      EXPECT_NEAR(slider(t, 0.0875, 0.3, c.rpm, phase), lowest, 1e-9) << "phase " << phase << " charge " << n;
      if (n > 0) {
        EXPECT_NEAR(t - schedule.charge_time(n - 1), period, 1e-12);
      }
      EXPECT_EQ(schedule.charges_due(t, 1e-9), n + 1);
      EXPECT_EQ(schedule.charges_due(t - 1e-6, 0.0), n);
    }
    // Half a revolution after a charge the plunger is furthest in: 2 r above the lowest.
    EXPECT_NEAR(slider(schedule.charge_time(1) + 0.5 * period, 0.0875, 0.3, c.rpm, phase) - lowest,
                2.0 * 0.0875, 1e-9);
  }
}

TEST(FedCharge, ANewChargeOverlapsNoStemAlreadyThereAndKeepsItsStemsWhateverItAvoids) {
  TempDir dir("feed-charge");
  BalerCase c;
  c.count = 25;
  // A fixed step (`auto`; adaptive is the default): one step for the model with every charge.
  const Scenario sc = read_case(dir, c, {"simulation.time_step=auto"});
  ASSERT_FALSE(sc.simulation.adaptive_time_step);
  const BuiltScenario empty = build_scenario(sc);
  const std::vector<FedCharge> first{draw_charge(sc, 0, segment_capsules(*empty.model, empty.state))};
  const BuiltScenario one = build_scenario(sc, first);
  ASSERT_EQ(one.model->stems.size(), 25u);
  std::vector<FedCharge> two = first;
  two.push_back(draw_charge(sc, 1, segment_capsules(*one.model, one.state)));
  const BuiltScenario both = build_scenario(sc, two);
  ASSERT_EQ(both.model->stems.size(), 50u);
  const SegmentParams& seg = both.model->segments;
  // Exact axis-to-axis distances of every new segment to every old one: at least the sum of
  // the radii (the region is only 28 mm high: the charges lie on each other).
  const std::size_t old_segments = one.model->segments.size();
  double closest_gap = 1e9;
  // Vec3 values, not Eigen expressions: an expression would refer to `axis` after the lambda
  // returned (a dangling reference that only a Debug build showed).
  const auto ends = [&](std::size_t i) -> std::pair<Vec3, Vec3> {
    const Vec3 axis = both.state.orientation[i] * Vec3::UnitX();
    return {both.state.position[i] - seg.half_length[i] * axis,
            both.state.position[i] + seg.half_length[i] * axis};
  };
  for (std::size_t i = old_segments; i < seg.size(); ++i) {
    for (std::size_t j = 0; j < old_segments; ++j) {
      const auto [a0, a1] = ends(i);
      const auto [b0, b1] = ends(j);
      const double d = closest_segment_segment(a0, a1, b0, b1).distance;
      closest_gap = std::min(closest_gap, d - seg.radius[i] - seg.radius[j]);
    }
  }
  EXPECT_GE(closest_gap, 0.0);
  // The same charge drawn with nothing to avoid has the same stems (lengths, diameters).
  const FedCharge alone = draw_charge(sc, 1, {});
  ASSERT_EQ(alone.props.size(), two[1].props.size());
  for (std::size_t k = 0; k < alone.props.size(); ++k) {
    EXPECT_EQ(alone.props[k].length, two[1].props[k].length);
    EXPECT_EQ(alone.props[k].outer_diameter, two[1].props[k].outer_diameter);
  }
  // The same seed and index: the same poses.
  const FedCharge again = draw_charge(sc, 1, segment_capsules(*one.model, one.state));
  for (std::size_t k = 0; k < again.poses.size(); ++k)
    EXPECT_EQ(again.poses[k].start, two[1].poses[k].start);
  // One time step whatever has been fed: the model with every charge's stems sets it.
  EXPECT_EQ(one.model->time_step, both.model->time_step);
  EXPECT_EQ(empty.model->time_step, both.model->time_step);
}

TEST(GrowState, KeepsTheOldStemsClocksAndLedgerAndBooksTheArrivingMotion) {
  TempDir dir("feed-grow");
  BalerCase c;
  const Scenario sc = read_case(dir, c);
  const BuiltScenario empty = build_scenario(sc);
  const std::vector<FedCharge> first{draw_charge(sc, 0, {})};
  BuiltScenario one = build_scenario(sc, first);
  State old = one.state;
  old.time = 0.3;
  old.motion_time = 0.3;
  old.step = 1234;
  old.position[0] += Vec3(0.001, 0, 0);
  old.velocity[1] = Vec3(0.2, 0, 0);
  old.d_max[3] = 1e-4;
  old.energy.external_work = 1.5;
  std::vector<FedCharge> two = first;
  two.push_back(draw_charge(sc, 1, segment_capsules(*one.model, old)));
  BuiltScenario both = build_scenario(sc, two);
  // The arriving stems' velocity: 0.3 m/s down, set on the built state here.
  for (std::size_t i = one.model->segments.size(); i < both.state.velocity.size(); ++i)
    both.state.velocity[i] = Vec3(0, 0, -0.3);
  const State grown = grow_state(*one.model, old, *both.model, both.state);
  EXPECT_EQ(grown.position[0], old.position[0]);
  EXPECT_EQ(grown.velocity[1], old.velocity[1]);
  EXPECT_EQ(grown.d_max[3], 1e-4);
  EXPECT_EQ(grown.step, 1234);
  EXPECT_EQ(grown.motion_time, 0.3);
  double mass_new = 0.0;
  for (std::size_t i = one.model->segments.size(); i < both.model->segments.size(); ++i)
    mass_new += both.model->segments.mass[i];
  EXPECT_NEAR(grown.energy.external_work, 1.5 + 0.5 * mass_new * 0.09, 1e-12);
  EXPECT_EQ(grown.d_max.size(), both.state.d_max.size());
  (void)empty;
}

}  // namespace
}  // namespace stemsim::test
