// Bulk pressure rises monotonically with density on loading (issue 11's test list): a bed of 40
// wheat straws in the bulk box, settled, then pressed slowly enough to stay quasi-static (true
// gravity, mass scaling 100, the plate at 0.033 m/s once it nears the bed) from its first
// contact to ~100 kg/m^3 (the plate 4 mm above the floor). The loading record is cut into
// eight equal density bins from the first contact to the densest record: the mean pressure of
// each bin is above the one before (single records may dip when a straw slips: that is the
// bed, not the law). The record is quasi-static where the bed carries load, the summary's
// Faborode fit describes it, and the energy balance closes within 0.5 % (32 history nodes per
// 17.5 mm segment; README "Phases, bulk compression").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulk_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

struct LoadingRecord {
  double density = 0.0;    // kg/m^3
  double pressure = 0.0;   // Pa
  double kinetic_to_elastic = 0.0;
};

TEST(QuasiStaticLoading, BulkPressureRisesWithDensityFromFirstContactToTheDensestBed) {
#ifdef BULK_TESTS_SANITIZED
  // 18 s in Release, minutes under the sanitizers; the bulk columns themselves are checked there
  // by BulkColumns.
  GTEST_SKIP() << "Release-only run (see the comment)";
#endif
  TempDir dir("quasi-static-loading");
  {
    std::ofstream path(dir / "plate.csv");
    // Down 18 mm in 0.05 s to just above the settled bed, then 13 mm in 0.4 s (to 4 mm above
    // the floor).
    path << "time,position\n0,0\n0.05,-0.018\n0.45,-0.031\n";
  }
  BulkBed b;
  b.count = 40;
  b.length = 0.07;
  b.fill_top = 0.02;
  b.mass_scaling = 100.0;
  b.time_step = "adaptive";
  b.profile = "{type: table, file: plate.csv}";
  b.phases =
      "  - {name: settle, until: {kinetic_to_elastic: 1.0e-2, max_time: 0.05}, global_damping: 10}\n"
      "  - {name: compress, duration: 0.45}\n";
  b.simulation_extra = "  history_stations: 32\n";
  b.every = 0.002;
  const auto file = dir.write("bed.yaml", bulk_scenario(b));
  const CliResult r = run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;

  const CsvTable csv = read_csv_table(dir / "out" / "sensors.csv");
  const std::size_t density = csv.column("bulk.density"), pressure = csv.column("bulk.pressure"),
                    ratio = csv.column("kinetic_to_elastic");
  std::vector<LoadingRecord> rows;
  for (const std::vector<std::string>& cells : csv.rows)
    rows.push_back({std::stod(cells[density]), std::stod(cells[pressure]), std::stod(cells[ratio])});
  // Loading: from the first record with a force on the plate to the densest one.
  const auto first = std::find_if(rows.begin(), rows.end(), [](const LoadingRecord& x) { return x.pressure > 0.0; });
  ASSERT_NE(first, rows.end()) << "the plate never reached the bed";
  const auto densest = std::max_element(first, rows.end(), [](const LoadingRecord& x, const LoadingRecord& y) {
    return x.density < y.density;
  });
  const double rho0 = first->density, rho1 = densest->density;
  ASSERT_GT(rho1, 3.0 * rho0) << "the bed should be pressed to several times its density at first contact";

  constexpr int kBins = 8;
  std::array<double, kBins> sum{};
  std::array<int, kBins> count{};
  for (auto it = first; it <= densest; ++it) {
    const int bin = std::min(kBins - 1, static_cast<int>((it->density - rho0) / (rho1 - rho0) * kBins));
    sum[bin] += it->pressure;
    ++count[bin];
    // Quasi-static where the bed carries load (above 1 kPa): kinetic energy a small part of the
    // elastic energy, the bound the quasi-static watch uses (README).
    if (it->pressure > 1000.0) {
      EXPECT_LT(it->kinetic_to_elastic, 0.1) << "at " << it->density << " kg/m^3";
    }
  }
  double previous = 0.0;
  for (int i = 0; i < kBins; ++i) {
    ASSERT_GT(count[i], 0) << "bin " << i;
    const double mean = sum[i] / count[i];
    EXPECT_GT(mean, previous) << "bin " << i << " (" << rho0 + (rho1 - rho0) * i / kBins << " to "
                              << rho0 + (rho1 - rho0) * (i + 1) / kBins << " kg/m^3)";
    previous = mean;
  }

  // The exponential law of bulk straw (Faborode and O'Callaghan) describes this loading.
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_GT(s.at("faborode").at("r2").get<double>(), 0.95);
  // Conservation of energy (physics.md §5): work in = stored + dissipated, within 0.5 %, the
  // plastic work booked from the laws' curves at the quadrature points. Measured 0.0003 (0.0127
  // when the ledger booked at the history nodes, 0.0096 now at 8 nodes per segment).
  EXPECT_LT(s.at("energy").at("balance_error").get<double>(), 0.005);
  // The plastic work from the curves and from the contact forces (work absorbed less energy
  // stored, integrated with the step's powers: first order in the step) agree within 2 %
  // (measured 0.9 %).
  const double from_curves = s.at("energy").at("dissipated").at("plastic").get<double>();
  const double from_forces = s.at("extra").at("plastic_work_from_forces").get<double>();
  EXPECT_NEAR(from_curves, from_forces, 0.02 * from_forces);
}

}  // namespace
}  // namespace stemsim::test
