// Prescribed motions: analytic positions, velocities as exact derivatives, spec validation.
#include "machine/motion_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>
#include <algorithm>

#include "core/input_error.hpp"

namespace stemsim {
namespace {

using Type = MotionProfileSpec::Type;

MotionProfileSpec spec_of(Type type) {
  MotionProfileSpec s;
  s.type = type;
  s.source = {"/scenarios/s.yaml", 12, "motion[0].profile"};
  return s;
}

/// Central difference of position, compared with velocity away from kinks.
void expect_velocity_is_derivative(const MotionProfile& p, double t, double tol) {
  const double h = 1e-7;
  const double numeric = (p.position(t + h) - p.position(t - h)) / (2 * h);
  EXPECT_NEAR(p.velocity(t), numeric, tol) << "t = " << t;
}

TEST(MotionProfile, RampIsLinearAfterItsStart) {
  MotionProfileSpec s = spec_of(Type::Ramp);
  s.velocity = -0.005;
  s.start_time = 0.1;
  const MotionProfile p(s);
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.013 * i;
    const double expected = t >= 0.1 ? -0.005 * (t - 0.1) : 0.0;
    EXPECT_NEAR(p.position(t), expected, 1e-15) << t;
    if (std::abs(t - 0.1) > 1e-6) expect_velocity_is_derivative(p, t, 1e-9);
  }
  EXPECT_EQ(p.velocity(0.05), 0.0);
  EXPECT_EQ(p.velocity(0.2), -0.005);
}

TEST(MotionProfile, CrankFollowsSliderCrankFormulaFromZero) {
  MotionProfileSpec s = spec_of(Type::Crank);
  s.radius = 0.35;
  s.rod = 1.2;
  s.rpm = 90;
  s.phase = 0.4;
  const MotionProfile p(s);
  const double omega = 2 * std::numbers::pi * 90 / 60;
  auto x = [&](double theta) {
    return 0.35 * std::cos(theta) + std::sqrt(1.2 * 1.2 - std::pow(0.35 * std::sin(theta), 2));
  };
  EXPECT_EQ(p.position(0.0), 0.0);
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.00731 * i;
    EXPECT_NEAR(p.position(t), x(0.4 + omega * t) - x(0.4), 1e-12) << t;
    expect_velocity_is_derivative(p, t + 1e-3, 1e-6);
  }
  EXPECT_NEAR(p.duration_hint(), 60.0 / 90.0, 1e-15);
  // From top dead centre the stroke is 2 r: the slider reaches -2 r half a turn later.
  s.phase = 0.0;
  const MotionProfile from_top(s);
  EXPECT_NEAR(from_top.position(0.5 * 60.0 / 90.0), -0.7, 1e-12);
  EXPECT_NEAR(from_top.velocity(0.5 * 60.0 / 90.0), 0.0, 1e-12);
}

TEST(MotionProfile, CyclesReachEachAmplitudeInTheVelocitysDirectionAndReturn) {
  MotionProfileSpec s = spec_of(Type::Cycles);
  s.velocity = -0.005;
  s.amplitudes = {0.001, 0.002};
  const MotionProfile p(s);
  // 0 -> -1 mm in 0.2 s, back by 0.4 s, -> -2 mm at 0.8 s, back at 1.2 s.
  EXPECT_NEAR(p.position(0.2), -0.001, 1e-15);
  EXPECT_NEAR(p.position(0.4), 0.0, 1e-15);
  EXPECT_NEAR(p.position(0.8), -0.002, 1e-15);
  EXPECT_NEAR(p.position(1.2), 0.0, 1e-15);
  EXPECT_EQ(p.position(5.0), 0.0);
  EXPECT_NEAR(p.duration_hint(), 1.2, 1e-15);
  EXPECT_EQ(p.velocity(0.1), -0.005);
  EXPECT_EQ(p.velocity(0.3), 0.005);
  EXPECT_EQ(p.velocity(0.6), -0.005);
  EXPECT_EQ(p.velocity(1.0), 0.005);
  EXPECT_EQ(p.velocity(1.5), 0.0);
  double lowest = 0.0, highest = 0.0;
  for (int i = 0; i <= 1500; ++i) {
    const double t = 0.001 * i;
    lowest = std::min(lowest, p.position(t));
    highest = std::max(highest, p.position(t));
    const double to_kink =
        std::min({t, std::abs(t - 0.2), std::abs(t - 0.4), std::abs(t - 0.8), std::abs(t - 1.2)});
    if (to_kink > 1e-6) expect_velocity_is_derivative(p, t, 1e-8);
  }
  EXPECT_NEAR(lowest, -0.002, 1e-12);
  EXPECT_EQ(highest, 0.0);
}

TEST(MotionProfile, TableInterpolatesAndHoldsItsEnds) {
  MotionProfileSpec s = spec_of(Type::Table);
  s.table_time = {0.5, 1.5, 3.5};
  s.table_position = {0.001, 0.011, -0.009};
  s.start_time = 1.0;  // table time 0.5 is reached at t = 1.5
  const MotionProfile p(s);
  EXPECT_EQ(p.position(0.0), 0.001);
  EXPECT_EQ(p.position(1.2), 0.001);
  EXPECT_NEAR(p.position(2.0), 0.006, 1e-15);
  EXPECT_NEAR(p.position(2.5), 0.011, 1e-15);
  EXPECT_NEAR(p.position(3.5), 0.001, 1e-15);
  EXPECT_EQ(p.position(9.0), -0.009);
  EXPECT_NEAR(p.velocity(2.0), 0.01, 1e-15);
  EXPECT_NEAR(p.velocity(3.5), -0.01, 1e-15);
  EXPECT_EQ(p.velocity(1.2), 0.0);
  EXPECT_EQ(p.velocity(9.0), 0.0);
  EXPECT_NEAR(p.duration_hint(), 4.5, 1e-15);
}

TEST(MotionProfile, HoldStaysAtZero) {
  const MotionProfile p(spec_of(Type::Hold));
  EXPECT_EQ(p.position(3.0), 0.0);
  EXPECT_EQ(p.velocity(3.0), 0.0);
}

TEST(MotionProfile, ImpossibleSpecsAreInputErrorsAtTheSource) {
  MotionProfileSpec cycles = spec_of(Type::Cycles);
  cycles.amplitudes = {0.001};
  try {
    MotionProfile p(cycles);
    FAIL() << "zero cycle speed accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/scenarios/s.yaml");
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.key(), "motion[0].profile.velocity");
  }
  MotionProfileSpec crank = spec_of(Type::Crank);
  crank.radius = 0.5;
  crank.rod = 0.4;
  crank.rpm = 10;
  try {
    MotionProfile p(crank);
    FAIL() << "rod shorter than crank accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "motion[0].profile.rod");
    EXPECT_NE(std::string(e.what()).find("expected a rod longer than the crank radius"),
              std::string::npos);
  }
  MotionProfileSpec table = spec_of(Type::Table);
  table.table_time = {0.0, 0.0};
  table.table_position = {0.0, 1.0};
  EXPECT_THROW(MotionProfile{table}, InputError);
}

/// The extremes of the position over [0, t_end] by dense sampling (a lower bound on the range).
MotionProfile::Range sampled_range(const MotionProfile& p, double t_end) {
  MotionProfile::Range r;
  r.lowest = r.highest = p.position(0.0);
  for (int i = 0; i <= 200000; ++i) {
    const double t = t_end * i / 200000.0;
    r.lowest = std::min(r.lowest, p.position(t));
    r.highest = std::max(r.highest, p.position(t));
  }
  return r;
}

TEST(MotionProfile, PositionRangeIsTheExactExtremeOfEveryProfile) {
  std::vector<std::pair<const char*, MotionProfileSpec>> cases;
  MotionProfileSpec ramp = spec_of(Type::Ramp);
  ramp.velocity = -0.005;
  ramp.start_time = 0.1;
  cases.emplace_back("ramp", ramp);
  MotionProfileSpec cycles = spec_of(Type::Cycles);
  cycles.velocity = -0.005;
  cycles.amplitudes = {0.0004, 0.0012, 0.0008};
  cases.emplace_back("cycles", cycles);
  MotionProfileSpec table = spec_of(Type::Table);
  table.table_time = {0.0, 0.1, 0.25, 0.3};
  table.table_position = {0.0, 0.004, -0.002, 0.001};
  table.start_time = 0.05;
  cases.emplace_back("table", table);
  MotionProfileSpec crank = spec_of(Type::Crank);
  crank.radius = 0.35;
  crank.rod = 1.2;
  crank.rpm = 90;
  crank.phase = 0.4;
  cases.emplace_back("crank", crank);
  for (const auto& [name, spec] : cases) {
    SCOPED_TRACE(name);
    const MotionProfile p(spec);
    for (const double t_end : {0.07, 0.33, 0.5, 1.3}) {
      const MotionProfile::Range exact = p.position_range(t_end);
      const MotionProfile::Range sampled = sampled_range(p, t_end);
      // Never narrower than any sample, and reached where it says (so not wider either).
      EXPECT_LE(exact.lowest, sampled.lowest + 1e-15) << t_end;
      EXPECT_GE(exact.highest, sampled.highest - 1e-15) << t_end;
      EXPECT_NEAR(sampled.lowest, exact.lowest, 1e-7) << t_end;
      EXPECT_NEAR(sampled.highest, exact.highest, 1e-7) << t_end;
      EXPECT_EQ(p.position(exact.t_lowest), exact.lowest);
      EXPECT_EQ(p.position(exact.t_highest), exact.highest);
    }
  }
  // A crank from top dead centre over a whole turn: the stroke is exactly [-2 r, 0].
  crank.phase = 0.0;
  const MotionProfile::Range turn = MotionProfile(crank).position_range(60.0 / 90.0);
  EXPECT_NEAR(turn.lowest, -0.7, 1e-12);
  EXPECT_NEAR(turn.t_lowest, 0.5 * 60.0 / 90.0, 1e-12);
  EXPECT_EQ(turn.highest, 0.0);
}

}  // namespace
}  // namespace stemsim
