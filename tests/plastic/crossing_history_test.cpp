// Crossed straws stepped through a load history (issue 10, physics.md §2 "Plasticity",
// "Contact geometry"): every point of the crossing chord sees the history of its own stem
// location, so monotone loading follows the virgin curve at every point and unloading /
// reloading follows each point's own d_max branch.
//
// Geometry: stem 0 along x centred at the origin, stem 1 turned by phi about z, its axis at
// height h = 2R - delta. A point at s on stem 0 is sqrt(h^2 + s^2 sin^2 phi) from stem 1's
// axis: overlap delta(s) = 2R - sqrt(h^2 + s^2 sin^2 phi); the identical stems take
// delta(s) / 2 each; the point force's z share is h / sqrt(h^2 + s^2 sin^2 phi).
// Reference (computed here, not by the contact code): a fine grid along stem 0's axis keeps
// d_max at every grid point over the steps; the force of a step is
//   F = integral f(delta(s) / 2, d_max(s)) h / sqrt(h^2 + s^2 sin^2 phi) ds   (Simpson),
// with d_max from the earlier steps, then d_max(s) is raised, as the solver does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "plastic_fixture.hpp"
#include "contact_stage/contact_stage.hpp"
#include "model/stage_timer.hpp"

namespace stemsim {
namespace {

constexpr double kPi = std::numbers::pi;

/// Places a stem's segments on the straight line through `centre` along unit `direction`.
void place_stem_on_line(const Model& model, State& state, int stem, const Vec3& centre,
                        const Vec3& direction) {
  const StemInfo& info = model.stems.at(stem);
  const Quat q = Quat::FromTwoVectors(Vec3::UnitX(), direction);
  const double l = info.length / info.segment_count;
  for (int i = 0; i < info.segment_count; ++i) {
    const int s = info.first_segment + i;
    state.position[s] = centre + ((i + 0.5) * l - 0.5 * info.length) * direction;
    state.orientation[s] = q;
  }
}

/// The two-stem scenario with its contact stage, pressed step by step (positions set, forces
/// computed, history raised: the contact part of a step, without the integrator).
class PressedPair {
 public:
  explicit PressedPair(const std::vector<std::string>& overrides)
      : scenario_(test::load_scenario("tests/plastic/data/two-stems.yaml", overrides)),
        built_(build_scenario(scenario_)),
        stage_(make_contact_stage(*built_.model)) {}

  /// Upper stem at angle phi over the lower one with overlap delta; `swap`: stem 0 is the
  /// upper one. Returns the z force on the upper stem (N).
  double press(double phi, double delta, bool swap = false) {
    const Model& m = *built_.model;
    State& s = built_.state;
    const double reach = 0.5 * (scenario_.stems[0].outer_diameter.nominal() +
                                scenario_.stems[1].outer_diameter.nominal());
    const int lower = swap ? 1 : 0, upper = swap ? 0 : 1;
    place_stem_on_line(m, s, lower, Vec3::Zero(), Vec3::UnitX());
    place_stem_on_line(m, s, upper, Vec3(0, 0, reach - delta),
                       Vec3(std::cos(phi), std::sin(phi), 0.0));
    std::fill(s.force.begin(), s.force.end(), Vec3::Zero());
    std::fill(s.torque.begin(), s.torque.end(), Vec3::Zero());
    stage_->compute(m, s, timer_, m.time_step);
    const StemInfo& info = m.stems[upper];
    Vec3 f = Vec3::Zero();
    for (int i = 0; i < info.segment_count; ++i) f += s.force[info.first_segment + i];
    stage_->update_history(m, s);
    return f.z();
  }
  const Scenario& scenario() const { return scenario_; }
  const Model& model() const { return *built_.model; }
  /// The ledger's plastic work (J), from the laws' curves and the history.
  double plastic_work() const { return stage_->plastic_work(*built_.model, built_.state); }

 private:
  Scenario scenario_;
  BuiltScenario built_;
  std::unique_ptr<ContactStage> stage_;
  StageTimer timer_;
};

/// The reference of the header comment.
class ChordReference {
 public:
  ChordReference(const PlasticCurveSet& curves, double radius, double length)
      : curves_(curves), R_(radius), half_(0.5 * length), d_max_(kPoints + 1, 0.0) {}

  double press(double phi, double delta) {
    const double h = 2.0 * R_ - delta, sn = std::sin(phi);
    const double ds = 2.0 * half_ / kPoints;
    double sum = 0.0;
    for (int i = 0; i <= kPoints; ++i) {
      const double s = -half_ + i * ds;
      const double dist = std::sqrt(h * h + s * s * sn * sn);
      const double d = std::max(0.0, 2.0 * R_ - dist) / 2.0;
      const double f = d > 0.0 ? curves_.force(d, d_max_[i]) * h / dist : 0.0;
      sum += f * (i == 0 || i == kPoints ? 1.0 : (i % 2 ? 4.0 : 2.0));
      d_max_[i] = std::max(d_max_[i], d);
    }
    return sum * ds / 3.0;
  }

 private:
  static constexpr int kPoints = 40000;  // even
  const PlasticCurveSet& curves_;
  double R_, half_;
  std::vector<double> d_max_;
};

/// Overlaps (m) of a load path: linear ramps between the given turning points, `per_leg`
/// steps each.
std::vector<double> load_path(const std::vector<double>& turns, int per_leg) {
  std::vector<double> out;
  for (std::size_t leg = 0; leg + 1 < turns.size(); ++leg)
    for (int i = 1; i <= per_leg; ++i)
      out.push_back(turns[leg] + (turns[leg + 1] - turns[leg]) * i / per_leg);
  return out;
}

struct PathError {
  double worst = 0.0;  // largest |F - F_ref| / F_ref over the steps with F_ref >= floor
  double peak = 0.0;   // N, largest reference force
};

/// Runs the path on the solver and the reference; compares steps whose reference force is at
/// least `floor_fraction` of the path's peak reference force.
PathError run_path(const std::vector<std::string>& overrides, double phi,
                   const std::vector<double>& path, double floor_fraction) {
  PressedPair pair(overrides);
  const PlasticLaw law = test::scenario_law(pair.scenario(), "wheat", "wheat");
  ChordReference ref(law.curves(false), 0.5 * pair.scenario().stems[0].outer_diameter.nominal(),
                     pair.scenario().stems[0].length.nominal());
  std::vector<double> got, want;
  for (const double delta : path) {
    got.push_back(pair.press(phi, delta));
    want.push_back(ref.press(phi, delta));
  }
  PathError e;
  e.peak = *std::max_element(want.begin(), want.end());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (want[i] < floor_fraction * e.peak) continue;
    e.worst = std::max(e.worst, std::abs(got[i] - want[i]) / want[i]);
  }
  return e;
}

// Monotone loading never unloads a point, so every point must follow the virgin curve: within
// 1 % of the chord integral (shipped wheat-wheat law, yielding at f_y; 16 history nodes per
// 5 mm segment: the linear interpolation between nodes converges as h^2, see below).
TEST(CrossingHistory, MonotoneCrossingFollowsTheVirginCurveAtEveryPointOfTheChord) {
  const auto path = load_path({0.0, 4.0e-4}, 40);
  for (const double phi_deg : {90.0, 30.0}) {
    SCOPED_TRACE("phi = " + std::to_string(phi_deg) + " deg");
    const PathError e = run_path({"simulation.history_stations=16"}, phi_deg * kPi / 180.0, path, 0.02);
    std::printf("monotone, phi %.0f: worst %.4f\n", phi_deg, e.worst);
    EXPECT_LT(e.worst, 0.01);
  }
}

TEST(CrossingHistory, LoadUnloadReloadFollowsEachPointsOwnHistory) {
  // Load to 0.3 mm, unload to 0.1 mm, reload to 0.4 mm (past the first maximum).
  const auto path = load_path({0.0, 3.0e-4, 1.0e-4, 4.0e-4}, 30);
  for (const double phi_deg : {90.0, 30.0}) {
    SCOPED_TRACE("phi = " + std::to_string(phi_deg) + " deg");
    // 32 nodes per 5 mm segment (spacing 0.16 mm, R / 11): the 3 % needs the nodes that fine.
    const PathError e = run_path({"simulation.history_stations=32"}, phi_deg * kPi / 180.0, path, 0.1);
    std::printf("cycle, shipped law, phi %.0f: worst %.4f\n", phi_deg, e.worst);
    EXPECT_LT(e.worst, 0.03);
  }
}

TEST(CrossingHistory, ErrorShrinksAsHistoryNodesAreRefined) {
  const auto path = load_path({0.0, 3.0e-4, 1.0e-4, 4.0e-4}, 30);
  std::vector<double> errors;
  for (const int k : {4, 8, 16, 32}) {
    const PathError e =
        run_path({"simulation.history_stations=" + std::to_string(k)}, kPi / 2.0, path, 0.1);
    std::printf("cycle, phi 90, %2d nodes per segment: worst %.4f\n", k, e.worst);
    errors.push_back(e.worst);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]);
  EXPECT_LT(errors.back(), 0.25 * errors.front());
}

// physics.md §5 / issue 10 item 5: the plastic work the ledger books comes from the law's
// curves (the area between the virgin curve and each location's unloading branch), not from
// the contact forces. Reference computed here: the work the press did on the pair,
// integral F d(delta) over a load-unload-reload-unload path (trapezoid over the steps), all
// of it dissipated once the stems are apart again. The two must agree: a law whose forces
// disagreed with its curves would not.
TEST(CrossingHistory, PlasticWorkFromTheCurvesEqualsTheWorkOfThePress) {
  const auto path = load_path({0.0, 3.0e-4, 1.0e-4, 4.0e-4, 0.0}, 60);
  for (const double phi_deg : {90.0, 30.0}) {
    SCOPED_TRACE("phi = " + std::to_string(phi_deg) + " deg");
    PressedPair pair({"simulation.history_stations=32"});
    double work = 0.0, previous_force = 0.0, previous_delta = 0.0;  // J, N, m
    for (const double delta : path) {
      const double force = pair.press(phi_deg * kPi / 180.0, delta);
      work += 0.5 * (force + previous_force) * (delta - previous_delta);
      previous_force = force;
      previous_delta = delta;
    }
    std::printf("crossed pair, phi %.0f: press work %.6g J, ledger %.6g J\n", phi_deg, work,
                pair.plastic_work());
    ASSERT_GT(work, 0.0);
    // Measured 0.03 % (90 deg) and 0.01 % (30 deg) at 32 nodes per segment: the ledger books
    // at the quadrature points the forces act at (0.55 % / 0.1 % when it booked at the nodes).
    EXPECT_NEAR(pair.plastic_work() / work, 1.0, 0.005);
  }
}

TEST(CrossingHistory, ForcesDoNotDependOnWhichStemHasTheLowerId) {
  // Different diameters and an oblique crossing: integrating along one axis only would give
  // different forces for the two numberings.
  const std::vector<std::string> thin = {"stems.1.outer_diameter=0.0028", "stems.1.wall_thickness=0.0004"};
  const auto path = load_path({0.0, 3.0e-4, 1.0e-4, 4.0e-4}, 20);
  for (const double phi_deg : {90.0, 50.0, 10.0}) {
    SCOPED_TRACE("phi = " + std::to_string(phi_deg) + " deg");
    PressedPair first(thin);
    // The same geometry numbered the other way: stem 0 is the thin, upper stem.
    PressedPair swapped({"stems.0.outer_diameter=0.0028", "stems.0.wall_thickness=0.0004"});
    double worst = 0.0, peak = 0.0;
    for (const double delta : path) {
      const double a = first.press(phi_deg * kPi / 180.0, delta, false);
      const double b = swapped.press(phi_deg * kPi / 180.0, delta, true);
      peak = std::max(peak, std::abs(a));
      worst = std::max(worst, std::abs(a - b));
    }
    ASSERT_GT(peak, 0.0);
    EXPECT_LT(worst, 1e-9 * peak);
  }
}

}  // namespace
}  // namespace stemsim
