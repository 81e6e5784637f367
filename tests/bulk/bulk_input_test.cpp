// Bad `phases:` and `bulk:` input: exit code 2, the message names file, line and key
// ("file:line: key 'k': expected ...").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "bulk_scenario.hpp"
#include "cli_runner.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

using ::testing::HasSubstr;

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << "test bug: " << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

struct Case {
  std::string name;
  std::string phases;  // the `phases:` list, "" = none
  std::string bulk;    // the `bulk:` line
  std::string needle;  // text on the blamed line
  std::string key;
  std::string command = "check";
};

class BadBulkInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadBulkInput, ExitsTwoNamingFileLineAndKey) {
  const Case& c = GetParam();
  TempDir dir("bulk-input");
  BulkBed b;
  b.phases = c.phases;
  b.bulk = c.bulk;
  const std::string text = bulk_scenario(b);
  const auto file = dir.write("bulk.yaml", text);
  const CliResult r =
      c.command == "run"
          ? run_stemsim_args({"run", file.string(), "--out", (dir / "out").string(), "--quiet"})
          : run_stemsim_args({"check", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output << r.err;
  const std::string where =
      file.string() + ":" + std::to_string(line_of(text, c.needle)) + ": key '" + c.key + "'";
  EXPECT_THAT(r.err + r.output, HasSubstr(where)) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

const std::string kBulk = "bulk: {link: plate, area: 0.0484, height_at_zero: 0.035}\n";

INSTANTIATE_TEST_SUITE_P(
    Phases, BadBulkInput,
    ::testing::Values(
        Case{"BothDurationAndUntil",
             "  - {name: settle, duration: 0.1, until: {kinetic_to_elastic: 0.01, max_time: 1}}\n",
             kBulk, "name: settle", "phases.0"},
        Case{"NeitherDurationNorUntil", "  - {name: settle}\n", kBulk, "name: settle", "phases.0"},
        Case{"UntilWithoutMaxTime",
             "  - {name: compress, duration: 0.1}\n"
             "  - {name: settle, until: {kinetic_to_elastic: 0.01}}\n",
             kBulk, "name: settle", "phases.1.until.max_time"},
        Case{"NegativeCriterion",
             "  - name: settle\n    until: {kinetic_to_elastic: -1, max_time: 1}\n", kBulk,
             "until:", "phases.0.until.kinetic_to_elastic"},
        Case{"UnknownPhaseKey", "  - {name: compress, duration: 0.1, motion: run}\n", kBulk,
             "name: compress", "phases.0.motion"},
        Case{"BadMotionsWord", "  - name: compress\n    duration: 0.1\n    motions: walk\n", kBulk,
             "motions: walk", "phases.0.motions"},
        Case{"DuplicateName",
             "  - {name: press, duration: 0.1}\n  - {name: press, duration: 0.2}\n", kBulk,
             "duration: 0.2", "phases.1.name"},
        Case{"NegativeArea", "", "bulk: {link: plate, area: -1, height_at_zero: 0.035}\n", "bulk:",
             "bulk.area"},
        Case{"MissingHeight", "", "bulk:\n  link: plate\n  area: 0.0484\n", "link: plate",
             "bulk.height_at_zero"},
        Case{"UnknownBulkKey", "",
             "bulk: {link: plate, area: 0.0484, height_at_zero: 0.035, volume: 2}\n", "bulk:",
             "bulk.volume"},
        Case{"UnknownLink", "", "bulk: {link: lid, area: 0.0484, height_at_zero: 0.035}\n",
             "bulk:", "bulk.link", "run"},
        Case{"FixedLink", "", "bulk: {link: wall_x_lo, area: 0.0484, height_at_zero: 0.035}\n",
             "bulk:", "bulk.link", "run"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace stemsim::test
