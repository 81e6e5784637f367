// The command line as a user meets it (interface.md): exit codes, messages, outputs, and
// bit-identical results for identical scenarios and seeds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "repo_paths.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace {

namespace fs = std::filesystem;

using stemsim::test::CliResult;
using stemsim::test::read_text;
using stemsim::test::run_stemsim;

class Cli : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    return dir_.write(name, text);
  }
  stemsim::test::TempDir dir_{"cli"};
};

// A bed of short stems with distributed diameters falling onto each other (stem-stem contact
// with the plastic law), no machine.
const char* kFallingBed = R"(name: falling-bed
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      wheat:
        model: plastic
        loading: {curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}}
        plasticity: {elastic_limit: 6.0e-5, lambda_p: 0.6, unload_exponent: 2.0}
        damping: {restitution: 0.5}
    friction: {wheat: 0.23}
stems:
  - material: wheat
    count: 12
    length: {dist: uniform, min: 0.012, max: 0.018}
    outer_diameter: {dist: normal, mean: 0.0035, sd: 0.0003, min: 0.0028, max: 0.0042}
    wall_thickness: 0.0005
    segments: 4
    placement: {type: fill, region: {box: [[0, 0, 0], [0.03, 0.03, 0.025]]}, orientation: random}
    initial_velocity: [0, 0, -0.5]
simulation:
  duration: 0.004
  time_step: auto
  mass_scaling: 10
  seed: 7
output:
  every: 0.001
  vtk: false
)";

TEST_F(Cli, VersionPrintsTheVersion) {
  const CliResult r = run_stemsim("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("stemsim 0."), std::string::npos) << r.output;
}

TEST_F(Cli, SameScenarioAndSeedGiveBitIdenticalStemsCsv) {
  const fs::path sc = write("bed.yaml", kFallingBed);
  const fs::path a = dir_ / "a", b = dir_ / "b", c = dir_ / "c", t2 = dir_ / "t2";
  // No subcommand.
  ASSERT_EQ(run_stemsim(sc.string() + " --quiet --out " + a.string()).exit_code, 2);
  ASSERT_EQ(
      run_stemsim("run " + sc.string() + " --quiet --threads 1 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(
      run_stemsim("run " + sc.string() + " --quiet --threads 1 --out " + b.string()).exit_code, 0);
  ASSERT_EQ(
      run_stemsim("run " + sc.string() + " --quiet --threads 2 --out " + t2.string()).exit_code, 0);
  ASSERT_EQ(run_stemsim("run " + sc.string() +
                        " --quiet --threads 1 --set simulation.seed=8 --out " + c.string())
                .exit_code,
            0);
  const std::string first = read_text(a / "stems.csv");
  ASSERT_GT(first.size(), 100u);
  EXPECT_EQ(first, read_text(b / "stems.csv"));
  EXPECT_EQ(first, read_text(t2 / "stems.csv"));  // and across thread counts
  EXPECT_NE(first, read_text(c / "stems.csv"));   // another seed draws other stems
}

TEST_F(Cli, RunWritesSummaryWithEnergyBalanceAndStageTimes) {
  const fs::path sc = write("bed.yaml", kFallingBed);
  const fs::path out = dir_ / "out";
  const CliResult r = run_stemsim("run " + sc.string() + " --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary["scenario"], "falling-bed");
  EXPECT_GT(summary["steps"].get<double>(), 0);
  EXPECT_LE(summary["time_step"].get<double>(), summary["time_step_limit"].get<double>());
  // The stems collided: energy went into damping, and the balance closes.
  EXPECT_GT(summary["energy"]["dissipated"]["damping"].get<double>(), 0.0);
  EXPECT_LT(summary["energy"]["balance_error"].get<double>(), 1e-2);
  for (const char* stage : {"broadphase", "narrowphase", "joints", "integrate", "output"}) {
    EXPECT_TRUE(summary["stage_time"].contains(stage)) << stage;
  }
  EXPECT_TRUE(fs::exists(out / "stems.csv"));
}

/// The falling bed widened to 2100 free-falling segments (no contacts), run for a few steps: a
/// model big enough for all threads.
std::string large_falling_bed() {
  std::string big = kFallingBed;
  big.replace(big.find("count: 12"), 9, "count: 525");
  big.replace(big.find("[[0, 0, 0], [0.03, 0.03, 0.025]]"), 32, "[[0, 0, 0], [0.5, 0.5, 0.5]]");
  big.replace(big.find("duration: 0.004"), 15, "duration: 0.000005");
  return big;
}

// issue 13: without --threads a small model runs on one thread (its loops are serial below
// 2048 segments, a fork/join only costs), a model of 2048 segments or more on all threads
// OpenMP allows (OMP_NUM_THREADS); --threads forces the count. The choice is reported.
TEST_F(Cli, ThreadCountIsChosenForTheModelUnlessForced) {
  const fs::path small = write("bed.yaml", kFallingBed);
  auto summary_of = [&](const char* omp_num_threads, const fs::path& sc, const std::string& name,
                        const std::string& extra) {
    const fs::path out = dir_ / name;
    setenv("OMP_NUM_THREADS", omp_num_threads, 1);  // the child inherits it
    const CliResult r = run_stemsim("run " + sc.string() + " --quiet --out " + out.string() + extra);
    unsetenv("OMP_NUM_THREADS");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return nlohmann::json::parse(read_text(out / "summary.json"));
  };
  const auto automatic = summary_of("2", small, "auto", "");
  EXPECT_EQ(automatic["threads"], 1);
  EXPECT_NE(automatic["extra"]["thread_choice"].get<std::string>().find("automatic: 48 segments"),
            std::string::npos);
  const auto forced = summary_of("2", small, "forced", " --threads 2");
  EXPECT_EQ(forced["threads"], 2);
  EXPECT_EQ(forced["extra"]["thread_choice"], "--threads");
  // 2100 free-falling segments, no contacts: all threads OpenMP allows.
  const fs::path large = write("big.yaml", large_falling_bed());
  EXPECT_EQ(summary_of("2", large, "big2", "")["threads"], 2);
  EXPECT_EQ(summary_of("1", large, "big1", "")["threads"], 1);
}

// A run uses at most 254 threads (the contact stage tags each force list with its thread in a
// byte): more is refused when the option is read, exit 2 naming --threads, before any output;
// OMP_NUM_THREADS above it is capped, and the choice says so.
TEST_F(Cli, MoreThreadsThanARunCanUseAreRefusedOrCapped) {
  const fs::path small = write("bed.yaml", kFallingBed);
  const fs::path out = dir_ / "too-many";
  const CliResult r = run_stemsim("run " + small.string() + " --quiet --threads 300 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE((r.output + r.err).find("--threads"), std::string::npos) << r.output << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const fs::path large = write("big.yaml", large_falling_bed());
  const fs::path capped = dir_ / "capped";
  setenv("OMP_NUM_THREADS", "300", 1);  // the child inherits it
  const CliResult c = run_stemsim("run " + large.string() + " --quiet --out " + capped.string());
  unsetenv("OMP_NUM_THREADS");
  ASSERT_EQ(c.exit_code, 0) << c.output << c.err;
  const auto summary = nlohmann::json::parse(read_text(capped / "summary.json"));
  EXPECT_EQ(summary["threads"], 254);
  EXPECT_NE(summary["extra"]["thread_choice"].get<std::string>().find("254 of 300"), std::string::npos)
      << summary["extra"]["thread_choice"];
}

TEST_F(Cli, MalformedYamlNamesFileAndLineWithExitCode2) {
  const fs::path sc = write("broken.yaml", "name: x\nstems: [\n  {material: a\n");
  const CliResult r = run_stemsim("check " + sc.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("broken.yaml:"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownKeyNamesFileLineAndKey) {
  std::string text = kFallingBed;
  text.replace(text.find("  seed: 7"), 9, "  seeed: 7");
  const fs::path sc = write("typo.yaml", text);
  const CliResult r = run_stemsim("run " + sc.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("typo.yaml:28"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("simulation.seeed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));  // nothing written on bad input
}

TEST_F(Cli, TimeStepAboveStableLimitIsRefusedWithTheLimit) {
  const fs::path sc = write("bed.yaml", kFallingBed);
  const CliResult r = run_stemsim("check " + sc.string() + " --set simulation.time_step=1e-3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("simulation.time_step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stable limit"), std::string::npos) << r.output;
}

TEST_F(Cli, RegressFailsWhenAnExpectationFails) {
  std::string text = kFallingBed;
  text += "expect:\n  - {metric: steps, value: 1, rel_tol: 0.01}\n";
  const fs::path sc = write("expect.yaml", text);
  const CliResult r = run_stemsim("regress " + sc.string() + " --out " + (dir_ / "r").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL falling-bed: steps"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// Every scenario the project ships (machines/**/*.yaml and bench/*.yaml with a top-level
// `stems:` key; the other YAML files there are contact-law parameter files) is accepted by
// `stemsim check`: a renamed key or a moved file in one of them fails here, not for a user.
TEST(ShippedScenarios, EveryOneIsAcceptedByCheck) {
  int checked = 0;
  for (const char* folder : {"machines", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(stemsim::test::source_dir() / folder)) {
      if (entry.path().extension() != ".yaml") continue;
      if (read_text(entry.path()).find("\nstems:") == std::string::npos) continue;
      SCOPED_TRACE(entry.path().string());
      const CliResult r = run_stemsim("check " + entry.path().string());
      EXPECT_EQ(r.exit_code, 0) << r.output;
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);  // the plate press's three, beams, bend, bulk box, baler x2, bench x2
}

}  // namespace
