// Determinism across thread counts (style.md: determinism tests): the same pressing run
// (two crossed layers, 2240 segments, so every parallel loop of the step really runs on
// several threads) with --threads 1 and --threads 2 gives bit-identical stems.csv and
// sensors.csv.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace stemsim::test {
namespace {

TEST(ThreadDeterminism, OneAndTwoThreadsGiveBitIdenticalOutputs) {
  TempDir dir("determinism");
  const std::string scenario = (data_dir() / "press-bed.yaml").string();
  // About 50 steps (5 under the sanitizers), a record every 10 (every step).
  const std::string duration = kSanitized ? "1e-05" : "0.0001";
  const std::string every = kSanitized ? "2e-06" : "2e-05";
  std::string files[2][2];
  for (int threads = 1; threads <= 2; ++threads) {
    const std::string out = (dir / ("out" + std::to_string(threads))).string();
    const CliResult r = run_stemsim_args(
        {"run", scenario, "--out", out, "--threads", std::to_string(threads), "--quiet", "--set",
         "simulation.duration=" + duration, "--set", "output.every=" + every});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files[threads - 1][0] = read_text(dir / ("out" + std::to_string(threads)) / "stems.csv");
    files[threads - 1][1] = read_text(dir / ("out" + std::to_string(threads)) / "sensors.csv");
  }
  ASSERT_FALSE(files[0][0].empty());
  ASSERT_GE(read_csv(dir / "out1" / "sensors.csv").rows.size(), 5u);
  EXPECT_TRUE(files[0][0] == files[1][0]) << "stems.csv differs between 1 and 2 threads";
  EXPECT_TRUE(files[0][1] == files[1][1]) << "sensors.csv differs between 1 and 2 threads";
  // The run pressed the stems: the top plate load cell reads a force.
  const std::vector<double> fz = read_csv(dir / "out1" / "sensors.csv").column("top_plate.fz");
  EXPECT_GT(fz.back(), 1.0);  // N
}

}  // namespace
}  // namespace stemsim::test
