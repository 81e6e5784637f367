// Nothing goes through steel (issue 10 item 7 and its test list): a bed of thin straws (D 2.8 mm,
// t 0.4 mm; the plate-press laws were written for a 3.5 mm straw, their d_touch follows each
// stem's own (D - 2t)/2) lying in the bulk box is pressed by its plate, which has a 1 mm gap to
// every wall, until the plate force is more than 100 times the force of its first contact. No
// stem may end up behind the plate or outside the walls, no history node may record a contact
// deformation past the stem's radius (the axis at the steel), and the energy balance closes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bulk_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

TEST(ThinStrawBed, PressedPastAHundredTimesItsFirstContactForceNothingCrossesTheSteel) {
#ifdef BULK_TESTS_SANITIZED
  // 7 s in Release, some 4 minutes under the sanitizers; a smaller bed never reaches 100x (12
  // straws lie side by side, the plate at its limit only touches them). The bulk code paths run
  // under the sanitizers in BulkColumns and Phases; this precision run is the Release build's.
  GTEST_SKIP() << "Release-only precision run (see the comment)";
#endif
  TempDir dir("thin-bed");
  BulkBed b;
  b.count = 40;  // fewer lie side by side without crossings and the plate at its lowest only touches
  b.length = 0.06;
  b.diameter = 0.0028;
  b.wall = 0.0004;
  b.segments = 4;
  b.fill_top = 0.010;     // the straws lie on the floor (crossings) before the plate comes
  b.velocity = -0.25;     // m/s; the plate face (z = 35 mm at 0) ends at 2 mm (its joint's limit)
  b.phases = "  - {name: compress, duration: 0.132}\n";
  b.every = 0.0002;       // the first touching record within 0.05 mm of plate travel
  const auto file = dir.write("bed.yaml", bulk_scenario(b));
  const CliResult r = run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;  // exit 3 would name a stem through a part

  // Plate force: the first record that touches, and the largest.
  const CsvTable sensors = read_csv_table(dir / "out" / "sensors.csv");
  const std::size_t fz = sensors.column("plate.fz");
  double first = 0.0, largest = 0.0;
  for (const auto& row : sensors.rows) {
    const double f = std::stod(row.at(fz));
    if (first == 0.0 && f > 0.0) first = f;
    largest = std::max(largest, f);
  }
  ASSERT_GT(first, 0.0);

  // The deepest contact deformation any history node recorded, per stem radius.
  const CsvTable stems = read_csv_table(dir / "out" / "stems.csv");
  const std::size_t d_max = stems.column("d_max");
  double deepest = 0.0, farthest = 0.0, lowest = 1.0;  // m
  for (const auto& c : stems.rows) {
    deepest = std::max(deepest, std::stod(c.at(d_max)));
    for (const char* key : {"x0", "y0", "x1", "y1"})
      farthest = std::max(farthest, std::abs(std::stod(c.at(stems.column(key)))));
    for (const char* key : {"z0", "z1"}) lowest = std::min(lowest, std::stod(c.at(stems.column(key))));
  }
  const double R = 0.5 * b.diameter, flat = R - b.wall;  // m: the walls touch at R - t

  std::ifstream summary_file(dir / "out" / "summary.json");
  const auto s = nlohmann::json::parse(summary_file);
  std::printf("[measured] thin-straw bed: first contact %.4g N, largest %.4g N (%.0fx); deepest "
              "node deformation %.4g mm (walls touch at %.4g mm, axis at the steel at %.4g mm); "
              "stems outside %d; energy balance error %.4g (plastic work %.4g J from the curves, "
              "%.4g J from the forces)\n",
              first, largest, largest / first, 1e3 * deepest, 1e3 * flat, 1e3 * R,
              s.at("bulk").at("stems_outside").get<int>(), s.at("energy").at("balance_error").get<double>(),
              s.at("energy").at("dissipated").at("plastic").get<double>(),
              s.at("extra").at("plastic_work_from_forces").get<double>());
  EXPECT_GT(largest, 100.0 * first);
  EXPECT_EQ(s.at("bulk").at("stems_outside").get<int>(), 0);
  EXPECT_NEAR(s.at("bulk").at("mass_in_chamber").get<double>(), s.at("bulk").at("mass_total").get<double>(),
              1e-12);
  EXPECT_LT(deepest, R);
  EXPECT_LT(farthest, 0.11);  // the axes inside the walls' faces (x, y = +-0.11 m)
  EXPECT_GT(lowest, 0.0);     // and above the floor's face
  EXPECT_LE(s.at("energy").at("balance_error").get<double>(), 0.01);
}

}  // namespace
}  // namespace stemsim::test
