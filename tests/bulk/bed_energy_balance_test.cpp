// Energy balance of a 200-straw bed pressed, released and pressed again (issue 10: "energy
// balance within 0.5 % over a load-unload-reload of ... a 200-stem bed, with the plastic work
// computed independently"; physics.md §5). The shipped wheat laws, 200 straws of 50 mm in two
// segments settled in the bulk box at mass scaling 1e4 (gravity a hundredth of g, as the shipped
// bulk box, so the bed weighs 100 times its true weight), adaptive steps, 32 history nodes per
// segment; the plate goes down to 183 kg/m^3, back up 5 mm and down again 7 mm. The bed is far
// from quasi-static (kinetic/elastic up to 10, the settle does not reach its criterion): the
// hard case for the ledger, with crossings, stem ends, friction and damping at large steps.
// The plastic work comes from the laws' curves at the quadrature points, the damping,
// friction and gravity from the kicks (sim/work_booking.hpp): work in = stored + dissipated.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bulk_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

TEST(BedEnergyBalance, TwoHundredStrawsLoadedUnloadedAndReloadedCloseTheBalanceWithinHalfAPercent) {
#ifdef BULK_TESTS_SANITIZED
  GTEST_SKIP() << "3,100 steps of 400 segments: Release build only";
#endif
  TempDir dir("bed-energy-balance");
  dir.write("stroke.csv",
            "time,position\n0,0\n0.06,-0.015\n0.16,-0.025\n0.20,-0.020\n0.28,-0.027\n");
  BulkBed b;
  b.count = 200;
  b.length = 0.05;
  b.segments = 2;
  b.fill_top = 0.033;
  b.mass_scaling = 1.0e4;
  b.gravity = 0.0981;
  b.time_step = "adaptive";
  b.profile = "{type: table, file: stroke.csv}";
  b.phases =
      "  - {name: settle, until: {kinetic_to_elastic: 1.0e-2, max_time: 0.04}, global_damping: 10}\n"
      "  - {name: compress, duration: 0.28}\n"
      "  - {name: hold, duration: 0.02, motions: hold}\n";
  b.simulation_extra = "  history_stations: 32\n";
  b.every = 0.002;
  const auto file = dir.write("bed.yaml", bulk_scenario(b));
  const CliResult r = run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const double balance = s.at("energy").at("balance_error").get<double>();
  const double plastic = s.at("energy").at("dissipated").at("plastic").get<double>();
  const double damping = s.at("energy").at("dissipated").at("damping").get<double>();
  std::printf("[measured] 200-straw bed cycle: %lld steps, densest %.1f kg/m^3, plastic work %.4g J, "
              "damping %.4g J, energy balance error %.3g\n",
              s.at("steps").get<long long>(), s.at("bulk").at("max_density").get<double>(), plastic,
              damping, balance);
  EXPECT_GT(s.at("bulk").at("max_density").get<double>(), 120.0);  // kg/m^3: the bed was pressed
  EXPECT_GT(plastic, 0.5);                                          // J: and crushed
  EXPECT_EQ(s.at("bulk").at("stems_outside").get<int>(), 0);
  EXPECT_LT(balance, 0.005);
}

}  // namespace
}  // namespace stemsim::test
