// Phases (README "Phases"): a settle phase ends by the energy criterion kinetic < fraction x
// elastic before its max_time, or at max_time with a warning in the log and summary.json;
// motions are idle while settling and run from the compression's start; a run whose
// kinetic/elastic ratio exceeds the stated bound while the machine moves warns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bulk_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {
namespace {

using ::testing::HasSubstr;

struct RunResult {
  CliResult cli;
  nlohmann::json summary;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> header;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

RunResult run(const TempDir& dir, const std::string& text) {
  const auto file = dir.write("bulk.yaml", text);
  RunResult r;
  r.cli = run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"});
  std::ifstream in(dir / "out" / "summary.json");
  if (in) r.summary = nlohmann::json::parse(in);
  std::ifstream csv(dir / "out" / "sensors.csv");
  std::string line;
  if (std::getline(csv, line)) r.header = split(line);
  while (std::getline(csv, line)) {
    std::vector<double> row;
    for (const std::string& cell : split(line)) row.push_back(std::stod(cell));
    r.rows.push_back(row);
  }
  return r;
}

int column(const RunResult& r, const std::string& name) {
  for (std::size_t k = 0; k < r.header.size(); ++k)
    if (r.header[k] == name) return static_cast<int>(k);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

constexpr double kBound = 0.02;  // kinetic / elastic at which the settle ends

BulkBed settling_bed(double max_time) {
  BulkBed b;
  b.phases = fmt::format(
      "  - {{name: settle, until: {{kinetic_to_elastic: {}, max_time: {}}}, global_damping: 40}}\n"
      "  - {{name: compress, duration: 0.01}}\n",
      kBound, max_time);
  return b;
}

TEST(Phases, SettleEndsByTheEnergyCriterion) {
  TempDir dir("bulk-settle");
  const RunResult r = run(dir, bulk_scenario(settling_bed(0.5)));
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output << r.cli.err;
  const auto& settle = r.summary.at("phases").at(0);
  EXPECT_EQ(settle.at("name"), "settle");
  EXPECT_EQ(settle.at("ended_by"), "kinetic_to_elastic");
  EXPECT_LT(settle.at("end").get<double>(), 0.5);
  EXPECT_LT(settle.at("kinetic_to_elastic").get<double>(), kBound);
  // Independently of the phase record: the last record of the settle (phase column 0, the
  // phase's end is recorded) shows the ratio below the bound.
  const int phase = column(r, "phase"), ratio = column(r, "kinetic_to_elastic");
  const int position = column(r, "plate.position");
  double last_settle_ratio = INFINITY;
  for (const auto& row : r.rows) {
    if (row[phase] == 0) {
      last_settle_ratio = row[ratio];
      EXPECT_EQ(row[position], 0.0) << "the plate moved while settling";
    }
  }
  EXPECT_LT(last_settle_ratio, kBound);
  // The compression moves the plate at the ramp speed from the phase start.
  const double start = settle.at("end").get<double>();
  const auto& last = r.rows.back();
  EXPECT_NEAR(last[position], -0.05 * (last[0] - start), 1e-9);
  EXPECT_FALSE(r.summary.at("extra").contains("warnings")) << r.summary.dump(2);
}

TEST(Phases, MaxTimeEndsTheSettleWithAWarning) {
  TempDir dir("bulk-maxtime");
  const RunResult r = run(dir, bulk_scenario(settling_bed(0.002)));
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output << r.cli.err;
  const auto& settle = r.summary.at("phases").at(0);
  EXPECT_EQ(settle.at("ended_by"), "max_time");
  EXPECT_NEAR(settle.at("end").get<double>(), 0.002, 1e-4);
  EXPECT_THAT(r.cli.err, HasSubstr("phase 'settle'"));
  EXPECT_THAT(r.cli.err, HasSubstr("reached max_time"));
  EXPECT_THAT(r.summary.at("extra").at("warnings").dump(), HasSubstr("reached max_time"));
}

TEST(Phases, HoldKeepsThePlateWhereTheCompressionLeftIt) {
  TempDir dir("bulk-hold");
  BulkBed b;
  b.phases =
      "  - {name: compress, duration: 0.004}\n"
      "  - {name: hold, duration: 0.003, motions: hold}\n";
  const RunResult r = run(dir, bulk_scenario(b));
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output << r.cli.err;
  const int position = column(r, "plate.position");
  const double end = r.summary.at("phases").at(0).at("end").get<double>();
  for (const auto& row : r.rows) {
    const double expected = -0.05 * std::min(row[0], end);
    EXPECT_NEAR(row[position], expected, 1e-12) << "t = " << row[0];
  }
  EXPECT_NEAR(r.summary.at("simulated_time").get<double>(), 0.007, 1e-4);
}

TEST(QuasiStatic, AFastPlateAtHighMassScalingWarns) {
  TempDir dir("bulk-fast");
  BulkBed b;
  // The plate moves at 1 m/s (1 cm, not down to the bed) over a bed 1e5 times heavier than
  // straw that is still landing: kinetic energy far above the elastic energy of its contacts.
  b.velocity = -1.0;
  b.mass_scaling = 1.0e5;
  b.fill_top = 0.02;
  b.simulation_extra = "  max_kinetic_to_elastic: 0.05\n";
  b.phases = "  - {name: compress, duration: 0.01}\n";
  const RunResult r = run(dir, bulk_scenario(b));
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output << r.cli.err;
  EXPECT_THAT(r.cli.err, HasSubstr("not quasi-static"));
  EXPECT_FALSE(r.summary.at("quasi_static").at("passed").get<bool>());
  EXPECT_EQ(r.summary.at("quasi_static").at("bound").get<double>(), 0.05);
  EXPECT_THAT(r.summary.at("extra").at("warnings").dump(), HasSubstr("not quasi-static"));
}

TEST(Phases, ResumeInsideASettleAndACompressionGivesTheUninterruptedRun) {
  // A checkpoint inside the settle and one inside the compression: the phase, its start, the
  // motion clock, the phase damping and the bulk series come back, so sensors.csv and the
  // phase and bulk results of summary.json equal those of the run that was never stopped.
  TempDir dir("bulk-resume");
  BulkBed b = settling_bed(0.012);
  b.phases += "  - {name: hold, duration: 0.004, motions: hold}\n";
  b.output_extra = "  checkpoint_every: 0.005\n";
  const auto file = dir.write("bulk.yaml", bulk_scenario(b));
  const std::string whole = (dir / "whole").string();
  CliResult r = run_stemsim_args({"run", file.string(), "--out", whole, "--quiet", "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
  const std::string csv = read_text(dir / "whole" / "sensors.csv");
  std::ifstream in(dir / "whole" / "summary.json");
  const nlohmann::json expected = nlohmann::json::parse(in);
  ASSERT_EQ(expected.at("phases").at(0).at("ended_by"), "max_time");
  for (const char* checkpoint : {"checkpoint-000002.ckpt", "checkpoint-000004.ckpt"}) {
    SCOPED_TRACE(checkpoint);
    const std::string out = (dir / checkpoint).string() + "-out";
    r = run_stemsim_args({"run", file.string(), "--resume",
                          (dir / "whole" / "checkpoints" / checkpoint).string(), "--out", out,
                          "--quiet", "--threads", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
    EXPECT_EQ(read_text(std::filesystem::path(out) / "sensors.csv"), csv);
    std::ifstream again(std::filesystem::path(out) / "summary.json");
    const nlohmann::json got = nlohmann::json::parse(again);
    for (const char* key : {"phases", "bulk", "bulk_density", "quasi_static"})
      EXPECT_EQ(got.at(key), expected.at(key)) << key;
    EXPECT_EQ(got.contains("faborode"), expected.contains("faborode"));
    if (expected.contains("faborode")) {
      EXPECT_EQ(got.at("faborode"), expected.at("faborode"));
    }
    EXPECT_EQ(got.at("extra").at("warnings"), expected.at("extra").at("warnings"));
  }
}

}  // namespace
}  // namespace stemsim::test
