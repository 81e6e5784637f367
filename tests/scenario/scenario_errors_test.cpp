// Bad input is refused with an InputError naming the file, the line and the dotted key.
#include "full_scenario.hpp"

namespace stemsim::test {
namespace {

using ::testing::HasSubstr;

const std::string kBase = R"(name: base
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    contact:
      steel:
        model: plastic
        loading:
          curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}
        plasticity: {elastic_limit: 6.0e-5, lambda_p: 0.6, unload_exponent: 2.0}
stems:
  - material: wheat
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
simulation:
  duration: 0.4
)";

const std::string kContact = "materials.wheat.contact.steel";

class BadInput : public ::testing::Test {
 protected:
  /// Writes `text` as scenario.yaml and returns the error reading it.
  std::optional<InputError> error_of(const std::string& text,
                                     const std::vector<std::string>& overrides = {}) {
    file = dir.write("scenario.yaml", text).string();
    return read_error(file, overrides);
  }
  TempDir dir;
  std::string file;
};

TEST_F(BadInput, BaseScenarioIsValid) {
  const auto path = dir.write("scenario.yaml", kBase);
  EXPECT_NO_THROW(read_scenario(path));
}

TEST_F(BadInput, UnknownKeySuggestsTheRightOne) {
  const std::string text = replace(kBase, "youngs_modulus:", "youngs_modulis:");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "youngs_modulis"), "materials.wheat.youngs_modulis");
  EXPECT_THAT(e->what(), HasSubstr("did you mean 'youngs_modulus'"));
}

TEST_F(BadInput, UnknownTopLevelKey) {
  const std::string text = kBase + "outputs: {vtk: true}\n";
  expect_names(error_of(text), file, line_of(text, "outputs"), "outputs");
}

TEST_F(BadInput, WrongType) {
  const std::string text = replace(kBase, "duration: 0.4", "duration: fast");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "duration"), "simulation.duration");
  EXPECT_THAT(e->what(), HasSubstr("expected a number > 0, got 'fast'"));
}

TEST_F(BadInput, QuotedNumberIsText) {
  const std::string text = replace(kBase, "length: 0.05", "length: \"0.05\"");
  expect_names(error_of(text), file, line_of(text, "length"), "stems.0.length");
}

TEST_F(BadInput, MissingRequiredKeyNamesTheMap) {
  const std::string text = replace(kBase, "    youngs_modulus: 5.0e9\n", "");
  const auto e = error_of(text);
  // The map of material wheat starts at its first key.
  expect_names(e, file, line_of(text, "wall_density"), "materials.wheat.youngs_modulus");
  EXPECT_THAT(e->what(), HasSubstr("required"));
}

TEST_F(BadInput, OutOfRange) {
  const std::string text = replace(kBase, "wall_density: 1500", "wall_density: -3");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "wall_density"), "materials.wheat.wall_density");
  EXPECT_THAT(e->what(), HasSubstr("expected a number > 0, got '-3'"));
}

TEST_F(BadInput, NonMonotoneTableNamesTheIndex) {
  const std::string text =
      replace(kBase, "curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}",
              "table: {deformation: [0, 2.0e-4, 1.0e-4], force_per_length: [0, 5, 9]}");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "table:"), kContact + ".loading.table.deformation.2");
  EXPECT_THAT(e->what(), HasSubstr("monotone"));
}

TEST_F(BadInput, DecreasingForceInTable) {
  const std::string text =
      replace(kBase, "curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}",
              "table: {deformation: [0, 1.0e-4, 2.0e-4],\n"
              "                 force_per_length: [0, 9, 5]}");
  expect_names(error_of(text), file, line_of(text, "force_per_length"),
               kContact + ".loading.table.force_per_length.2");
}

TEST_F(BadInput, TableOfOnePointOrUnequalLengths) {
  std::string text =
      replace(kBase, "curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}",
              "table: {deformation: [0], force_per_length: [0]}");
  expect_names(error_of(text), file, line_of(text, "table:"),
               kContact + ".loading.table.deformation");
  text = replace(kBase, "curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}",
                 "table: {deformation: [0, 1.0e-4], force_per_length: [0, 1, 2]}");
  expect_names(error_of(text), file, line_of(text, "table:"),
               kContact + ".loading.table.force_per_length");
}

TEST_F(BadInput, NegativeStiffness) {
  const std::string text = replace(kBase, "k_p: 2.0e4", "k_p: -2.0e4");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "k_p"), kContact + ".loading.curve.k_p");
  EXPECT_THAT(e->what(), HasSubstr("expected a number >= 0"));
}

TEST_F(BadInput, LambdaPOfOneOrMore) {
  const std::string text = replace(kBase, "lambda_p: 0.6", "lambda_p: 1.0");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "lambda_p"), kContact + ".plasticity.lambda_p");
  EXPECT_THAT(e->what(), HasSubstr("[0, 1)"));
}

TEST_F(BadInput, UnloadExponentNotPositive) {
  const std::string text = replace(kBase, "unload_exponent: 2.0", "unload_exponent: 0");
  expect_names(error_of(text), file, line_of(text, "unload_exponent"),
               kContact + ".plasticity.unload_exponent");
}

TEST_F(BadInput, DTouchLargerThanDiameter) {
  const std::string text = replace(kBase, "d_touch: 1.25e-3", "d_touch: 5.0e-3");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "d_touch"), kContact + ".loading.curve.d_touch");
  EXPECT_THAT(e->what(), HasSubstr("0.0035"));
}

TEST_F(BadInput, TwoLoadingForms) {
  const std::string text =
      replace(kBase, "        loading:\n", "        loading:\n          table: {}\n");
  expect_names(error_of(text), file, line_of(text, "table: {}"), kContact + ".loading");
}

TEST_F(BadInput, DerivedLoadingNeedsYieldStress) {
  const std::string text = replace(
      kBase,
      "        loading:\n          curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, "
      "k_d: 5.0e9}\n",
      "");
  expect_names(error_of(text), file, line_of(text, "model: plastic"), kContact);
  // With a yield stress the curve is derived from ring theory.
  const std::string ok =
      replace(text, "wall_density: 1500", "wall_density: 1500\n    yield_stress: 2e7");
  const auto path = dir.write("derived.yaml", ok);
  const Scenario s = read_scenario(path);
  EXPECT_EQ(s.materials.at("wheat").contact.at("steel").intact.loading.form,
            LoadingSpec::Form::Derived);
}

TEST_F(BadInput, WallThicknessAtLeastHalfTheDiameter) {
  const std::string text = replace(kBase, "wall_thickness: 0.0005", "wall_thickness: 0.002");
  expect_names(error_of(text), file, line_of(text, "wall_thickness"), "stems.0.wall_thickness");
}

TEST_F(BadInput, UndefinedMaterialAndPartner) {
  std::string text = replace(kBase, "- material: wheat", "- material: barley");
  expect_names(error_of(text), file, line_of(text, "material: barley"), "stems.0.material");
  text = replace(kBase, "      steel:\n", "      rubber:\n");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "model: plastic"), "materials.wheat.contact.rubber");
  EXPECT_THAT(e->what(), HasSubstr("got 'rubber'"));
  // Declaring it a link material makes it a valid partner.
  const auto path = dir.write("linked.yaml", "link_materials: {belt: rubber}\n" + text);
  EXPECT_NO_THROW(read_scenario(path));
}

TEST_F(BadInput, DuplicateKey) {
  const std::string text =
      replace(kBase, "  duration: 0.4\n", "  duration: 0.4\n  duration: 0.5\n");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "duration: 0.5"), "simulation.duration");
}

TEST_F(BadInput, MalformedYamlGivesTheParserLine) {
  const std::string text = replace(kBase, "  duration: 0.4", "  duration: [0.4\n  seed: 2");
  file = dir.write("scenario.yaml", text).string();
  const auto e = read_error(file);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), file);
  EXPECT_GE(e->line(), line_of(text, "duration"));
  EXPECT_THAT(e->what(),
              HasSubstr(file + ":" + std::to_string(e->line()) + ": expected valid YAML"));
}

TEST_F(BadInput, MissingScenarioFile) {
  const std::string missing = (dir.path() / "nothere.yaml").string();
  const auto e = read_error(missing);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), missing);
  EXPECT_EQ(e->line(), 0);
  EXPECT_THAT(e->what(), HasSubstr(missing + ": expected an existing readable file"));
}

TEST_F(BadInput, MissingParamsFile) {
  const std::string block =
      kBase.substr(kBase.find("      steel:"), kBase.find("stems:") - kBase.find("      steel:"));
  const std::string text = replace(kBase, block, "      steel: {params: nothere.yaml}\n");
  const auto e = error_of(text);
  expect_names(e, file, line_of(text, "params:"), kContact + ".params");
  EXPECT_THAT(e->what(), HasSubstr((dir.path() / "nothere.yaml").string()));
}

TEST_F(BadInput, ErrorInsideParamsFileNamesThatFile) {
  const std::string params = replace(kWheatSteelParams, "lambda_p: 0.6", "lambda_p: 1.5");
  write_full_scenario(dir, kFullScenario, params);
  const std::string params_file = (dir.path() / "params/wheat-steel.yaml").string();
  expect_names(read_error(dir.path() / "scenario.yaml"), params_file, line_of(params, "lambda_p"),
               "materials.wheat.contact.steel.plasticity.lambda_p");
}

TEST_F(BadInput, ParamsModelMustAgree) {
  const std::string text =
      replace(kFullScenario, "{model: plastic, params:", "{model: linear, params:");
  const auto path = write_full_scenario(dir, text);
  expect_names(read_error(path), path.string(), line_of(text, "{model: linear, params:"),
               "materials.wheat.contact.steel.model");
}

TEST_F(BadInput, MotionTableTimesNotIncreasing) {
  const std::string csv = "time,position\n0,0\n0.2,0.001\n0.1,0.002\n";
  const auto path = write_full_scenario(dir, kFullScenario, kWheatSteelParams, csv);
  (void)path;
  expect_names(read_error(dir.path() / "scenario.yaml"), (dir.path() / "stroke.csv").string(), 4,
               "time");
}

TEST_F(BadInput, MotionTableBadNumber) {
  const std::string csv = "0,0\n0.1,abc\n";
  write_full_scenario(dir, kFullScenario, kWheatSteelParams, csv);
  expect_names(read_error(dir.path() / "scenario.yaml"), (dir.path() / "stroke.csv").string(), 2,
               "position");
}

TEST_F(BadInput, CrankRodShorterThanRadius) {
  const std::string text = replace(kFullScenario, "rod: 1.2", "rod: 0.3");
  const auto path = write_full_scenario(dir, text);
  const auto e = read_error(path);
  expect_names(e, path.string(), line_of(text, "rod: 0.3"), "motion.3.profile.rod");
  EXPECT_THAT(e->what(), HasSubstr("> 0.35"));
}

TEST_F(BadInput, MissingMachineFile) {
  const std::string text = replace(kFullScenario, "machine/press.urdf", "machine/other.urdf");
  const auto path = write_full_scenario(dir, text);
  expect_names(read_error(path), path.string(), 2, "machine");
}

TEST_F(BadInput, DistributionErrors) {
  std::string text = replace(kBase, "length: 0.05", "length: {dist: gamma, mean: 0.05, sd: 0.01}");
  expect_names(error_of(text), file, line_of(text, "length"), "stems.0.length.dist");
  text = replace(kBase, "length: 0.05", "length: {dist: normal, mean: 0.05}");
  expect_names(error_of(text), file, line_of(text, "length"), "stems.0.length.sd");
  text = replace(kBase, "length: 0.05", "length: {dist: uniform, min: 0.06, max: 0.05}");
  expect_names(error_of(text), file, line_of(text, "length"), "stems.0.length.max");
  // Bounds that keep almost nothing of the distribution cannot be sampled by rejection.
  text = replace(kBase, "length: 0.05", "length: {dist: normal, mean: 0.05, sd: 0.001, min: 0.1}");
  expect_names(error_of(text), file, line_of(text, "length"), "stems.0.length");
}

TEST_F(BadInput, SimulationRanges) {
  std::string text = replace(kBase, "duration: 0.4", "duration: 0.4\n  history_stations: 49");
  expect_names(error_of(text), file, line_of(text, "history_stations"),
               "simulation.history_stations");
  text = replace(kBase, "duration: 0.4", "duration: 0.4\n  time_step: soon");
  expect_names(error_of(text), file, line_of(text, "time_step"), "simulation.time_step");
  text = replace(kBase, "duration: 0.4", "duration: 0.4\n  gravity: [0, -9.81]");
  expect_names(error_of(text), file, line_of(text, "gravity"), "simulation.gravity");
}

}  // namespace
}  // namespace stemsim::test
