// A stem end on a plate (issue 10 item 3; physics.md §2 "Stem ends"; README "Contact laws"):
// the end-contact law F = w(c) k_end delta, k_end = E A_wall / D, computed here from the
// tube's section; a tilted end blends into the transverse line law by 1 - w.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>

#include "plate_rig.hpp"
#include "repo_paths.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

namespace stemsim {
namespace {

constexpr double kPi = std::numbers::pi;

/// w(c) of README "Contact laws": smoothstep from c = cos 60 deg to cos 30 deg.
double end_on_weight_reference(double c) {
  const double x = std::clamp((c - 0.5) / (std::sqrt(3.0) / 2.0 - 0.5), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

TEST(StemEndOnPlate, AStandingEndBearsWithTheEndLawAndATiltedOneBlendsIntoTheLineLaw) {
  // One segment (plate_rig.hpp: D 3.5 mm, wall 0.5 mm, E 5 GPa) with its lower end delta into
  // a flat plate, tilted by tau from the vertical: F = w k_end delta + (1 - w) k_e delta^2 /
  // (2 cos tau) (the straight plastic table along the axis, overlap delta - s cos tau).
  const double R = 0.5 * test::kStemDiameter, Ri = R - 0.5e-3;
  const double k_end = 5.0e9 * kPi * (R * R - Ri * Ri) / (2.0 * R);
  const double delta = 20e-6;  // m
  for (const double deg : {0.0, 20.0, 40.0, 50.0, 70.0}) {
    const double tau = deg * kPi / 180.0;
    const Vec3 dir(std::sin(tau), 0, std::cos(tau));
    const Vec3 lower_end(0.01, 0.005, R - delta);
    const Vec3 centre = lower_end + 0.5 * test::kStemLength * dir;
    const test::PlateContact c = test::plate_contact(test::kPlasticLaw, 4, 4, centre, dir);
    const double w = end_on_weight_reference(std::cos(tau));
    const double expected =
        w * k_end * delta + (1.0 - w) * test::kPlasticKe * delta * delta / (2.0 * std::cos(tau));
    std::printf("[measured] end on plate, tilt %g deg: %.5g N (w %.3f), expected %.5g N\n", deg,
                c.on_stem.z(), w, expected);
    EXPECT_NEAR(c.on_stem.z() / expected, 1.0, 1e-6) << deg << " deg";
    EXPECT_NEAR(c.on_plate.z(), -c.on_stem.z(), 1e-9 * expected);
  }
}

TEST(StemEndOnPlate, AStemStandingOnItsEndUnderALoadCompressesInSeriesAndStaysOnThePlate) {
  // 4 segments standing on a held plate, 20 N on the top end: at rest the lower end sinks
  // F / k_end (the top end is free; the joints carry F axially).
  test::TempDir dir("end-on-plate");
  test::write_flat_plate_rig(dir.path(), 0.1, 2, 2);
  const double load = 20.0;  // N, below the 27 N Euler load of this free-top column
  const auto file = dir.write("stand.yaml", test::flat_plate_scenario_head("stand") + fmt::format(R"(    shear_modulus: 4.0e8
    contact:
      steel: {{params: {}}}
    friction: {{steel: 0.27}}
stems:
  - material: wheat
    count: 1
    length: 0.02
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement: {{type: line, start: [0.0, 0.0, 0.0218], direction: [0, 0, -1]}}
    loads:
      - {{at: start, force: [0, 0, {}]}}
simulation:
  duration: 0.01
  time_step: auto
  gravity: [0, 0, 0]
  global_damping: 20000
output:
  vtk: false
)", test::source_path("machines/plate-press/wheat-steel.yaml").string(), -load));
  const Scenario sc = read_scenario(file, {});
  const BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, built.state);
  while (sim.state().time < sc.simulation.duration) sim.step();
  const Model& m = sim.model();
  const State& s = sim.state();
  const int last = m.stems[0].first_segment + m.stems[0].segment_count - 1;
  const Vec3 end = s.position[last] + s.orientation[last] * Vec3(m.segments.half_length[last], 0, 0);
  const double R = 1.75e-3, Ri = 1.25e-3;
  const double k_end = 5.0e9 * kPi * (R * R - Ri * Ri) / (2.0 * R);
  const double sunk = R - end.z();  // m, the cap's overlap with the plate (face at z = 0)
  std::printf("[measured] 20 N on a standing stem: end cap %.4g um into the plate, F / k_end %.4g um; "
              "plate load %.5g N\n", 1e6 * sunk, 1e6 * load / k_end, sim.link_loads().at(0).force.z());
  EXPECT_NEAR(sunk / (load / k_end), 1.0, 0.02);
  EXPECT_NEAR(-sim.link_loads().at(0).force.z() / load, 1.0, 0.02);
  EXPECT_GT(end.z(), 0.0);  // the axis stays above the plate
}

}  // namespace
}  // namespace stemsim
