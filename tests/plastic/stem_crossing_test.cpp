// Two identical straws pressed together at an angle phi (issue 4; physics.md §2 "Contact
// geometry"): the force per length f is integrated along the axis, so parallel stems make a
// line contact and crossed stems a short chord, continuously in between; the overlap is shared
// in series, each stem taking delta / 2.
//
// Geometry: stem 0 along x centred at the origin, stem 1 turned by phi about z, its axis at
// height h = 2R - delta. A point at s on stem 0 is sqrt(h^2 + s^2 sin^2 phi) from stem 1's
// axis, so the overlap there is delta(s) = 2R - sqrt(h^2 + s^2 sin^2 phi), each stem deforms
// delta(s) / 2, and the point force acts along the line between the axes, whose z share is
// h / sqrt(h^2 + s^2 sin^2 phi). Expected z force on stem 1:
//   F(phi) = integral over |s| <= L/2 of f_v(delta(s) / 2) h / sqrt(h^2 + s^2 sin^2 phi) ds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "plastic_fixture.hpp"

namespace stemsim {
namespace {

constexpr double kPi = std::numbers::pi;

struct Crossing {
  double force = 0.0;        // N, z force on stem 1 at t = 0
  double reaction = 0.0;     // N, z force on stem 0
  double d_max_0 = 0.0;      // m, largest d_max over stem 0's stations after one step
  double d_max_1 = 0.0;      // m, same for stem 1
  double d_max_0_min = 0.0;  // m, smallest d_max over stem 0's stations after one step
};

class StemCrossing : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = test::load_scenario("tests/plastic/data/two-stems.yaml");
    built_ = build_scenario(scenario_);
    law_ = std::make_unique<PlasticLaw>(test::scenario_law(scenario_, "wheat", "wheat"));
    R_ = 0.5 * scenario_.stems[0].outer_diameter.nominal();
    L_ = scenario_.stems[0].length.nominal();
  }

  /// Stem 1 placed at angle phi (rad) with overlap delta (m) on stem 0.
  Crossing press(double phi, double delta, bool step = false) const {
    State state = built_.state;
    // Stem 1 starts along x at z = 0.02 m, centred at x = 0.
    test::place_stem_rigidly(*built_.model, state, 1, Quat(Eigen::AngleAxisd(phi, Vec3::UnitZ())),
                             Vec3(0, 0, 2.0 * R_ - delta - 0.02));
    Simulation sim(built_.model, std::move(state));
    Crossing c;
    c.force = test::stem_force(sim, 1).z();
    c.reaction = test::stem_force(sim, 0).z();
    if (step) {
      sim.step();
      const auto [a0, a1] = test::stem_stations(sim.model(), 0);
      const auto [b0, b1] = test::stem_stations(sim.model(), 1);
      const auto& d = sim.state().d_max;
      c.d_max_0 = *std::max_element(d.begin() + a0, d.begin() + a1);
      c.d_max_0_min = *std::min_element(d.begin() + a0, d.begin() + a1);
      c.d_max_1 = *std::max_element(d.begin() + b0, d.begin() + b1);
    }
    return c;
  }

  /// The integral of the header comment (composite Simpson on the contact chord).
  double expected_force(double phi, double delta) const {
    const PlasticCurveSet& curves = law_->curves(false);
    const double h = 2.0 * R_ - delta, sn = std::sin(phi);
    double half = 0.5 * L_;
    if (sn > 0.0) half = std::min(half, std::sqrt(4.0 * R_ * R_ - h * h) / sn);
    const int n = 20000;  // even
    const double ds = 2.0 * half / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double s = -half + i * ds;
      const double dist = std::sqrt(h * h + s * s * sn * sn);
      const double f = curves.force(std::max(0.0, 2.0 * R_ - dist) / 2.0, 0.0) * h / dist;
      sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    return sum * ds / 3.0;
  }

  Scenario scenario_;
  BuiltScenario built_;
  std::unique_ptr<PlasticLaw> law_;
  double R_ = 0.0, L_ = 0.0;  // m
};

std::vector<double> sweep_angles() {
  std::vector<double> deg;
  for (int i = 0; i < 50; ++i) deg.push_back(0.1 * i);  // fine where the chord leaves the stem
  for (int i = 5; i <= 90; ++i) deg.push_back(i);
  return deg;
}

TEST_F(StemCrossing, ForceIsContinuousFromParallelToCrossedAndMatchesTheLineIntegral) {
  for (const double delta : {0.1e-3, 0.4e-3}) {  // m: elastic (d = 50 um) and plateau (0.2 mm)
    const std::vector<double> deg = sweep_angles();
    std::vector<double> sim, expected;
    double worst = 0.0;
    for (double a : deg) {
      const Crossing c = press(a * kPi / 180.0, delta);
      sim.push_back(c.force);
      expected.push_back(expected_force(a * kPi / 180.0, delta));
      EXPECT_NEAR(c.reaction, -c.force, 1e-9 * std::abs(c.force)) << a << " deg";
      const double rel = c.force / expected.back() - 1.0;
      worst = std::max(worst, std::abs(rel));
      EXPECT_NEAR(rel, 0.0, 0.02) << "delta " << delta << ", phi " << a << " deg: " << c.force
                                  << " N vs " << expected.back() << " N";
    }
    // Continuity: no step between neighbouring angles beyond the smooth trend's own change.
    double worst_jump = 0.0;
    for (std::size_t i = 1; i < deg.size(); ++i) {
      const double jump = (sim[i] - sim[i - 1]) - (expected[i] - expected[i - 1]);
      worst_jump = std::max(worst_jump, std::abs(jump) / expected[i]);
    }
    std::printf("[measured] delta %.2g mm: F(0) %.4g N, F(90) %.4g N; worst deviation from the "
                "integral %.3f%%, worst jump beyond the trend %.3f%% of F\n",
                1e3 * delta, sim.front(), sim.back(), 100.0 * worst, 100.0 * worst_jump);
    EXPECT_LT(worst_jump, 0.01) << "delta " << delta;
    EXPECT_GT(sim.front(), 10.0 * sim.back());  // line contact >> point-like chord
  }
}

TEST_F(StemCrossing, EachStemTakesHalfTheOverlapInSeries) {
  const double delta = 0.4e-3;  // m
  // Parallel: every station of both stems is in contact with the same overlap.
  const Crossing parallel = press(0.0, delta, true);
  EXPECT_NEAR(parallel.d_max_0 / (0.5 * delta), 1.0, 1e-3);
  EXPECT_NEAR(parallel.d_max_0_min / (0.5 * delta), 1.0, 1e-3);
  EXPECT_NEAR(parallel.d_max_1 / (0.5 * delta), 1.0, 1e-3);
  for (const double a : {5.0, 30.0, 90.0}) {
    const Crossing crossed = press(a * kPi / 180.0, delta, true);
    // The deepest quadrature point lies within 0.15 of a station's chord of the crossing.
    EXPECT_NEAR(crossed.d_max_0 / (0.5 * delta), 1.0, 0.02) << a << " deg";
    EXPECT_LE(crossed.d_max_0, 0.5 * delta * (1.0 + 1e-3));
    EXPECT_NEAR(crossed.d_max_1 / crossed.d_max_0, 1.0, 1e-6) << a << " deg";
    EXPECT_LE(crossed.d_max_0_min, 0.0) << "stations far from the crossing stay virgin";
  }
}

}  // namespace
}  // namespace stemsim
