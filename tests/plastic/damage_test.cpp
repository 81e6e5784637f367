// Damage (issue 4; physics.md §2 "Damage"): once d_max passes crack_deformation the location
// is damaged, later contacts there use the damaged curve set (its own loading and
// plasticity), and the joints next to it bend with k_b * bending_factor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <numbers>

#include "plastic_fixture.hpp"
#include "stems/stem_builder.hpp"
#include "stems/tube_section.hpp"

namespace stemsim {
namespace {

constexpr int kCantilever = 0, kCrusher = 1;

class Damage : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = test::load_scenario("tests/plastic/data/cantilever-damage.yaml");
    built_ = build_scenario(scenario_);
    law_ = std::make_unique<PlasticLaw>(test::scenario_law(scenario_, "wheat", "wheat"));
    R_ = 0.5 * scenario_.stems[0].outer_diameter.nominal();
  }

  /// The build state with the crusher moved: turned by `turn` about z, its start put at
  /// `start` (built along y from (0.01, 0.5, 0)).
  State crusher_at(const State& history, const Quat& turn, const Vec3& start) const {
    State s = built_.state;
    s.d_max = history.d_max;
    s.damaged = history.damaged;
    s.d_max_partner = history.d_max_partner;
    test::place_stem_rigidly(*built_.model, s, kCrusher, Quat::Identity(), Vec3(-0.01, -0.5, 0));
    test::place_stem_rigidly(*built_.model, s, kCrusher, turn, start);
    return s;
  }

  /// Crusher across the cantilever at x (centred on it) with overlap delta; one step.
  State crushed_across(double x, double delta) const {
    const Quat across = Quat::Identity();  // built along y
    Simulation sim(built_.model, crusher_at(built_.state, across, Vec3(x, -0.01, 2 * R_ - delta)));
    sim.step();
    return sim.state();
  }

  /// Tip deflection (m, downwards) of the cantilever at rest with this plastic history; the
  /// crusher parked far away.
  double tip_deflection(const State& history) const {
    Simulation sim(built_.model, crusher_at(history, Quat::Identity(), Vec3(0.01, 0.5, 0)));
    while (sim.state().time < scenario_.simulation.duration) sim.step();
    const auto [segment, local] = stem_point_at(sim.model(), kCantilever, 1.0);
    return -(sim.state().position[segment] + sim.state().orientation[segment] * local).z();
  }

  Scenario scenario_;
  BuiltScenario built_;
  std::unique_ptr<PlasticLaw> law_;
  double R_ = 0.0;  // m
};

TEST_F(Damage, CrossingTheCrackDeformationSwitchesToTheDamagedCurveSet) {
  // A parallel line contact: the crusher lies on the cantilever over x in [0.02, 0.04], its
  // 4 segments above cantilever segments 4..7, overlap delta everywhere, d = delta / 2 each.
  const Quat along_x(Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitZ()));
  const double contact_length = scenario_.stems[kCrusher].length.nominal();  // m
  // z force on the crusher at t = 0; with `after`, also the state after one step.
  auto press = [&](const State& history, double delta, State* after = nullptr) {
    Simulation sim(built_.model, crusher_at(history, along_x, Vec3(0.02, 0, 2 * R_ - delta)));
    const double force = test::stem_force(sim, kCrusher).z();
    if (after != nullptr) {
      sim.step();
      *after = sim.state();
    }
    return force;
  };
  const PlasticCurveSet& intact = law_->curves(false);
  const PlasticCurveSet& damaged = law_->curves(true);
  ASSERT_TRUE(law_->has_own_damaged_set());
  const double crack = law_->crack_deformation();

  // 1. Virgin, d = 0.9 mm > crack: the intact curve, then the stations become damaged.
  const double delta1 = 1.8e-3;
  State after;
  const double f1 = press(built_.state, delta1, &after);
  EXPECT_NEAR(f1 / (intact.force(0.5 * delta1, 0.0) * contact_length), 1.0, 1e-6);
  const auto [c0, c1] = test::stem_stations(*built_.model, kCrusher);
  const int k = built_.model->stations_per_segment;
  for (int st = 4 * k; st < 8 * k; ++st) {
    EXPECT_GT(after.d_max[st], crack);
    EXPECT_EQ(after.damaged[st], 1) << "cantilever station " << st;
    // Residual deformation from the damaged set's own plasticity (lambda_p 0.8, not 0.6).
    Simulation probe(built_.model, after);
    EXPECT_NEAR(probe.residual_deformation(st), damaged.residual(after.d_max[st]), 1e-12);
    EXPECT_GT(probe.residual_deformation(st), 1.1 * intact.residual(after.d_max[st]));
  }
  for (int st = c0; st < c1; ++st) EXPECT_EQ(after.damaged[st], 1) << "crusher station " << st;
  for (int st = 0; st < 4 * k; ++st) EXPECT_EQ(after.damaged[st], 0) << "station " << st;

  // 2. Deeper than d_max: the damaged virgin curve (its own loading), much weaker.
  const double delta2 = 2.0e-3;
  const double f2 = press(after, delta2);
  const double expected2 = damaged.force(0.5 * delta2, 0.0) * contact_length;
  EXPECT_NEAR(f2 / expected2, 1.0, 1e-6);
  EXPECT_LT(f2, 0.5 * intact.force(0.5 * delta2, 0.0) * contact_length);

  // 3. Below d_max: the damaged set's unloading branch (n_u = 3).
  const double delta3 = 1.7e-3;
  const double f3 = press(after, delta3);
  // (d_max differs between stations by the little the stems moved in that one step: the mean
  // of the branch force over the history nodes under the contact, cantilever segments 4..7.
  // The solver integrates d_max interpolated between the nodes of both stems, so the node mean
  // is that integral only to 3.2e-4 here: hence 1e-3, where one station's d_max was compared
  // to 1e-4 when every point read its station's value.)
  double mean_f3 = 0.0;
  for (int st = 4 * k; st < 8 * k; ++st) mean_f3 += damaged.force(0.5 * delta3, after.d_max[st]);
  mean_f3 /= 4 * k;
  EXPECT_NEAR(f3 / (mean_f3 * contact_length), 1.0, 1e-3) << f3 / (mean_f3 * contact_length) - 1.0;
  std::printf("[measured] damage switch: intact %.4g N at d = 0.9 mm; damaged %.4g N at 1.0 mm "
              "(intact curve would give %.4g N); damaged unloading %.4g N at 0.85 mm\n",
              f1, f2, intact.force(0.5 * delta2, 0.0) * contact_length, f3);
}

TEST_F(Damage, CantileverThroughTheCrushedJointBendsByTheBendingFactor) {
  const Model& model = *built_.model;
  // Crush at x = 0.01 m, the joint between segments 1 and 2 (internal joint index 1), with
  // d = 0.9 mm at the crossing. Crossed at 90 degrees, a point at s from the crossing deforms
  // d(s) = (2R - sqrt(h^2 + s^2)) / 2, h = 2R - delta: it passes the crack for
  // |s| < s_crack = sqrt((2R - 2 d_crack)^2 - h^2). History nodes (at (j + 1/2) l / k from the
  // segment starts) well inside that get damaged, those well outside not; the stations next to
  // the joint are inside, so only that joint is crushed.
  const double delta = 1.8e-3, h = 2.0 * R_ - delta, crack = law_->crack_deformation();
  const double s_crack = std::sqrt(std::pow(2.0 * R_ - 2.0 * crack, 2) - h * h);
  const State crushed = crushed_across(0.01, delta);
  const int k = model.stations_per_segment;
  const double spacing = 0.005 / k;  // m, segment length / k
  for (int st = 0; st < 10 * k; ++st) {
    const double s = std::abs((st + 0.5) * spacing - 0.01);  // m from the crossing
    if (s < 0.9 * s_crack) {
      EXPECT_EQ(crushed.damaged[st], 1) << "station " << st;
    }
    if (s > 1.1 * s_crack) {
      EXPECT_EQ(crushed.damaged[st], 0) << "station " << st;
    }
  }
  ASSERT_LT(0.5 * spacing, 0.9 * s_crack) << "the stations next to the joint must pass the crack";
  int damaged_joints = 0;
  const int cantilever_segments = model.stems[kCantilever].segment_count;
  for (const JointParams& j : model.joints) {
    if (j.a >= cantilever_segments || j.b >= cantilever_segments) continue;  // the crusher's
    const bool damaged = (j.station_a >= 0 && crushed.damaged[j.station_a]) ||
                         (j.station_b >= 0 && crushed.damaged[j.station_b]);
    damaged_joints += damaged;
    if (damaged) {
      EXPECT_DOUBLE_EQ(j.damaged_factor, law_->bending_factor());
    }
  }
  EXPECT_EQ(damaged_joints, 1);

  // The discrete chain (physics.md §1): rigid segments of length l, the clamp spring at x = 0
  // over half a segment (k = 2 EI / l), joints at x_i = i l with k_b = E I / l, point springs
  // k_t = E A / l (2 E A / l at the clamp). Tip load F at x = L, small rotations:
  //   w = F sum_i (L - x_i)^2 / k_i + F sum_i 1 / k_t,i,
  // and the crushed joint at x = 2 l adds F (L - 2 l)^2 (1 / (beta k_b) - 1 / k_b).
  const double F = 0.01, L = 0.05, n = 10, l = L / n;
  const TubeSection sec{R_, scenario_.stems[0].wall_thickness.nominal()};
  const double EI = 5.0e9 * sec.second_moment(), EA = 5.0e9 * sec.area();
  double intact = F * L * L / (2.0 * EI / l) + F / (2.0 * EA / l);
  for (int i = 1; i < n; ++i) intact += F * (L - i * l) * (L - i * l) / (EI / l) + F / (EA / l);
  const double beta = law_->bending_factor();
  const double extra = F * (L - 2 * l) * (L - 2 * l) * (1.0 / beta - 1.0) / (EI / l);

  const double w0 = tip_deflection(built_.state);
  const double w1 = tip_deflection(crushed);
  std::printf("[measured] cantilever tip: intact %.5g mm (chain %.5g mm), crushed joint %.5g mm "
              "(chain %.5g mm), increase %.5g mm vs %.5g mm\n",
              1e3 * w0, 1e3 * intact, 1e3 * w1, 1e3 * (intact + extra), 1e3 * (w1 - w0),
              1e3 * extra);
  EXPECT_NEAR(w0 / intact, 1.0, 0.01);
  EXPECT_NEAR(w1 / (intact + extra), 1.0, 0.02);
  EXPECT_NEAR((w1 - w0) / extra, 1.0, 0.02);
}

}  // namespace
}  // namespace stemsim
