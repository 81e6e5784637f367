// `stemsim regress` as a CI runs it (interface.md "Regression, sweeps, reports"): exit codes,
// the table, JUnit XML read back with a real XML parser, --update, golden curves, --jobs.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "regress_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace stemsim::test;

class Regress : public ::testing::Test {
 protected:
  TempDir dir_{"regress"};
  CliResult regress(const std::string& args) {
    return run_stemsim("regress " + args + " --quiet --out " + (dir_ / "out").string());
  }
};

const char* kPassing = "expect:\n  - {metric: peak_force.top_plate, value: 40, rel_tol: 0.05}\n";
const char* kFailing = "expect:\n  - {metric: peak_force.top_plate, value: 80, rel_tol: 0.05}\n";

TEST_F(Regress, PassingExpectationExits0AndFailingExits1NamingTheMetric) {
  const fs::path ok = dir_.write("ok/plate.yaml", tiny_plate("plate-ok", kPassing));
  const CliResult pass = regress(ok.string());
  EXPECT_EQ(pass.exit_code, 0) << pass.output;
  // The table: scenario, metric, expected, got, tolerance, pass.
  EXPECT_NE(pass.output.find("scenario"), std::string::npos) << pass.output;
  EXPECT_NE(pass.output.find("tolerance"), std::string::npos) << pass.output;
  EXPECT_NE(pass.output.find("plate-ok"), std::string::npos) << pass.output;
  EXPECT_NE(pass.output.find("PASS"), std::string::npos) << pass.output;

  const fs::path bad = dir_.write("bad/plate.yaml", tiny_plate("plate-bad", kFailing));
  const CliResult fail = regress(bad.string());
  EXPECT_EQ(fail.exit_code, 1) << fail.output;
  EXPECT_NE(fail.output.find("FAIL plate-bad: peak_force.top_plate: expected 80"),
            std::string::npos)
      << fail.output;
}

TEST_F(Regress, RangeExpectationPassesInsideAndFailsOutside) {
  const fs::path f = dir_.write(
      "range.yaml",
      tiny_plate("plate-range", "expect:\n  - {metric: peak_force.top_plate, min: 30, max: 50}\n"
                                "  - {metric: energy.balance_error, max: 1.0e-9}\n"));
  const CliResult r = regress(f.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("[30, 50]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FAIL plate-range: energy.balance_error: expected in [-inf, 1e-09]"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("FAIL plate-range: peak_force"), std::string::npos) << r.output;
}

TEST_F(Regress, MissingMetricOrColumnIsExit2NamingIt) {
  const fs::path m = dir_.write(
      "metric.yaml", tiny_plate("plate-metric", "expect:\n  - {metric: peak_force.no_such_link, "
                                                "value: 1, rel_tol: 0.1}\n"));
  const CliResult a = regress(m.string());
  EXPECT_EQ(a.exit_code, 2) << a.output;
  EXPECT_NE(a.output.find("peak_force.no_such_link"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("metric.yaml:"), std::string::npos) << a.output;
  EXPECT_EQ(a.output.find("PASS"), std::string::npos) << a.output;

  dir_.write("ref.csv", "time,top_plate.fz\n0,0\n0.002,1\n");
  const fs::path c = dir_.write(
      "column.yaml", tiny_plate("plate-column", "expect:\n  - {curve: top_plate.fq, x: time, "
                                                "reference: ref.csv, rms_tol: 0.01}\n"));
  const CliResult b = regress(c.string());
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("'top_plate.fq' (no such column)"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("expect.0.curve"), std::string::npos) << b.output;

  // A bad expect entry is refused before anything runs, naming the file, line and key.
  const std::string key_text =
      tiny_plate("plate-key", "expect:\n  - {metric: steps, value: 1, rel_tl: 0.1}\n");
  const fs::path k = dir_.write("key.yaml", key_text);
  const CliResult d = regress(k.string());
  EXPECT_EQ(d.exit_code, 2) << d.output;
  const auto line = std::count(key_text.begin(), key_text.end(), '\n');  // the last line
  EXPECT_NE(d.output.find("key.yaml:" + std::to_string(line)), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("rel_tl"), std::string::npos) << d.output;
}

TEST_F(Regress, JUnitXmlParsesAndItsCountsMatch) {
  dir_.write("suite/a.yaml",
             tiny_plate("plate-a", "expect:\n  - {metric: peak_force.top_plate, value: 40, rel_tol: 0.05}\n"
                                   "  - {metric: steps, min: 1}\n"));
  dir_.write("suite/b.yaml", tiny_cantilever("cantilever-b",
                                             "expect:\n  - {metric: probes.tip.dz, value: 1.0, abs_tol: 1e-6}\n"
                                             "  - {metric: steps, value: 1, rel_tol: 0.01}\n"
                                             "  - {metric: segments, value: 4, abs_tol: 0}\n"));
  dir_.write("suite/params.yaml", "model: linear\nk: 1.0\n");  // not a scenario: skipped
  const fs::path junit = dir_ / "ci" / "junit.xml";
  const CliResult r = regress((dir_ / "suite").string() + " --junit " + junit.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  // 2 suites, 5 testcases, 2 failures (cantilever tip and steps), 0 errors.
  const CliResult check = run_script("check_junit.py", junit.string() + " 2 5 2 0");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("cantilever-b / probes.tip.dz"), std::string::npos) << check.output;
}

TEST_F(Regress, UpdateRewritesValuesInPlaceAndASecondRegressPasses) {
  const std::string text = tiny_plate(
      "plate-update",
      "expect:   # checked by regress\n"
      "  # the plate force\n"
      "  - {metric: peak_force.top_plate, value: 80, rel_tol: 0.001}   # N\n"
      "  - metric: steps\n"
      "    value: 1   # a count\n"
      "    abs_tol: 0\n"
      "  - {metric: peak_force.top_plate, min: 0}\n"
      "  - {curve: top_plate.fz, x: time, reference: golden/plate.csv, rms_tol: 0.01, max_tol: 0.03}\n");
  const fs::path f = dir_.write("update.yaml", text);
  ASSERT_EQ(regress(f.string()).exit_code, 2);  // the reference does not exist yet
  const CliResult up = regress(f.string() + " --update");
  EXPECT_EQ(up.exit_code, 0) << up.output;
  EXPECT_NE(up.output.find("peak_force.top_plate: 80 -> 40.9"), std::string::npos) << up.output;
  EXPECT_NE(up.output.find("steps: 1 -> "), std::string::npos) << up.output;
  EXPECT_NE(up.output.find("reference plate.csv"), std::string::npos) << up.output;
  const std::string edited = read_text(f);
  EXPECT_NE(edited, text);
  // Everything but the two values is as written: comments, order, flow and block style.
  for (const char* kept : {"expect:   # checked by regress\n", "  # the plate force\n",
                           ", rel_tol: 0.001}   # N\n", "  - metric: steps\n", "   # a count\n",
                           "    abs_tol: 0\n", "  - {metric: peak_force.top_plate, min: 0}\n"}) {
    EXPECT_NE(edited.find(kept), std::string::npos) << kept << "\n" << edited;
  }
  EXPECT_EQ(edited.substr(0, text.find("expect:")), text.substr(0, text.find("expect:")));
  EXPECT_TRUE(fs::exists(dir_ / "golden" / "plate.csv"));
  const CliResult again = regress(f.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

// The golden curve written by --update, then scaled: 5 % off fails, 0.1 % off passes.
TEST_F(Regress, GoldenCurveShiftedBy5PercentFailsAndBy0_1PercentPasses) {
  const fs::path f = dir_.write(
      "golden.yaml",
      tiny_plate("plate-golden", "expect:\n  - {curve: top_plate.fz, x: time, reference: ref.csv, "
                                 "rms_tol: 0.01, max_tol: 0.03}\n"));
  ASSERT_EQ(regress(f.string() + " --update").exit_code, 0);
  const std::string ref = read_text(dir_ / "ref.csv");
  auto scaled = [&](double factor) {
    std::istringstream in(ref);
    std::string line, out;
    std::getline(in, line);
    out = line + "\n";
    while (std::getline(in, line)) {
      const auto comma = line.find(',');
      out += line.substr(0, comma) + "," +
             std::to_string(factor * std::stod(line.substr(comma + 1))) + "\n";
    }
    return out;
  };
  write_text(dir_ / "ref.csv", scaled(1.05));
  const CliResult off = regress(f.string());
  EXPECT_EQ(off.exit_code, 1) << off.output;
  EXPECT_NE(off.output.find("FAIL plate-golden: top_plate.fz vs time"), std::string::npos)
      << off.output;
  write_text(dir_ / "ref.csv", scaled(1.001));
  const CliResult near = regress(f.string());
  EXPECT_EQ(near.exit_code, 0) << near.output;
}

std::map<std::string, std::string> files_below(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    out[fs::relative(e.path(), root).string()] = read_text(e.path());
  }
  return out;
}

// summary.json without what depends on the machine's load: wall times and thread counts.
nlohmann::json without_timing(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (const char* k : {"wall_time", "stage_time", "segment_steps_per_second", "threads"}) j.erase(k);
  return j;
}

TEST_F(Regress, JobsTwoGivesTheVerdictsAndFilesOfJobsOne) {
  dir_.write("s/a.yaml", tiny_plate("plate-a", kPassing));
  dir_.write("s/b.yaml", tiny_plate("plate-b", kFailing));
  dir_.write("s/c.yaml", tiny_cantilever("cantilever-c", "expect:\n  - {metric: steps, min: 1}\n"));
  const std::string s = (dir_ / "s").string();
  const CliResult one = run_stemsim("regress " + s + " --jobs 1 --quiet --out " +
                                    (dir_ / "j1").string() + " --junit " + (dir_ / "j1.xml").string());
  const CliResult two = run_stemsim("regress " + s + " --jobs 2 --quiet --out " +
                                    (dir_ / "j2").string() + " --junit " + (dir_ / "j2.xml").string());
  EXPECT_EQ(one.exit_code, 1) << one.output;
  EXPECT_EQ(two.exit_code, one.exit_code) << two.output;
  EXPECT_EQ(two.output, one.output);  // the table and the verdicts
  const auto a = files_below(dir_ / "j1"), b = files_below(dir_ / "j2");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    if (fs::path(name).filename() == "summary.json") {
      EXPECT_EQ(without_timing(text), without_timing(b.at(name))) << name;
    } else {
      EXPECT_EQ(text, b.at(name)) << name;
    }
  }
  EXPECT_TRUE(a.count("a/sensors.csv")) << "outputs per scenario in out/<name>/";
}

}  // namespace
