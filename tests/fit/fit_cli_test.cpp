// `stemsim fit` through the built binary: outputs, printed fit quality, and exit code 2 with
// a message naming file, line and column for a bad CSV.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "synthetic_test_data.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim {
namespace {

using ::testing::HasSubstr;

using test::run_stemsim;

TEST(FitCli, WritesParamsAndPlot) {
  test::TempDir dir;
  const auto csv =
      dir.write("stem.csv", test::synthetic_csv(test::synthetic_rows(test::wheat_steel_cycles())));
  const auto out = dir.path() / "out" / "params.yaml";
  const auto r = run_stemsim("fit " + csv.string() +
                             " --kind plate --length 0.01 --diameter 0.0035 --wall 0.0005 --out " +
                             out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("virgin curve:   R^2 = 0.99"));
  EXPECT_THAT(r.output, HasSubstr("whole history:  R^2 = 0.99"));
  EXPECT_THAT(r.output, HasSubstr("RMSE = "));
  const std::string yaml = test::read_text(out);
  EXPECT_THAT(yaml, HasSubstr("model: plastic"));
  EXPECT_THAT(yaml, HasSubstr("stem.csv"));
  const std::string svg = test::read_text(dir.path() / "out" / "params.svg");
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("gap reduction (mm)"));
  EXPECT_THAT(svg, HasSubstr("measured"));
}

TEST(FitCli, BadCsvExitsTwoNamingFileLineColumn) {
  test::TempDir dir;
  const auto csv = dir.write("bad.csv",
                             "Time (s),Extension (mm),Load (N)\n0,0,0\n1,0.1,1\n2,0.2,2\n"
                             "3,0.3,x3\n4,0.4,4\n5,0.5,5\n");
  const auto r = run_stemsim("fit " + csv.string() + " --kind plate --length 0.01 --out " +
                             (dir.path() / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(csv.string() + ":5: key 'Load (N)': expected a finite number "
                                                 "in column 3, got 'x3'"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "p.yaml"));
}

TEST(FitCli, MissingColumnAndBadOptionsExitTwo) {
  test::TempDir dir;
  const auto csv = dir.write("nocol.csv", "Time (s),Strain (%)\n0,0\n1,1\n2,2\n3,3\n4,4\n");
  const auto r = run_stemsim("fit " + csv.string() + " --kind plate --length 0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(csv.string() + ":1: key 'displacement'"));
  EXPECT_EQ(run_stemsim("fit " + csv.string() + " --kind sideways --length 0.01").exit_code, 2);
  // --length is required.
  EXPECT_EQ(run_stemsim("fit " + csv.string() + " --kind plate").exit_code, 2);
  const auto wall = run_stemsim("fit " + csv.string() +
                                " --kind plate --length 0.01 --diameter 0.003 --wall 0.002");
  EXPECT_EQ(wall.exit_code, 2);
  EXPECT_THAT(wall.output, HasSubstr("key '--wall'"));
}

}  // namespace
}  // namespace stemsim
