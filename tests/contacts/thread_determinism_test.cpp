// Determinism across thread counts (style.md: determinism tests): the same pressing run
// (two crossed layers, 2240 segments, so every parallel loop of the step really runs on
// several threads) with --threads 1 and --threads 2 gives bit-identical stems.csv and
// sensors.csv, and the same energy figures in summary.json (sums over segments and contacts
// are taken in a fixed order, not as per-thread partial sums), with the auto and the adaptive
// step.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace stemsim::test {
namespace {

class ThreadDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(ThreadDeterminism, OneAndTwoThreadsGiveBitIdenticalOutputs) {
  TempDir dir("determinism");
  const std::string scenario = (data_dir() / "press-bed.yaml").string();
  // About 150 steps (5 under the sanitizers), a record every 30 (every step under the sanitizers): per-thread
  // partial sums of the energies part from the one-thread sums after ~100 steps here.
  const std::string duration = kSanitized ? "1e-05" : "0.0003";
  const std::string every = kSanitized ? "2e-06" : "6e-05";
  std::string files[2][3];
  for (int threads = 1; threads <= 2; ++threads) {
    const std::string out = (dir / ("out" + std::to_string(threads))).string();
    const CliResult r = run_stemsim_args(
        {"run", scenario, "--out", out, "--threads", std::to_string(threads), "--quiet", "--set",
         "simulation.duration=" + duration, "--set", "output.every=" + every, "--set",
         "simulation.global_damping=5", "--set", std::string("simulation.time_step=") + GetParam()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files[threads - 1][0] = read_text(dir / ("out" + std::to_string(threads)) / "stems.csv");
    files[threads - 1][1] = read_text(dir / ("out" + std::to_string(threads)) / "sensors.csv");
    // The "energy" object of summary.json (timings and the thread count differ, of course).
    const std::string summary = read_text(dir / ("out" + std::to_string(threads)) / "summary.json");
    const auto begin = summary.find("\"energy\"");
    ASSERT_NE(begin, std::string::npos) << summary;
    files[threads - 1][2] = summary.substr(begin, summary.find('}', summary.find('}', begin) + 1) - begin);
  }
  ASSERT_FALSE(files[0][0].empty());
  ASSERT_GE(read_csv(dir / "out1" / "sensors.csv").rows.size(), 5u);
  EXPECT_TRUE(files[0][0] == files[1][0]) << "stems.csv differs between 1 and 2 threads";
  EXPECT_TRUE(files[0][1] == files[1][1]) << "sensors.csv differs between 1 and 2 threads";
  EXPECT_EQ(files[0][2], files[1][2]) << "summary.json energies differ between 1 and 2 threads";
  EXPECT_NE(files[0][2].find("\"damping\""), std::string::npos) << files[0][2];
  // The run pressed the stems: the top plate load cell reads a force.
  const std::vector<double> fz = read_csv(dir / "out1" / "sensors.csv").column("top_plate.fz");
  EXPECT_GT(fz.back(), 1.0);  // N
}

// The fixed step and the adaptive one (its per-segment stiffness sums are gathered in a
// fixed order and its step is a maximum over segments: the same steps for any thread count).
INSTANTIATE_TEST_SUITE_P(TimeStep, ThreadDeterminism, ::testing::Values("auto", "adaptive"));

}  // namespace
}  // namespace stemsim::test
