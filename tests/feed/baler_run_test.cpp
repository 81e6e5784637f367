// A baler run through `stemsim run` (README "Square baler"): a charge every revolution while
// the plunger is retracted (its position, from sensors.csv, at its lowest), the stem count
// growing by the charge, no stem lost (mass computed here from the straws' geometry), the
// per-stroke summary and plots, and a resume across a charge that continues bit-identically.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <vector>

#include <nlohmann/json.hpp>

#include "baler_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json summary_of(const fs::path& out) {
  return nlohmann::json::parse(read_text(out / "summary.json"));
}

nlohmann::json without_wall_time(nlohmann::json j) {
  for (const char* key : {"wall_time", "stage_time", "segment_steps_per_second"}) j.erase(key);
  return j;
}

// Release only: 3.1 s and 1.6 s (x 2) of baler take minutes under the sanitizers; the feed's
// pieces (schedule, placement, grown state) are tested there by feed_unit_tests.
#ifdef FEED_TESTS_SANITIZED
#define SKIP_UNDER_SANITIZERS() GTEST_SKIP() << "Release only (minutes under the sanitizers)"
#else
#define SKIP_UNDER_SANITIZERS() (void)0
#endif

TEST(SquareBaler, AChargeArrivesEachRevolutionWithThePlungerRetractedAndNoStemIsLost) {
  SKIP_UNDER_SANITIZERS();
  TempDir dir("baler-run");
  BalerCase c;  // 8 straws a charge; at 40 rpm (gentler than the shipped 93) for 3.1 s:
  c.rpm = 40.0;  // charges at 0, 1.5 and 3 s
  c.duration = 3.1;
  const auto file = dir.write("baler.yaml", baler_scenario(c));
  const CliResult r = run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
  const nlohmann::json s = summary_of(dir / "out");
  const double period = 60.0 / c.rpm;
  ASSERT_EQ(s["feed"]["charges"].get<int>(), 3);
  ASSERT_EQ(s["feed"]["stems"].get<int>(), 3 * c.count);
  const auto& strokes = s["strokes"];
  ASSERT_EQ(strokes.size(), 3u);
  for (int n = 0; n < 3; ++n) {
    EXPECT_EQ(strokes[n]["stems"].get<int>(), (n + 1) * c.count) << n;
    EXPECT_NEAR(strokes[n]["start"].get<double>(), n * period, 1e-4) << n;
  }
  // The first two strokes passed their front dead centre; the third has only begun.
  for (int n = 0; n < 2; ++n) {
    EXPECT_TRUE(strokes[n]["complete"].get<bool>());
    EXPECT_GT(strokes[n]["peak_force"].get<double>(), 0.0);
    EXPECT_GT(strokes[n]["bale_length"].get<double>(), 0.0);
    EXPECT_GT(strokes[n]["bale_density"].get<double>(), 0.0);
    // Stems that glide out of the open chamber (gravity 0.0981 m/s^2: friction stops them
    // slowly) are counted, never deleted (the mass check below has them all).
    EXPECT_GE(strokes[n]["ejected"].get<int>(), 0);
    EXPECT_LE(strokes[n]["ejected"].get<int>(), strokes[n]["stems"].get<int>());
  }
  EXPECT_FALSE(strokes[2]["complete"].get<bool>());
  // Mass conservation: every fed straw is in the machine (tube section x length x density).
  const double R = 0.5 * 0.0035, Ri = R - 0.0005;
  const double straw = 1500.0 * std::numbers::pi * (R * R - Ri * Ri) * 0.08;  // kg
  EXPECT_NEAR(s["bulk"]["mass_total"].get<double>(), 3 * c.count * straw, 1e-9 * straw);
  EXPECT_EQ(s["bulk"]["stems_outside"].get<int>(), 0);
  // The plunger at the charges' arrival: at its lowest position (0: the crank starts
  // retracted), in the records nearest to them (every 5 ms).
  std::ifstream csv(dir / "out" / "sensors.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  ASSERT_EQ(line.rfind("time,plunger.position,", 0), 0u) << line;
  double at_second = -1.0;
  while (std::getline(csv, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const std::string rest = line.substr(line.find(',') + 1);
    const double q = std::stod(rest.substr(0, rest.find(',')));
    if (std::abs(t - period) < 0.0026) at_second = q;  // records every 5 ms
  }
  // Within 2.5 ms of the dead centre the slider has moved at most r (omega dt)^2 / 2 (1 + r / l).
  const double omega = 2.0 * std::numbers::pi * c.rpm / 60.0;
  EXPECT_GE(at_second, 0.0);
  EXPECT_LT(at_second, 0.0875 * std::pow(omega * 0.0026, 2) / 2.0 * (1.0 + 0.0875 / 0.3) + 1e-12);
  EXPECT_TRUE(fs::exists(dir / "out" / "plunger_force_crank_angle.svg"));
  EXPECT_TRUE(fs::exists(dir / "out" / "bale_density_strokes.svg"));
}

TEST(SquareBaler, AResumeAcrossAChargeContinuesBitIdentically) {
  SKIP_UNDER_SANITIZERS();
  TempDir dir("baler-resume");
  BalerCase c;
  c.rpm = 40.0;
  c.duration = 1.6;          // charges at 0 and 1.5 s
  c.checkpoint_every = 0.55; // checkpoints at 0.55 (one charge), 1.1 and 1.6 s (two)
  const auto file = dir.write("baler.yaml", baler_scenario(c));
  const fs::path full = dir / "full", resumed = dir / "resumed";
  ASSERT_EQ(run_stemsim_args({"run", file.string(), "--out", full.string(), "--quiet"}).exit_code, 0);
  // From the checkpoint at 0.3 s: the second charge arrives in the resumed part.
  const CliResult r = run_stemsim_args({"run", file.string(), "--out", resumed.string(), "--quiet",
                                        "--resume", (full / "checkpoints" / "checkpoint-000001.ckpt").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
  EXPECT_EQ(read_text(full / "sensors.csv"), read_text(resumed / "sensors.csv"));
  EXPECT_EQ(without_wall_time(summary_of(full)), without_wall_time(summary_of(resumed)));
  // And from the one after the charge (its model has both charges).
  const fs::path again = dir / "again";
  const CliResult r2 = run_stemsim_args({"run", file.string(), "--out", again.string(), "--quiet",
                                         "--resume", (full / "checkpoints" / "checkpoint-000003.ckpt").string()});
  ASSERT_EQ(r2.exit_code, 0) << r2.output << r2.err;
  EXPECT_EQ(without_wall_time(summary_of(full)), without_wall_time(summary_of(again)));
}

}  // namespace
}  // namespace stemsim::test

namespace stemsim::test {
namespace {

TEST(SquareBaler, TheShippedBalersBaleGetsDenserStrokeAfterStrokeAndKeepsEveryStem) {
  SKIP_UNDER_SANITIZERS();
  // The shipped machines/square-baler scenario as it is (four strokes of the 1/4-scale baler at
  // its real 93 strokes/min, 30 straws a charge, true gravity): every charge stays in the
  // chamber. The first two spread into the empty chamber (the bale's length doubles with its
  // mass); from then on each charge is pressed onto the ones before, so the bale at each front
  // dead centre holds more straw in about the same length.
  TempDir dir("baler-shipped");
  const fs::path out = dir / "out";
  const CliResult r = run_stemsim_args(
      {"run", source_path("machines/square-baler/square-baler.yaml").string(), "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
  const nlohmann::json s = summary_of(out);
  const auto& strokes = s["strokes"];
  ASSERT_EQ(strokes.size(), 4u);
  const int per_charge = s["feed"]["stems_per_charge"].get<int>();
  std::vector<double> density;  // kg/m^3 at each front dead centre
  for (std::size_t n = 0; n < strokes.size(); ++n) {
    const auto& k = strokes[n];
    ASSERT_TRUE(k["complete"].get<bool>()) << n;
    EXPECT_EQ(k["stems"].get<int>(), static_cast<int>(n + 1) * per_charge) << n;
    EXPECT_EQ(k["ejected"].get<int>(), 0) << "stroke " << n + 1 << ": stems left the chamber";
    density.push_back(k["bale_density"].get<double>());
  }
  for (std::size_t n = 2; n < density.size(); ++n)
    EXPECT_GT(density[n], 1.15 * density[n - 1]) << "stroke " << n + 1;
  EXPECT_GT(density[1], 0.9 * density[0]);
  EXPECT_GT(density.back(), 1.5 * density.front());
  // The straws' true mass (computed here from the tube geometry) is all in the summary's bulk
  // mass: none lost.
  const double straw = 1500.0 * std::numbers::pi / 4.0 * (0.0035 * 0.0035 - 0.0025 * 0.0025) * 0.08;  // kg
  EXPECT_NEAR(s["bulk"]["mass_total"].get<double>(), 4 * per_charge * straw, 1e-9 * 4 * per_charge * straw);
}

}  // namespace
}  // namespace stemsim::test

namespace stemsim::test {
namespace {

TEST(SquareBaler, OneAndTwoThreadsGiveBitIdenticalRuns) {
  SKIP_UNDER_SANITIZERS();
  // The shipped baler's first 0.4 s (the plunger meets the first charge: enough candidate
  // pairs for the contact loop to run on two threads; stems end-on against floor and walls).
  // This caught the flat mesh path's stale run share (results parted at t = 0.1 s).
  TempDir dir("baler-threads");
  std::string sensors[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const fs::path out = dir / ("out" + std::to_string(threads));
    const CliResult r = run_stemsim_args({"run", source_path("machines/square-baler/square-baler.yaml").string(),
                                          "--out", out.string(), "--quiet", "--threads", std::to_string(threads),
                                          "--set", "simulation.duration=0.4"});
    ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
    sensors[threads - 1] = read_text(out / "sensors.csv");
  }
  ASSERT_GT(sensors[0].size(), 1000u);
  EXPECT_TRUE(sensors[0] == sensors[1]) << "sensors.csv differs between 1 and 2 threads";
}

}  // namespace
}  // namespace stemsim::test
