// Bad plastic-law parameters are refused through the CLI with exit code 2 and a message naming
// the key (issue 4; interface.md "Exit codes"): non-monotone table, negative stiffness,
// lambda_p outside [0, 1), unload_exponent <= 0, d_touch larger than the diameter.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "plastic_fixture.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim {
namespace {

namespace fs = std::filesystem;

using test::CliResult;
using test::read_text;
using test::run_stemsim;

const std::string kShipped = "machines/plate-press/single-stem-plate.yaml";
const std::string kTable = "tests/plastic/data/plate-table.yaml";
const std::string kSteel = "materials.wheat.contact.steel.";

struct BadOverride {
  std::string scenario;  // repository path
  std::string key;       // below materials.wheat.contact.steel
  std::string value;
};

TEST(BadPlasticParameters, RefusedByCheckWithExitCode2NamingTheKey) {
  const std::vector<BadOverride> cases = {
      {kTable, "loading.table.force_per_length.4", "100"},  // non-monotone table (540 before)
      {kTable, "loading.table.deformation.3", "1.0e-5"},    // deformation not increasing
      {kTable, "loading.table.force_per_length.2", "-5"},   // negative force
      {kShipped, "loading.curve.k_e", "-9.0e6"},            // negative stiffness
      {kShipped, "loading.curve.k_p", "-1"},
      {kShipped, "loading.curve.k_d", "-1"},
      {kShipped, "plasticity.lambda_p", "1.0"},             // lambda_p outside [0, 1)
      {kShipped, "plasticity.lambda_p", "-0.1"},
      {kShipped, "plasticity.unload_exponent", "0"},        // unload_exponent <= 0
      {kShipped, "plasticity.unload_exponent", "-2"},
      {kShipped, "loading.curve.d_touch", "0.004"},         // > outer diameter 3.5 mm
  };
  for (const BadOverride& c : cases) {
    const std::string key = kSteel + c.key;
    const CliResult r = run_stemsim("check " + test::source_path(c.scenario).string() +
                                    " --set " + key + "=" + c.value);
    EXPECT_EQ(r.exit_code, 2) << key << "=" << c.value << "\n" << r.output;
    EXPECT_NE(r.output.find("key '" + key + "'"), std::string::npos)
        << key << "=" << c.value << "\n" << r.output;
    EXPECT_NE(r.output.find("expected"), std::string::npos) << r.output;
  }
}

/// A copy of the shipped plate scenario in `dir` whose wheat-steel params file has `line`
/// replaced by `replacement`.
fs::path bad_params_copy(const test::TempDir& dir, const std::string& line,
                         const std::string& replacement) {
  const fs::path shipped = test::source_path("machines/plate-press");
  std::string scenario = read_text(shipped / "single-stem-plate.yaml");
  const std::string machine_line = "machine: plate-press.urdf";
  const auto machine_at = scenario.find(machine_line);
  EXPECT_NE(machine_at, std::string::npos) << machine_line;
  if (machine_at != std::string::npos)
    scenario.replace(machine_at, machine_line.size(), "machine: " + (shipped / "plate-press.urdf").string());
  dir.write("single-stem-plate.yaml", scenario);
  std::string steel = read_text(shipped / "wheat-steel.yaml");
  const auto at = steel.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  if (at != std::string::npos) steel.replace(at, line.size(), replacement);
  dir.write("wheat-steel.yaml", steel);
  fs::copy_file(shipped / "wheat-wheat.yaml", dir / "wheat-wheat.yaml",
                fs::copy_options::overwrite_existing);
  return dir / "single-stem-plate.yaml";
}

TEST(BadPlasticParameters, ParamsFileErrorsNameTheFileLineAndKey) {
  struct Case {
    std::string name, line, replacement, key;
    int file_line;  // of the offending value in wheat-steel.yaml
  };
  const std::vector<Case> cases = {
      {"lambda", "lambda_p: 0.6", "lambda_p: 1.2", "plasticity.lambda_p", 7},
      {"exponent", "unload_exponent: 2.0", "unload_exponent: 0", "plasticity.unload_exponent", 7},
      {"stiffness", "k_e: 9.0e6", "k_e: -9.0e6", "loading.curve.k_e", 6},
      {"touch", "d_touch: 1.25e-3", "d_touch: 3.6e-3", "loading.curve.d_touch", 6},
      {"table",
       "curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}",
       "table: {deformation: [0, 1.0e-4, 2.0e-4, 3.0e-4], force_per_length: [0, 600, 550, 700]}",
       "loading.table.force_per_length.2", 6},
  };
  for (const Case& c : cases) {
    const test::TempDir dir("plastic-" + c.name);
    const fs::path scenario = bad_params_copy(dir, c.line, c.replacement);
    const fs::path out = scenario.parent_path() / "out";
    // `run` refuses it before writing anything.
    const CliResult r =
        run_stemsim("run " + scenario.string() + " --quiet --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.output;
    const std::string where = (scenario.parent_path() / "wheat-steel.yaml").string() + ":" +
                              std::to_string(c.file_line) + ":";
    EXPECT_NE(r.output.find(where), std::string::npos) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find("key '" + kSteel + c.key + "'"), std::string::npos)
        << c.name << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << c.name;
  }
}

}  // namespace
}  // namespace stemsim
