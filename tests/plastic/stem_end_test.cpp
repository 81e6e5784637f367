// Stem ends (issue 10 item 3; physics.md §2 "Stem ends"; README "Contact laws"): a stem end
// pushed into another stem's side is carried by the side stem's transverse law over its chord
// (the end, axially far stiffer, as good as rigid), whichever stem has the lower id, and never
// passes through (the end on a plate: tests/contacts/stem_end_on_plate_test.cpp).
//
// References computed here: the side's chord integral of the virgin curve, F(h) = integral of
// f_v(2R - sqrt(h^2 + t^2)) h / sqrt(h^2 + t^2) dt over the chord (composite Simpson), for an
// end at height h over the side's axis; k_end from the tube's section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "plastic_fixture.hpp"
#include "temp_dir.hpp"

namespace stemsim {
namespace {

constexpr double kPi = std::numbers::pi;

/// The z force the side stem's virgin curve gives an end (rigid sphere of the end's cap) at
/// height h over its axis: the chord integral of the header.
double chord_force(const PlasticCurveSet& curves, double reach, double h) {
  const double half = std::sqrt(std::max(0.0, reach * reach - h * h));
  const int n = 20000;  // even
  const double dt = 2.0 * half / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = -half + i * dt;
    const double dist = std::sqrt(h * h + t * t);
    const double f = curves.force(std::max(0.0, reach - dist), 0.0) * h / dist;
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return sum * dt / 3.0;
}

/// The overlap at which chord_force equals F (bisection on the monotone virgin integral).
double chord_depth(const PlasticCurveSet& curves, double reach, double force) {
  double lo = 0.0, hi = 0.95 * reach;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (chord_force(curves, reach, reach - mid) < force ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// --- Static: forces at t = 0 for a chosen pose -------------------------------------------

struct EndOnSide {
  Vec3 on_end = Vec3::Zero();   // N, on the end stem
  Vec3 on_side = Vec3::Zero();  // N, on the side stem
};

class StemEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = test::load_scenario("tests/plastic/data/two-stems.yaml");
    built_ = build_scenario(scenario_);
    law_ = std::make_unique<PlasticLaw>(test::scenario_law(scenario_, "wheat", "wheat"));
    R_ = 0.5 * scenario_.stems[0].outer_diameter.nominal();
    L_ = scenario_.stems[0].length.nominal();
  }

  /// The side stem lies along x through the origin; the end stem's last end (its free end at
  /// +x in the file's placement) sits at (x_c, 0, h), the stem tilted by `tilt` (rad) from the
  /// vertical in the x-z plane (towards lying along the side) or, `across`, in the y-z plane
  /// (towards lying across it). `end_stem` 1: the end stem has the higher id; 0: the lower.
  EndOnSide press(int end_stem, double x_c, double h, double tilt, bool across = false) const {
    State state = built_.state;
    const int side_stem = 1 - end_stem;
    const double z_end = end_stem == 1 ? 0.02 : 0.0, z_side = side_stem == 1 ? 0.02 : 0.0;
    test::place_stem_rigidly(*built_.model, state, side_stem, Quat::Identity(), Vec3(0, 0, -z_side));
    // R_y(90 deg - tilt) turns +x into (sin tilt, 0, -cos tilt), R_x(tilt) R_y(90 deg) into
    // (0, sin tilt, -cos tilt): the +x end comes lowest.
    const Quat turn =
        across ? Quat(Eigen::AngleAxisd(tilt, Vec3::UnitX()) * Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitY()))
               : Quat(Eigen::AngleAxisd(0.5 * kPi - tilt, Vec3::UnitY()));
    const Vec3 end_point = turn * Vec3(0.5 * L_, 0, z_end);
    test::place_stem_rigidly(*built_.model, state, end_stem, turn, Vec3(x_c, 0, h) - end_point);
    Simulation sim(built_.model, std::move(state));
    return {test::stem_force(sim, end_stem), test::stem_force(sim, side_stem)};
  }

  Scenario scenario_;
  BuiltScenario built_;
  std::unique_ptr<PlasticLaw> law_;
  double R_ = 0.0, L_ = 0.0;  // m
};

TEST_F(StemEnd, EndIntoSideIsTheSideStemsChordLawInBothNumberingOrders) {
  const double reach = 2.0 * R_;
  for (const double x_c : {0.0025, 0.0}) {      // m: over a segment centre, over a joint
    for (const double delta : {0.05e-3, 0.2e-3, 0.6e-3}) {  // m: elastic, plateau, crushed
      const double h = reach - delta;
      const double expected = chord_force(law_->curves(false), reach, h);
      const EndOnSide hi = press(1, x_c, h, 0.0), lo = press(0, x_c, h, 0.0);
      std::printf("[measured] end into side at x %.4g mm, delta %.3g mm: %.5g N (end id high), "
                  "%.5g N (end id low), chord integral %.5g N\n",
                  1e3 * x_c, 1e3 * delta, hi.on_end.z(), lo.on_end.z(), expected);
      EXPECT_NEAR(hi.on_end.z() / expected, 1.0, 0.01) << x_c << " " << delta;
      EXPECT_NEAR(lo.on_end.z(), hi.on_end.z(), 1e-9 * expected) << x_c << " " << delta;
      EXPECT_NEAR(hi.on_side.z(), -hi.on_end.z(), 1e-9 * expected);  // Newton's third law
      EXPECT_LT(std::abs(hi.on_end.x()), 1e-6 * expected);           // no side push end-on
    }
  }
}

TEST_F(StemEnd, TiltedEndIntoSideGivesTheSameForcesWhicheverStemHasTheLowerId) {
  const double reach = 2.0 * R_;
  for (const double deg : {10.0, 30.0, 45.0, 60.0, 80.0}) {
    const double tilt = deg * kPi / 180.0;
    const double h = reach - 0.3e-3;
    const EndOnSide hi = press(1, 0.0025, h, tilt), lo = press(0, 0.0025, h, tilt);
    ASSERT_GT(hi.on_end.z(), 0.0) << deg;
    EXPECT_LT((lo.on_end - hi.on_end).norm(), 1e-9 * hi.on_end.norm()) << deg << " deg";
    EXPECT_LT((lo.on_side - hi.on_side).norm(), 1e-9 * hi.on_end.norm()) << deg << " deg";
    EXPECT_LT((hi.on_end + hi.on_side).norm(), 1e-9 * hi.on_end.norm()) << deg << " deg";
  }
}

TEST_F(StemEnd, ForceIsContinuousAsTheEndTiltsFromEndOnToLyingAcross) {
  // The end at a fixed point over the side, the stem turned from end-on (0) towards lying
  // across the side (its cap over the axis like a crossing at its end) and, in the other plane,
  // towards lying along it: no jump beyond the smooth trend on the way (0.25 deg steps; the
  // trend is taken from the neighbouring steps, a jump shows as a second difference).
  const double reach = 2.0 * R_, h = reach - 0.2e-3;
  for (const bool across : {true, false}) {
    const double last_deg = across ? 90.0 : 80.0;
    std::vector<double> f;
    for (double deg = 0.0; deg <= last_deg + 1e-9; deg += 0.25)
      f.push_back(press(1, 0.0025, h, deg * kPi / 180.0, across).on_end.z());
    double worst = 0.0;
    for (std::size_t i = 1; i + 1 < f.size(); ++i)
      worst = std::max(worst, std::abs(f[i + 1] - 2.0 * f[i] + f[i - 1]) / f[i]);
    std::printf("[measured] end tilted %s, 0 -> %g deg: F %.4g -> %.4g N, largest second "
                "difference %.3f %% of F\n", across ? "across" : "along", last_deg, f.front(),
                f.back(), 100.0 * worst);
    EXPECT_LT(worst, 0.01) << (across ? "across" : "along");
  }
}

TEST_F(StemEnd, EndToEndIsTheTwoEndLawsInSeries) {
  // Stem 1 on the line of stem 0, its start (-x end) reach - delta from stem 0's +x end: the
  // two caps overlap by delta, end-on both (c = 1): F = k_end k_end / (2 k_end) delta.
  const double reach = 2.0 * R_, Ri = R_ - scenario_.stems[0].wall_thickness.nominal();
  const double k_end = 5.0e9 * kPi * (R_ * R_ - Ri * Ri) / (2.0 * R_);  // N/m, E A_wall / D
  for (const double delta : {1e-6, 20e-6}) {
    for (const int moved : {1, 0}) {  // the stem on the +x side has the higher id, or the lower
      State state = built_.state;
      const int fixed = 1 - moved;
      const double z_moved = moved == 1 ? 0.02 : 0.0, z_fixed = fixed == 1 ? 0.02 : 0.0;
      test::place_stem_rigidly(*built_.model, state, fixed, Quat::Identity(), Vec3(0, 0, -z_fixed));
      test::place_stem_rigidly(*built_.model, state, moved, Quat::Identity(),
                               Vec3(L_ + reach - delta, 0, -z_moved));
      Simulation sim(built_.model, std::move(state));
      const Vec3 f = test::stem_force(sim, moved);
      EXPECT_NEAR(f.x() / (0.5 * k_end * delta), 1.0, 1e-9) << delta << " " << moved;
      EXPECT_LT(std::abs(f.z()) + std::abs(f.y()), 1e-9 * f.x());
      EXPECT_NEAR(test::stem_force(sim, fixed).x(), -f.x(), 1e-9 * f.x());
    }
  }
}

/// The end driven at 0.05 m/s straight into the side over the joint between its segments 4
/// and 5 (the side held in place, both kinematic), to 0.3 mm, with `nodes` history nodes per
/// segment: the plastic work booked from the law's curves and the integral of
/// W(d) = virgin work - stored energy over the final chord (J).
struct DrivenEnd {
  double booked = 0.0, from_forces = 0.0, integral = 0.0;
};
DrivenEnd drive_end_into_side(int nodes) {
  const Scenario scenario = test::load_scenario(
      "tests/plastic/data/two-stems.yaml", {"simulation.history_stations=" + std::to_string(nodes)});
  const BuiltScenario built = build_scenario(scenario);
  const PlasticLaw law = test::scenario_law(scenario, "wheat", "wheat");
  const double R = 0.5 * scenario.stems[0].outer_diameter.nominal();
  const double L = scenario.stems[0].length.nominal();
  const double reach = 2.0 * R, target = 0.3e-3, speed = 0.05;  // m, m, m/s
  State state = built.state;
  const Quat turn(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitY()));
  const Vec3 end_point = turn * Vec3(0.5 * L, 0, 0.02);
  test::place_stem_rigidly(*built.model, state, 1, turn, Vec3(0.0, 0, reach + 1e-6) - end_point);
  {
    const StemInfo& moving = built.model->stems[1];  // moving from the start (its energy is supplied)
    for (int i = moving.first_segment; i < moving.first_segment + moving.segment_count; ++i)
      state.velocity[i] = Vec3(0, 0, -speed);
  }
  Simulation sim(built.model, std::move(state));
  const StemInfo& side = sim.model().stems[0];
  const StemInfo& end = sim.model().stems[1];
  const int last = end.first_segment + end.segment_count - 1;
  double depth = 0.0;
  while (depth < target) {
    State& st = const_cast<State&>(sim.state());  // kinematic: velocities imposed every step
    for (const StemInfo* info : {&side, &end}) {
      for (int i = info->first_segment; i < info->first_segment + info->segment_count; ++i) {
        st.velocity[i] = info == &end ? Vec3(0, 0, -speed) : Vec3::Zero();
        st.angular_momentum[i].setZero();
        st.angular_velocity[i].setZero();
        if (info == &side) {
          st.position[i] = built.state.position[i];
          st.orientation[i] = built.state.orientation[i];
        }
      }
    }
    sim.step();
    const Vec3 e = sim.state().position[last] +
                   sim.state().orientation[last] * Vec3(sim.model().segments.half_length[last], 0, 0);
    depth = reach - e.z();
  }
  DrivenEnd out;
  const double h = reach - depth, half = std::sqrt(reach * reach - h * h);
  const int n = 20000;  // midpoint rule
  for (int i = 0; i < n; ++i) {
    const double t = -half + (i + 0.5) * 2.0 * half / n;
    out.integral += law.curves(false).plastic_work(reach - std::sqrt(h * h + t * t)) * 2.0 * half / n;
  }
  out.booked = sim.plastic_work();
  out.from_forces = sim.plastic_work_from_forces();
  std::printf("[measured] end driven 0.3 mm into a side over a joint, %d nodes per segment: plastic "
              "work %.5g J from the curves, %.5g J from the forces, chord integral %.5g J\n",
              nodes, out.booked, out.from_forces, out.integral);
  return out;
}

TEST(StemEndWork, PlasticWorkOfAnEndDrivenIntoASideOverAJointConvergesToTheChordIntegral) {
  // The ledger books the work at the quadrature points under the history they read, which
  // the nodes interpolate (below the concave chord profile between them): it converges to
  // the chord integral as the nodes are refined (measured 3.0 % short at 12 nodes per 5 mm
  // segment, 0.7 % at 24, 0.24 % at 48). (A run cut at a joint continues into the neighbour's
  // first node; that continuation must not raise the node above what the neighbour's own run
  // gives, or the work there goes unbooked: 53 % of the integral was booked before.)
  const DrivenEnd coarse = drive_end_into_side(12), fine = drive_end_into_side(48);
  const double coarse_error = std::abs(coarse.booked / coarse.integral - 1.0);
  const double fine_error = std::abs(fine.booked / fine.integral - 1.0);
  EXPECT_LT(fine_error, 0.005);
  EXPECT_LT(fine_error, 0.25 * coarse_error);  // second order in the node spacing
}

// --- Run: an end pushed into a held side by a load -----------------------------------------

/// The side stem (0.05 m, 10 segments, clamped at 0.3 and 0.7 of its length) along x and a
/// pusher (0.02 m, 4 segments) standing on it at x = 0, its top end loaded with `load` N down;
/// `pusher_first`: the pusher is the first stem of the file (lower ids).
std::string push_scenario(double load, bool pusher_first) {
  const std::string law = test::source_path("machines/plate-press/wheat-wheat.yaml").string();
  const std::string side = R"(  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0], direction: [1, 0, 0]}
    supports:
      - {at: 0.3, type: clamped}
      - {at: 0.7, type: clamped}
)";
  const std::string pusher = fmt::format(R"(  - material: wheat
    count: 1
    length: 0.02
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement: {{type: line, start: [0, 0, 0.02351], direction: [0, 0, -1]}}
    loads:
      - {{at: start, force: [0, 0, {}]}}
)", -load);
  return fmt::format(R"(name: end-into-side
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    contact:
      wheat: {{params: {}}}
    friction: {{wheat: 0.23}}
stems:
{}{}simulation:
  duration: 0.012
  time_step: auto
  gravity: [0, 0, 0]
  global_damping: 20000
output:
  vtk: false
)",
                     law, pusher_first ? pusher : side, pusher_first ? side : pusher);
}

struct PushResult {
  double depth = 0.0;  // m, reach - distance from the pusher's end to the side's axis
  double end_height = 0.0;  // m, the pusher's end over the side's axis (z)
};

PushResult push(double load, bool pusher_first) {
  test::TempDir dir("end-into-side");
  const auto file = dir.write("push.yaml", push_scenario(load, pusher_first));
  const Scenario sc = read_scenario(file, {});
  const BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, built.state);
  while (sim.state().time < sc.simulation.duration) sim.step();
  const Model& m = sim.model();
  const State& s = sim.state();
  const int pusher = pusher_first ? 0 : 1, side = 1 - pusher;
  const StemInfo& p = m.stems[pusher];
  const int last = p.first_segment + p.segment_count - 1;
  const Vec3 end = s.position[last] + s.orientation[last] * Vec3(m.segments.half_length[last], 0, 0);
  double dist = 1e300, axis_z = 0.0;
  const StemInfo& q = m.stems[side];
  for (int i = q.first_segment; i < q.first_segment + q.segment_count; ++i) {
    const Vec3 dir = s.orientation[i] * Vec3::UnitX();
    const Vec3 a = s.position[i] - m.segments.half_length[i] * dir;
    const double t = std::clamp((end - a).dot(dir), 0.0, 2.0 * m.segments.half_length[i]);
    const Vec3 foot = a + t * dir;
    if ((end - foot).norm() < dist) {
      dist = (end - foot).norm();
      axis_z = foot.z();
    }
  }
  return {2.0 * m.segments.radius[last] - dist, end.z() - axis_z};
}

TEST(StemEndRun, AnEndPushedIntoASideStopsAtTheChordLawsDepthInBothOrders) {
  const Scenario sc = test::load_scenario("tests/plastic/data/two-stems.yaml");
  const PlasticLaw law = test::scenario_law(sc, "wheat", "wheat");
  const double reach = sc.stems[0].outer_diameter.nominal();
  const double load = 0.3;  // N
  const double expected = chord_depth(law.curves(false), reach, load);
  const PushResult first = push(load, true), second = push(load, false);
  std::printf("[measured] 0.3 N end into side: depth %.4g mm (pusher first), %.4g mm (second); "
              "chord law %.4g mm\n", 1e3 * first.depth, 1e3 * second.depth, 1e3 * expected);
  EXPECT_NEAR(first.depth / second.depth, 1.0, 0.01);
  EXPECT_NEAR(first.depth / expected, 1.0, 0.03);
  EXPECT_GT(first.end_height, 0.0);
}

TEST(StemEndRun, TenTimesTheLoadDoesNotPushTheEndThroughTheSide) {
  const double reach = 3.5e-3;
  for (const bool pusher_first : {true, false}) {
    const PushResult r = push(3.0, pusher_first);
    std::printf("[measured] 3 N end into side (pusher %s): depth %.4g mm, end %.4g mm over the "
                "side's axis\n", pusher_first ? "first" : "second", 1e3 * r.depth, 1e3 * r.end_height);
    EXPECT_GT(r.end_height, 0.5 * reach) << "the end sank past half the reach";
    EXPECT_LT(r.depth, 0.5 * reach);
  }
}

}  // namespace
}  // namespace stemsim
