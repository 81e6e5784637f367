// `stemsim sweep`: a grid of independent runs, one folder per combination, one table, resumed
// on a re-run; --list and --index for a scheduler's job array.
#include <gtest/gtest.h>

#include <sstream>

#include "regress_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace stemsim::test;

class Sweep : public ::testing::Test {
 protected:
  TempDir dir_{"sweep"};
  std::string grid() const {
    return " --grid materials.wheat.contact.steel.k=1.0e5,2.0e5,4.0e5"
           " --grid simulation.duration=0.002,0.004";
  }
  fs::path scenario() { return dir_.write("plate.yaml", tiny_plate("plate-sweep", "")); }
};

int lines_of(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

std::vector<std::string> run_lines(const std::string& output) {
  std::vector<std::string> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("sweep: ran ", 0) == 0) out.push_back(line);
  return out;
}

TEST_F(Sweep, ThreeByTwoGridGivesSixRunsAndOneTableAndResumes) {
  const fs::path sc = scenario();
  const fs::path out = dir_ / "grid";
  const CliResult first =
      run_stemsim("sweep " + sc.string() + grid() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(run_lines(first.output).size(), 6u) << first.output;
  int folders = 0;
  for (const auto& e : fs::directory_iterator(out)) folders += e.is_directory() ? 1 : 0;
  EXPECT_EQ(folders, 6);
  const fs::path one = out / "k=2.0e5_duration=0.004";
  EXPECT_TRUE(fs::exists(one / "summary.json")) << "folders are named by their values";
  const std::string table = read_text(out / "sweep.csv");
  EXPECT_EQ(lines_of(table), 7) << table;  // header + 6 rows
  EXPECT_EQ(table.rfind("index,folder,materials.wheat.contact.steel.k,simulation.duration,status,", 0), 0u)
      << table;
  EXPECT_NE(table.find("peak_force.top_plate"), std::string::npos);
  EXPECT_NE(table.find("\n3,k=2.0e5_duration=0.004,2.0e5,0.004,done,"), std::string::npos) << table;

  // A re-run after deleting one folder runs only that combination.
  fs::remove_all(one);
  const CliResult again =
      run_stemsim("sweep " + sc.string() + grid() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto ran = run_lines(again.output);
  ASSERT_EQ(ran.size(), 1u) << again.output;
  EXPECT_NE(ran[0].find("k=2.0e5_duration=0.004"), std::string::npos) << ran[0];
  EXPECT_EQ(read_text(out / "sweep.csv").size() > 0, true);
  EXPECT_EQ(lines_of(read_text(out / "sweep.csv")), 7);
}

TEST_F(Sweep, ListPrintsOneCombinationALineAndIndexRunsOnlyThatOne) {
  const fs::path sc = scenario();
  const CliResult list = run_stemsim("sweep " + sc.string() + grid() + " --list");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_EQ(lines_of(list.output), 6) << list.output;
  EXPECT_EQ(list.output.rfind("0 k=1.0e5_duration=0.002 ", 0), 0u) << list.output;
  const fs::path out = dir_ / "array";
  const CliResult task =
      run_stemsim("sweep " + sc.string() + grid() + " --out " + out.string() + " --index 4");
  ASSERT_EQ(task.exit_code, 0) << task.output;
  EXPECT_EQ(run_lines(task.output).size(), 1u) << task.output;
  EXPECT_TRUE(fs::exists(out / "k=4.0e5_duration=0.002" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "k=1.0e5_duration=0.002"));
  EXPECT_EQ(run_stemsim("sweep " + sc.string() + grid() + " --out " + out.string() + " --index 6")
                .exit_code,
            2);
}

TEST_F(Sweep, BadKeyOrValueIsExit2BeforeAnythingRuns) {
  const fs::path sc = scenario();
  const fs::path out = dir_ / "bad";
  const CliResult r = run_stemsim("sweep " + sc.string() +
                                  " --grid simulation.duration=0.002,-1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("simulation.duration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("combination 1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "duration=0.002"));
  EXPECT_EQ(run_stemsim("sweep " + sc.string() + " --grid simulation.duration --list").exit_code, 2);
}

}  // namespace
