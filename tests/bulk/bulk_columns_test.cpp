// sensors.csv of a scenario with a `bulk:` block (interface.md "Bulk, baler and restart"):
// bulk.density = m / (area (height_at_zero - travel)) with the stems' mass computed here from
// the scenario's geometry and density, travel = -plate.position (the plate presses along -z);
// bulk.pressure = plate.fz / area; summary.json's final bulk_density and the mass balance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bulk_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

TEST(BulkColumns, DensityIsMassOverEnclosedVolumeAndPressureIsForceOverArea) {
  TempDir dir("bulk-columns");
  BulkBed b;
  // The plate (face at z = 0.035 m) comes down to the stems lying on the floor (crossings
  // high; crushed under their weight x 1e4 to below 3 mm) and ends at z = 2.75 mm, touching the highest.
  b.velocity = -0.5;
  b.fill_top = 0.012;  // the stems lie on the floor before the plate comes (a plate meeting
                       // falling stems at 0.5 m/s can push one through it: not this test)
  b.phases = "  - {name: compress, duration: 0.0645}\n";
  b.every = 0.001;
  const auto file = dir.write("bulk.yaml", bulk_scenario(b));
  const CliResult r =
      run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;

  // Mass of the bed: count x wall density x tube section x length (unscaled).
  const double R = 0.5 * 0.0035, Ri = R - 0.0005;
  const double mass = b.count * 1500.0 * std::numbers::pi * (R * R - Ri * Ri) * b.length;
  const double area = 0.0484, h0 = 0.035;

  const CsvTable csv = read_csv_table(dir / "out" / "sensors.csv");
  const std::size_t position = csv.column("plate.position"), fz = csv.column("plate.fz"),
                    density = csv.column("bulk.density"), pressure = csv.column("bulk.pressure"),
                    travel = csv.column("bulk.travel");
  csv.column("kinetic_to_elastic");
  int rows = 0;
  double peak = 0.0, last_density = 0.0;
  for (const std::vector<std::string>& cells : csv.rows) {
    const double q = std::stod(cells[position]);
    const double expected = mass / (area * (h0 - (-q)));
    EXPECT_NEAR(std::stod(cells[density]), expected, 1e-12 * expected) << "record " << rows;
    EXPECT_NEAR(std::stod(cells[travel]), -q, 1e-15);
    const double p = std::stod(cells[fz]) / area;
    EXPECT_NEAR(std::stod(cells[pressure]), p, 1e-9 * std::abs(p) + 1e-12);
    peak = std::max(peak, p);
    last_density = expected;
    ++rows;
  }
  EXPECT_GT(rows, 40);
  EXPECT_GT(peak, 0.0) << "the plate should reach the bed";

  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_NEAR(s.at("bulk_density").get<double>(), last_density, 1e-12 * last_density);
  EXPECT_NEAR(s.at("bulk").at("mass_total").get<double>(), mass, 1e-12 * mass);
  EXPECT_NEAR(s.at("bulk").at("mass_in_chamber").get<double>(), mass, 1e-12 * mass);
  EXPECT_EQ(s.at("bulk").at("stems_outside").get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "bulk_pressure_density.svg"));
}

}  // namespace
}  // namespace stemsim::test
