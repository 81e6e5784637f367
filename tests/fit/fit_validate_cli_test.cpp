// `stemsim fit` through the built binary: --validate runs the fitted law in the shipped
// plate-press scenario (found above the program) against the measured curve; several samples
// give the table, the mean file and the distributions; bad CSVs exit 2 naming line or column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "cli_runner.hpp"
#include "independent_law.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim {
namespace {

using test::run_stemsim;
using ::testing::HasSubstr;

constexpr const char* kGeometry = " --kind plate --length 0.01 --diameter 0.0035 --wall 0.0005";

/// The percentage after "validation: RMS error ".
double validation_rms_percent(const std::string& output) {
  std::smatch m;
  const std::regex re("validation: RMS error ([0-9.eE+-]+) %");
  if (!std::regex_search(output, m, re)) return 1e9;
  return std::stod(m[1]);
}

TEST(FitValidate, FitThenValidateReproducesTheCurveWithinThreePercent) {
  test::TempDir dir;
  const auto csv = dir.write("stem.csv", test::plate_csv(test::plate_record(test::KnownLaw{}, {})));
  const auto out = dir / "params.yaml";
  const auto r = run_stemsim("fit " + csv.string() + kGeometry + " --out " + out.string() +
                             " --validate --tolerance 0.03");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double rms = validation_rms_percent(r.output);
  EXPECT_LT(rms, 3.0) << r.output;
  // 1 % noise on the measured force: the simulation cannot be closer than that.
  EXPECT_GT(rms, 0.8) << r.output;
  EXPECT_THAT(r.output, HasSubstr(": PASS"));
  EXPECT_THAT(r.output, HasSubstr("branch 2 unloading: R^2 = 0.99"));
  EXPECT_THAT(r.output, HasSubstr("stems.0.length=0.01"));
  EXPECT_THAT(r.output, HasSubstr("rerun: stemsim run "));
  const std::string svg = test::read_text(dir / "params.validate.svg");
  EXPECT_THAT(svg, HasSubstr("simulated"));
  EXPECT_TRUE(std::filesystem::exists(dir / "params.validate" / "stroke.csv"));
}

TEST(FitValidate, ExitsOneAboveTheTolerance) {
  test::TempDir dir;
  const auto csv = dir.write("stem.csv", test::plate_csv(test::plate_record(test::KnownLaw{}, {})));
  // The 1 % noise alone exceeds a tolerance of 0.2 % (a faster plate: a shorter run).
  const auto r =
      run_stemsim("fit " + csv.string() + kGeometry + " --out " + (dir / "p.yaml").string() +
                  " --validate --tolerance 0.002 --plate-speed 0.02");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(": FAIL"));
}

TEST(FitValidate, MissingScenarioExitsTwo) {
  test::TempDir dir;
  const auto csv = dir.write("stem.csv", test::plate_csv(test::plate_record(test::KnownLaw{}, {})));
  const auto r =
      run_stemsim("fit " + csv.string() + kGeometry + " --out " + (dir / "p.yaml").string() +
                  " --validate --scenario " + (dir / "none.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key '--scenario'"));
}

TEST(FitValidate, ASampleThickerThanTheScenarioStemIsSimulatedWithItsDiameter) {
  // D = 4 mm against the scenario's 3.5 mm: the plate starts 0.5 mm higher.
  test::TempDir dir;
  const auto csv = dir.write("stem.csv", test::plate_csv(test::plate_record(test::KnownLaw{}, {})));
  const auto r = run_stemsim("fit " + csv.string() +
                             " --kind plate --length 0.01 --diameter 0.004 --wall 0.0005 --out " +
                             (dir / "p.yaml").string() + " --validate --plate-speed 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(validation_rms_percent(r.output), 3.0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("stems.0.outer_diameter=0.004"));
  EXPECT_THAT(test::read_text(dir / "p.validate" / "stroke.csv"), HasSubstr("\n0,0.0005\n"));
}

TEST(FitValidate, APlaceholderTouchAboveTheStemDiameterExitsTwo) {
  // Without --diameter, d_touch = twice the largest deformation: 3.6 mm > the stem's 3.5 mm.
  test::TempDir dir;
  std::string text = "Extension (mm),Load (N)\n";
  for (int i = 0; i <= 360; ++i) text += fmt::format("{},{}\n", 0.01 * i, 0.05 * i);
  const auto csv = dir.write("deep.csv", text);
  const auto r = run_stemsim("fit " + csv.string() + " --kind plate --length 0.01 --out " +
                             (dir / "p.yaml").string() + " --validate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("key '--validate': expected a fitted d_touch <= the simulated "
                                  "stem's outer diameter D = 0.0035 m"));
}

TEST(FitSamplesCli, TableMeanFileAndDistributions) {
  test::TempDir dir;
  std::string files;
  for (int i = 0; i < 3; ++i) {
    test::KnownLaw k;
    k.k_e *= 1.0 + 0.1 * (i - 1);
    test::PlateTestPlan plan;
    plan.seed = 77 + std::uint64_t(i);
    files +=
        " " +
        dir.write(fmt::format("s{}.csv", i), test::plate_csv(test::plate_record(k, plan))).string();
  }
  const auto out = dir / "fit" / "params.yaml";
  const auto r =
      run_stemsim("fit" + files + kGeometry + " --out " + out.string() + " --distributions");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 samples, parameters per contact:"));
  EXPECT_THAT(r.output, HasSubstr("\ns0 "));
  EXPECT_THAT(r.output, HasSubstr("\nmean "));
  EXPECT_THAT(r.output, HasSubstr("correlation of the fitted parameters"));
  const std::string mean = test::read_text(out);
  EXPECT_THAT(mean, HasSubstr("the MEAN of 3 samples"));
  EXPECT_THAT(mean, HasSubstr("\nmodel: plastic\n"));
  EXPECT_TRUE(std::filesystem::exists(dir / "fit" / "params.s1.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "fit" / "params.s1.svg"));
  const std::string dist = test::read_text(dir / "fit" / "params.distributions.yaml");
  EXPECT_THAT(dist, HasSubstr("k_e: {dist: "));
  EXPECT_THAT(dist, HasSubstr("lambda_p: {dist: "));
  // The distributions file is a params file: a scenario names it and every stem draws its own
  // law from it (tests/plastic/sampled_law_test.cpp checks the draws).
  const auto scenario = dir.write("fit/sampled.yaml", R"(name: sampled
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    contact:
      wheat: {params: params.distributions.yaml}
stems:
  - material: wheat
    count: 20
    length: 0.01
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 2
    placement: {type: fill, region: {box: [[0, 0, 0], [0.05, 0.05, 0.05]]}, orientation: random}
simulation:
  duration: 0.0001
  time_step: auto
output:
  vtk: false
)");
  const auto run = run_stemsim("run " + scenario.string() + " --quiet --out " + (dir / "run").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

struct BadCsv {
  const char* name;
  const char* text;
  const char* message;  // the part of the message naming the line and column
};

class FitBadCsv : public ::testing::TestWithParam<BadCsv> {};

TEST_P(FitBadCsv, ExitsTwoNamingLineOrColumn) {
  test::TempDir dir;
  const auto csv = dir.write("bad.csv", GetParam().text);
  const auto r = run_stemsim("fit " + csv.string() + " --kind plate --length 0.01 --out " +
                             (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(csv.string() + GetParam().message)) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.yaml"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, FitBadCsv,
    ::testing::Values(
        BadCsv{"NoHeader", "0,0,0\n1,0.1,1\n2,0.2,2\n3,0.3,3\n4,0.4,4\n5,0.5,5\n",
               ":1: key 'header': expected a header row"},
        BadCsv{"MissingForce", "Time (s),Extension (mm)\n0,0\n1,0.1\n2,0.2\n3,0.3\n4,0.4\n5,0.5\n",
               ":1: key 'force': expected a force column"},
        BadCsv{"NonNumeric",
               "Time (s),Extension (mm),Load (N)\n0,0,0\n1,0.1,1\n2,abc,2\n3,0.3,3\n4,0.4,4\n",
               ":4: key 'Extension (mm)': expected a finite number in column 2, got 'abc'"},
        BadCsv{"SinglePoint", "Time (s),Extension (mm),Load (N)\n0,0.1,1\n",
               ":2: key 'rows': expected at least 5 data rows after the header, got 1"},
        BadCsv{"NeverIncreasing",
               "Time (s),Extension (mm),Load (N)\n0,0.5,5\n1,0.4,4\n2,0.3,3\n3,0.2,2\n4,0.1,1\n"
               "5,0,0\n",
               ":7: key 'Extension (mm)': expected at least 5 rows whose displacement grows past "
               "every earlier value"},
        BadCsv{"Constant",
               "Time (s),Extension (mm),Load (N)\n0,0.5,5\n1,0.5,4\n2,0.5,3\n3,0.5,2\n4,0.5,1\n",
               ":6: key 'Extension (mm)': expected at least 5 rows whose displacement grows"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace stemsim
