// Static friction (issue 10, physics.md §3): a straw lying along the slope of a plate tilted
// below its friction angle stays put (Cundall–Strack spring with a Coulomb cap holds it, at
// any mass scaling); tilted above it, it slides with a = g (sin a - mu cos a).
// The tilt is the gravity vector's: g (sin a, 0, -cos a) on the flat bottom plate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "plate_rig.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

constexpr double kG = 9.81;   // m/s^2
constexpr double kMu = 0.27;  // wheat on steel (the scenario's friction)

/// Mean x of the stem's segment centres (m).
double stem_x(const Simulation& sim) {
  double x = 0.0;
  for (const Vec3& p : sim.state().position) x += p.x();
  return x / static_cast<double>(sim.state().position.size());
}

struct Slide {
  double settled_x = 0.0;  // m, at t_settle
  double x_at_t1 = 0.0, x_at_t2 = 0.0, t1 = 0.0, t2 = 0.0;
};

Simulation incline_run(double incline_deg, double mass_scaling, bool werner_haff = false) {
  const double a = incline_deg * std::numbers::pi / 180.0;
  std::vector<std::string> overrides = {
      fmt::format("simulation.gravity=[{}, 0, {}]", kG * std::sin(a), -kG * std::cos(a)),
      fmt::format("simulation.mass_scaling={}", mass_scaling)};
  const Scenario sc = read_scenario(data_dir() / (werner_haff ? "incline-werner-haff.yaml" : "incline.yaml"),
                                    overrides);
  BuiltScenario built = build_scenario(sc);
  return Simulation(built.model, std::move(built.state));
}

void run_until(Simulation& sim, double t) {
  while (sim.state().time < t) sim.step();
}

TEST(StaticFriction, StrawOnAPlateTiltedBelowItsFrictionAngleStaysPut) {
  // 10 deg < atan(0.27) = 15.1 deg. After 0.01 s of settling onto the plate, the straw moves
  // less than 1 um while watched: 0.2 s at mass scaling 100, 0.02 s at 1 (the steps that take),
  // 5 ms under the sanitizers. The Werner-Haff law creeps here (next test).
  for (const double scaling : {1.0, 100.0}) {
    SCOPED_TRACE("mass scaling " + std::to_string(scaling));
    Simulation sim = incline_run(10.0, scaling);
    const double settle = kSanitized ? 0.002 : 0.01;
    const double watch = kSanitized ? 0.005 : (scaling == 1.0 ? 0.02 : 0.2);
    run_until(sim, settle);
    const double x0 = stem_x(sim);
    run_until(sim, settle + watch);
    EXPECT_LT(std::abs(stem_x(sim) - x0), 1e-6) << "moved " << stem_x(sim) - x0 << " m";
  }
}

/// Largest move (m) of any segment centre of a pile of five 20 mm straws along the slope of a held
/// flat plate tilted 8 deg, between `settle` and `settle + watch` (s): three side by side on the
/// plate, two in their grooves on top (each resting on two below). Steel friction 0.27, straw
/// on straw `mu_straw`; mass scaling 100.
double pile_move(double mu_straw, double settle, double watch) {
  TempDir dir("repose");
  write_flat_plate_rig(dir.path(), 0.1, 2, 2);
  const double R = 1.75e-3, a = 8.0 * std::numbers::pi / 180.0;
  std::string stems;
  auto straw = [&](double y, double z) {
    stems += fmt::format(R"(  - material: wheat
    count: 1
    length: 0.02
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement: {{type: line, start: [-0.01, {:.17g}, {:.17g}], direction: [1, 0, 0]}}
)", y, z);
  };
  for (const double y : {-2.0 * R, 0.0, 2.0 * R}) straw(y, R);
  for (const double y : {-R, R}) straw(y, R + std::sqrt(3.0) * R);
  const auto file = dir.write("pile.yaml", flat_plate_scenario_head("repose") + fmt::format(R"(    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {{params: {}}}
      wheat: {{params: {}}}
    friction: {{steel: 0.27, wheat: {}}}
stems:
{}simulation:
  duration: 1.0
  time_step: auto
  mass_scaling: 100
  gravity: [{:.17g}, 0, {:.17g}]
output:
  vtk: false
)", source_path("machines/plate-press/wheat-steel.yaml").string(),
      source_path("machines/plate-press/wheat-wheat.yaml").string(), mu_straw, stems,
      kG * std::sin(a), -kG * std::cos(a)));
  const Scenario sc = read_scenario(file, {});
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
  run_until(sim, settle);
  const std::vector<Vec3> before = sim.state().position;
  run_until(sim, settle + watch);
  double worst = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i)
    worst = std::max(worst, (sim.state().position[i] - before[i]).norm());
  return worst;
}

TEST(StaticFriction, APileOfStemsOnAPlateTiltedBelowItsAngleOfReposeStaysPut) {
  // Cylinders piled two on three roll apart unless friction at the cylinder contacts and on the
  // ground reaches 2 - sqrt(3) = 0.268 (the bottom ones roll outwards: rolling is held by
  // friction torques alone). Steel 0.27 and straw on straw 0.35: the pile (of 20 mm straws)
  // holds on the 8 deg slope (below the friction angles, 15.1 and 19.3 deg), no centre moving
  // 1 um in 0.03 s; straw on straw 0.2: the same pile spreads (more than 20 um in 0.03 s).
  // Under the sanitizers a 0.01 s watch: below 1 um, and more than 10 um.
  const double settle = 0.01, watch = kSanitized ? 0.01 : 0.03;
  const double held = pile_move(0.35, settle, watch), spread = pile_move(0.2, settle, watch);
  std::printf("[measured] 5-straw pile on a plate tilted 8 deg: largest move in %g s %.3g um "
              "(straw mu 0.35), %.3g um (straw mu 0.2)\n", watch, 1e6 * held, 1e6 * spread);
  EXPECT_LT(held, 1e-6);
  EXPECT_GT(spread, kSanitized ? 10e-6 : 20e-6);
}

TEST(StaticFriction, TheSpringsThatHoldAStrawOnATiltedPlateStoreTheirEnergyInTheBalance) {
  // The straw at rest on the 10 deg slope: its friction springs carry the weight's component
  // along the slope, F_t = m g sin a, and store F_t^2 / (2 k_t) with k_t = (2/7) k_e L (the
  // Cundall-Strack ratio on the tangent normal stiffness of a flat line contact of length L,
  // on the elastic slope k_e of the wheat-steel law: the overlap is ~8 nm). That energy is
  // gravity's work not yet dissipated: the energy balance counts it as stored, so it closes
  // within a tenth of it (left out, the balance would be off by all of it).
  const double a = 10.0 * std::numbers::pi / 180.0;
  Simulation sim = incline_run(10.0, 1.0);
  run_until(sim, kSanitized ? 0.005 : 0.02);
  const double R = 1.75e-3, r = 1.25e-3, L = 0.05, density = 1500.0;  // the scenario's straw
  const double mass = density * std::numbers::pi * (R * R - r * r) * L;  // kg
  const double k_e = 9.0e6;                                              // N/m^2, wheat-steel.yaml
  const double f_t = mass * kG * std::sin(a);
  const double expected = f_t * f_t / (2.0 * (2.0 / 7.0) * k_e * L);  // J
  const EnergyLedger& e = sim.state().energy;
  std::printf("[measured] spring energy %.4g J (expected %.4g J), imbalance %.3g J, external work %.4g J\n",
              e.elastic_friction, expected, e.imbalance(), e.external_work);
  EXPECT_NEAR(e.elastic_friction, expected, 0.1 * expected);
  EXPECT_LT(std::abs(e.imbalance()), 0.1 * expected);
}

TEST(StaticFriction, WernerHaffFrictionCreepsWhereTheSpringHolds) {
  // The same straw and tilt with the seed's viscous-limited law (no static part): it creeps at
  // F_t / gamma_t (~30 um/s here at mass scaling 100), while the spring holds it: over the same
  // window (0.2 s; 5 ms under the sanitizers) the Werner-Haff straw moves more than 1 um
  // (20 nm) and more than 10 times the other.
  const double settle = 0.01, window = kSanitized ? 0.005 : 0.2;
  double moved[2] = {0.0, 0.0};
  for (int werner_haff = 0; werner_haff < 2; ++werner_haff) {
    Simulation sim = incline_run(10.0, 100.0, werner_haff == 1);
    run_until(sim, settle);
    const double x0 = stem_x(sim);
    run_until(sim, settle + window);
    moved[werner_haff] = std::abs(stem_x(sim) - x0);
  }
  EXPECT_GT(moved[1], kSanitized ? 2e-8 : 1e-6) << "Werner-Haff moved " << moved[1] << " m";
  EXPECT_GT(moved[1], 10.0 * moved[0]) << "spring " << moved[0] << " m, Werner-Haff " << moved[1] << " m";
}

TEST(StaticFriction, StrawOnAPlateTiltedAboveItsFrictionAngleSlidesWithTheCoulombAcceleration) {
  // 25 deg > 15.1 deg: a = g (sin a - mu cos a) = 1.745 m/s^2, measured from three positions
  // once sliding is steady (x = x0 + v0 t + a t^2 / 2 through them).
  const double deg = 25.0, a = deg * std::numbers::pi / 180.0;
  const double expected = kG * (std::sin(a) - kMu * std::cos(a));
  Simulation sim = incline_run(deg, 100.0);
  const double t0 = kSanitized ? 0.005 : 0.02, h = kSanitized ? 0.005 : 0.03;
  run_until(sim, t0);
  const double x0 = stem_x(sim), s0 = sim.state().time;
  run_until(sim, s0 + h);
  const double x1 = stem_x(sim), s1 = sim.state().time;
  run_until(sim, s0 + 2.0 * h);
  const double x2 = stem_x(sim), s2 = sim.state().time;
  // Second divided difference of x(t): a / 2.
  const double d01 = (x1 - x0) / (s1 - s0), d12 = (x2 - x1) / (s2 - s1);
  const double accel = 2.0 * (d12 - d01) / (s2 - s0);
  EXPECT_NEAR(accel, expected, 0.02 * expected);
}

}  // namespace
}  // namespace stemsim::test

namespace stemsim::test {
namespace {

// Friction belongs to the material pair (physics.md §3): one entry serves both numbering
// orders, and two entries that disagree are refused naming both keys.
TEST(FrictionPair, TwoSidesThatDisagreeAreExit2NamingBothKeys) {
  TempDir dir("friction-pair");
  const std::string base = R"(name: pair
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    contact: {barley: {model: linear, k: 1.0e5}}
    friction: {barley: 0.2}
  barley:
    wall_density: 1500
    youngs_modulus: 5.0e9
    contact: {wheat: {model: linear, k: 1.0e5}}
    friction: {wheat: BARLEY_MU}
stems:
  - {material: wheat, count: 1, length: 0.02, outer_diameter: 0.0035, wall_thickness: 0.0005,
     segments: 4, placement: {type: line, start: [0, 0, 0], direction: [1, 0, 0]}}
  - {material: barley, count: 1, length: 0.02, outer_diameter: 0.0035, wall_thickness: 0.0005,
     segments: 4, placement: {type: line, start: [0, -0.01, 0.0034], direction: [0, 1, 0]}}
simulation: {duration: 1.0e-5}
output: {vtk: false}
)";
  auto scenario = [&](const std::string& mu) {
    std::string text = base;
    text.replace(text.find("BARLEY_MU"), 9, mu);
    const auto file = dir / ("pair-" + mu + ".yaml");
    write_text(file, text);
    return file.string();
  };
  const CliResult agree = run_stemsim_args({"check", scenario("0.2")});
  EXPECT_EQ(agree.exit_code, 0) << agree.err;
  const CliResult differ = run_stemsim_args({"check", scenario("0.3")});
  EXPECT_EQ(differ.exit_code, 2) << differ.err;
  EXPECT_NE(differ.err.find("materials.wheat.friction.barley"), std::string::npos) << differ.err;
  EXPECT_NE(differ.err.find("materials.barley.friction.wheat"), std::string::npos) << differ.err;
}

}  // namespace
}  // namespace stemsim::test
